//! The human body as a walker: segment models built on the multibody core
//! ([`crate::mech::multibody`]) and driven by the gait lab's data ([`crate::biomech`]): the
//! nine-segment model of seed 004 with contact constraints, and the seven-link model of seed
//! 001 on spring-damper feet, and one body for both ([`shared_body`]).

pub mod body;
pub mod error;
pub mod inverse;
pub mod nine_segment;
pub mod seven_link;
pub mod seven_link_fit;
pub mod seven_link_motion;
pub mod seven_link_request;
pub mod seven_link_sim;
pub mod seven_link_studies;
pub mod shared_body;
pub mod simulate;
pub mod simulate_request;
pub mod trial_motion;

pub use error::HumanError;
