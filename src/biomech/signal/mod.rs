//! Signal processing for gait data: gap filling, the zero-lag Butterworth filter with its
//! analytic derivatives, five-point differentiation, resampling.

pub mod butterworth;
pub mod diff;
pub mod gaps;
pub mod interp;
pub mod resample;

pub use butterworth::{Filtered, PassStart, lowpass, lowpass_values, lowpass_with_gaps};
pub use gaps::{GapFill, NaturalSpline, fill_gaps, least_squares_line, least_squares_polynomial};
