//! Why a walker cannot be written for another tool.

use thiserror::Error;

/// An export that cannot be written, with what the walker has and what the format takes.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum ExportError {
    /// The export needs the two legs of a legged walker hanging from the hip.
    #[error("the MJCF export needs two legs hanging from the hip; this walker has {legs}")]
    Legs { legs: usize },
    /// The walker has an actuator that MJCF cannot hold (MJCF holds the mechanism, not
    /// Ambler's controllers).
    #[error(
        "{model} has {actuator}; the MJCF export writes passive walkers (straight or kneed legs, point or arc feet, no torso)"
    )]
    Actuated { model: String, actuator: &'static str },
}
