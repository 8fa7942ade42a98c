//! Footfall ("stepping stone") control (McGeer 1991, eqs. 23-24): choose the input of
//! step `k` so that the linearised stride function puts the next foot where it is wanted,
//!   u_k = u* + (L_target - L* - C (x_k - x*)) / D,
//! the feedback gain `C / D` being McGeer's eq. 24 (his `nabla_1 S / nabla_T,1 S`, with the
//! step length in place of his start-of-step angle `alpha_k+1`). With several inputs `D` is a
//! row and one step length does not fix them: the law takes the smallest change of inputs
//! that places the foot, `u_k = u* + D^T (L_target - L* - C (x_k - x*)) / (D D^T)`. Footholds
//! are positions along the ground, measured from the first stance foot, read one per line
//! from a file.

use super::linearise::Linearisation;
use crate::error::{AmblerError, Result};
use crate::gait::{Mode, modes};

/// The stepping-stone law of a linearised gait.
#[derive(Clone, Debug)]
pub struct FootfallLaw<const N: usize> {
    pub lin: Linearisation<N>,
    /// `D^T / (D D^T)`: the change of each input per unit of step length wanted (`1 / D` for
    /// one input).
    pub direction: Vec<f64>,
    /// The state feedback, one row per input: `direction_j C`, which is `C / D` (McGeer eq.
    /// 24) for one input.
    pub gain: Vec<[f64; N]>,
    /// Eigenvalues of `A - B C / D`: what the rest of the state does while every step length
    /// is held at its target (McGeer warns they can be unstable).
    pub closed_loop: Vec<Mode>,
}

/// `|D|` below this (per unit of input, relative to the step length) means the input cannot
/// place this step's foot.
const MIN_AUTHORITY: f64 = 1e-9;

impl<const N: usize> FootfallLaw<N> {
    /// The inputs for step `k` from its start state `x` and the wanted step length (eq. 23).
    pub fn input(&self, x: &[f64; N], target_length: f64) -> Vec<f64> {
        let lin = &self.lin;
        let cx: f64 = (0..N).map(|i| lin.c[i] * (x[i] - lin.x_star[i])).sum();
        let miss = target_length - lin.step_length - cx;
        lin.u_star.iter().zip(&self.direction).map(|(u, dir)| u + dir * miss).collect()
    }
}

/// McGeer's footfall law for `lin`, or an error if the input does not change this step's length.
pub fn footfall_law<const N: usize>(lin: &Linearisation<N>) -> Result<FootfallLaw<N>> {
    let norm = lin.d.iter().map(|d| d * d).sum::<f64>().sqrt();
    if norm.is_nan() || norm <= MIN_AUTHORITY * lin.step_length {
        return Err(AmblerError::NoControlAuthority {
            input: lin.input_label(),
            what: "the length of the step it acts in (it acts only at or after heel strike); use an input that acts during the step, such as the compass gait's hip_torque".into(),
            derivative: norm,
        });
    }
    let direction: Vec<f64> = lin.d.iter().map(|d| d / (norm * norm)).collect();
    let gain: Vec<[f64; N]> = direction.iter().map(|dir| std::array::from_fn(|j| dir * lin.c[j])).collect();
    // A - B D^T C / (D D^T): the state's return map with each step's length held
    let closed: [[f64; N]; N] = std::array::from_fn(|i| {
        std::array::from_fn(|j| {
            lin.a[i][j] - (0..lin.b.len()).map(|r| lin.b[r][i] * direction[r]).sum::<f64>() * lin.c[j]
        })
    });
    Ok(FootfallLaw { lin: lin.clone(), direction, gain, closed_loop: modes(&closed)? })
}

/// Foothold positions from text: one number a line, increasing and ahead of the start
/// (`> 0`); blank lines and `#` comments are skipped.
pub fn read_footholds(text: &str) -> Result<Vec<f64>> {
    let mut out = Vec::new();
    let mut last = 0.0;
    for (i, raw) in text.lines().enumerate() {
        let line = raw.split('#').next().unwrap_or("").trim();
        if line.is_empty() {
            continue;
        }
        let bad = |reason: String| AmblerError::BadFoothold { line: i + 1, text: line.into(), reason };
        let v: f64 =
            line.parse().map_err(|_| bad("is not a number (one foothold position a line)".into()))?;
        if !v.is_finite() || v <= last {
            return Err(bad(format!(
                "must be a finite position ahead of the previous foothold ({last}); footholds are positions along the ground, increasing"
            )));
        }
        out.push(v);
        last = v;
    }
    if out.is_empty() {
        return Err(AmblerError::BadFoothold {
            line: 0,
            text: String::new(),
            reason: "no footholds: give one position a line".into(),
        });
    }
    Ok(out)
}
