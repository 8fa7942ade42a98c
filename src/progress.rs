//! How far a long computation has come. The analyses report to a [`Progress`] (a sweep its
//! position in the parameter range, a diagram or a map its values or cells, a controlled walk
//! its steps); the command line draws it, and library users pass [`Quiet`] or their own.

/// Told, now and then, how much of a computation is done.
pub trait Progress: Sync {
    /// `done` of `total`, in any unit (values, cells, steps, or a fraction of a range).
    fn report(&self, done: f64, total: f64);
}

/// Reports nothing.
#[derive(Clone, Copy, Debug, Default)]
pub struct Quiet;

impl Progress for Quiet {
    fn report(&self, _done: f64, _total: f64) {}
}
