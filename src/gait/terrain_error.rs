//! Faults in a rough-terrain request: each names the value and, where there is one, its
//! valid range.

use thiserror::Error;

/// A rough-terrain request that cannot run.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum TerrainError {
    /// A setting outside its range (`what` with its `unit`, if any).
    #[error("{what} {}{unit} is outside its valid range {range}", crate::io::shortest(*.value))]
    OutOfRange { what: &'static str, value: f64, unit: &'static str, range: &'static str },
    /// A line of a terrain file that is not one slope change.
    #[error("line {line}: '{text}' is not a slope change in (-1, 1) rad (one number a line)")]
    BadSample { line: usize, text: String },
    /// A terrain file without a sample.
    #[error("the terrain file has no samples")]
    NoSamples,
    /// A state grid with more points than an index holds.
    #[error("the grid has {points} points, more than the {max} it can index")]
    TooManyPoints { points: usize, max: usize },
    /// A start gait with a component that is not finite.
    #[error("the gait's state is not finite: {state}")]
    GaitNotFinite { state: String },
    /// Every walker sent from the gait fell in its first step.
    #[error("{walkers} walkers from the gait all fell in their first step: no reachable states to mesh")]
    NoReachableStates { walkers: usize },
    /// A walker whose ground cannot be tilted.
    #[error("{model} has no '{param}' parameter, so its ground cannot be turned from step to step")]
    NotTiltable { model: String, param: &'static str },
}
