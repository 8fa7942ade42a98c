//! The human body as a walker: segment models built on the multibody core
//! ([`crate::mech::multibody`]) and driven by the gait lab's data ([`crate::biomech`]).

pub mod body;
pub mod error;
pub mod inverse;
pub mod nine_segment;
pub mod trial_motion;

pub use error::HumanError;
