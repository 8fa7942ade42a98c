//! Resampling a signal with irregular time stamps (a D-Flow or network-logged channel) onto a
//! uniform grid by linear interpolation.

use super::interp::linear_at;
use crate::biomech::error::{Result, invalid, out_of_range};

/// `(times, values)` on a uniform grid at `rate_hz` from the first to the last time stamp.
/// The time stamps must increase strictly.
pub fn resample_uniform(t: &[f64], x: &[f64], rate_hz: f64, what: &str) -> Result<(Vec<f64>, Vec<f64>)> {
    if !(rate_hz.is_finite() && rate_hz > 0.0) {
        return Err(out_of_range("resampling rate [Hz]", rate_hz, "(0, inf)"));
    }
    if t.len() != x.len() || t.len() < 2 {
        return Err(invalid(
            what,
            format!("{} time stamps for {} values; at least 2 needed", t.len(), x.len()),
        ));
    }
    if let Some(k) = (1..t.len()).find(|&k| t[k].partial_cmp(&t[k - 1]) != Some(std::cmp::Ordering::Greater))
    {
        return Err(invalid(
            what,
            format!("time stamp {} ({}) does not follow {} ({})", k + 1, t[k], k, t[k - 1]),
        ));
    }
    let n = ((t[t.len() - 1] - t[0]) * rate_hz + 1e-9).floor() as usize + 1;
    let grid: Vec<f64> = (0..n).map(|k| t[0] + k as f64 / rate_hz).collect();
    let v = linear_at(t, x, &grid);
    Ok((grid, v))
}
