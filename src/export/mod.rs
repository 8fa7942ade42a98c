//! Walkers written for other tools: MuJoCo's MJCF ([`mod@mjcf`]).

mod error;
pub mod mjcf;

pub use error::ExportError;

pub use mjcf::{MjcfLayout, mjcf};
