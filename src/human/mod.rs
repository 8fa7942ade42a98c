//! Whole-body models of human walking on the multibody core ([`crate::mech::multibody`]).

pub mod seven_link;
pub mod seven_link_fit;
pub mod seven_link_motion;
pub mod seven_link_sim;
