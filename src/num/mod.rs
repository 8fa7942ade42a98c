pub mod brent;
pub mod control;
pub mod dop853;
pub mod dop853_coeffs;
pub mod dopri5;
pub mod dopri5_coeffs;
pub mod error;
pub mod event;
pub mod fixed;
pub mod integrate;
pub mod integrator;
pub mod lu;
pub mod method;
pub mod rk;
pub mod rosenbrock;
pub mod system;
#[cfg(test)]
pub mod testutil;

pub use brent::brent;
pub use error::NumError;
pub use event::{Direction, locate_event, locate_event_from};
pub use integrate::integrate;
pub use integrator::{Integrator, Stats};
pub use method::{DEFAULT_MAX_STEPS, Method, Options};
pub use rosenbrock::{Rosenbrock, RosenbrockOptions, StiffSystem};
pub use system::OdeSystem;
