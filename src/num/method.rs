//! Choice of integration method and its options.

/// Which integration method.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Method {
    /// Explicit Euler, order 1, fixed step.
    Euler,
    /// Classical Runge-Kutta, order 4, fixed step (HNW I, Table II.1.2 left).
    Rk4,
    /// Dormand-Prince 5(4) with FSAL and 4th-order dense output (HNW I, Sec. II.5; dopri5.f).
    Dopri5,
    /// Dormand-Prince 8(5,3) with 7th-order dense output (HNW I, Sec. II.5; dop853.f).
    Dop853,
}

impl Method {
    /// All methods, in order of increasing order.
    pub const ALL: [Method; 4] = [Method::Euler, Method::Rk4, Method::Dopri5, Method::Dop853];

    /// Lower-case name, inverse of [`Method::parse`].
    pub fn name(self) -> &'static str {
        match self {
            Method::Euler => "euler",
            Method::Rk4 => "rk4",
            Method::Dopri5 => "dopri5",
            Method::Dop853 => "dop853",
        }
    }

    /// Parse `"euler"`, `"rk4"`, `"dopri5"`, `"dop853"` (case-insensitive).
    pub fn parse(s: &str) -> Option<Method> {
        Method::ALL.into_iter().find(|m| m.name().eq_ignore_ascii_case(s.trim()))
    }

    /// True for the embedded pairs with step-size control.
    pub fn is_adaptive(self) -> bool {
        matches!(self, Method::Dopri5 | Method::Dop853)
    }

    /// Classical order of the propagated solution.
    pub fn order(self) -> usize {
        match self {
            Method::Euler => 1,
            Method::Rk4 => 4,
            Method::Dopri5 => 5,
            Method::Dop853 => 8,
        }
    }
}

impl std::fmt::Display for Method {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// Default of [`Options::max_steps`]. The gaits of every built-in walker are found with a cap
/// of 400 steps a stride (`ambler cycle MODEL --max-steps 400`), and Euler at its default step
/// takes about 3900 for the simplest walker's stride, so this cap is met only by a run that
/// would not end in reasonable time (or a fixed step far below the default: raise it then).
pub const DEFAULT_MAX_STEPS: usize = 20_000;

/// Integration options.
#[derive(Clone, Copy, Debug)]
pub struct Options {
    pub method: Method,
    /// Step for the fixed-step methods (Euler, Rk4).
    pub dt: f64,
    /// Relative tolerance of the adaptive methods.
    pub rtol: f64,
    /// Absolute tolerance of the adaptive methods.
    pub atol: f64,
    /// Largest step of the adaptive methods (fixed-step methods use `dt`).
    pub h_max: f64,
    /// Smallest step of the adaptive methods before they give up with
    /// [`NumError::StepBelowMinimum`](super::NumError::StepBelowMinimum) (0: only the
    /// floating-point resolution of t limits it).
    pub h_min: f64,
    /// Largest number of steps in one [`integrate`](super::integrate::integrate) call, and in
    /// one stride of a walker (`hybrid::run_step`): the work budget that makes every run end.
    pub max_steps: usize,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            method: Method::Dop853,
            dt: 1e-3,
            rtol: 1e-10,
            atol: 1e-10,
            h_max: f64::INFINITY,
            h_min: 0.0,
            max_steps: DEFAULT_MAX_STEPS,
        }
    }
}

impl Options {
    /// Default options with the given method.
    pub fn with_method(method: Method) -> Self {
        Options { method, ..Options::default() }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn name_parse_roundtrip() {
        for m in Method::ALL {
            assert_eq!(Method::parse(m.name()), Some(m));
            assert_eq!(m.to_string(), m.name());
        }
        assert_eq!(Method::parse("DOP853"), Some(Method::Dop853));
        assert_eq!(Method::parse("rk45"), None);
    }

    #[test]
    fn properties() {
        assert!(!Method::Euler.is_adaptive() && !Method::Rk4.is_adaptive());
        assert!(Method::Dopri5.is_adaptive() && Method::Dop853.is_adaptive());
        let orders: Vec<usize> = Method::ALL.iter().map(|m| m.order()).collect();
        assert_eq!(orders, vec![1, 4, 5, 8]);
        let o = Options::default();
        assert_eq!(o.method, Method::Dop853);
        assert_eq!((o.dt, o.rtol, o.atol), (1e-3, 1e-10, 1e-10));
        assert_eq!(o.h_max, f64::INFINITY);
        assert_eq!((o.h_min, o.max_steps), (0.0, DEFAULT_MAX_STEPS));
    }
}
