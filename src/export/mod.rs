//! Walkers written for other tools: MuJoCo's MJCF ([`mjcf`]).

pub mod mjcf;

pub use mjcf::{MjcfLayout, mjcf};
