//! The stride function linearised about a gait with respect to the state and one control
//! input held through a step (McGeer 1991, eq. 20-21):
//!   x_{k+1} - x* = A (x_k - x*) + B (u_k - u*),   L_k - L* = C (x_k - x*) + D (u_k - u*),
//! where `L_k` is the length of step `k`. `A` is the exact Jacobian at the fixed point
//! (variational equations with saltation); the input is any walker parameter, so `B`, `C` and
//! `D` come from central differences of whole strides (one-sided, second order, at the edge of
//! the parameter's range).

use crate::error::{AmblerError, Result};
use crate::gait::{FixedPoint, StrideMap};
use crate::num::Options;
use crate::walkers::Walker;

/// A gait's stride function linearised in the state and one input.
#[derive(Clone, Debug)]
pub struct Linearisation<const N: usize> {
    pub input: String,
    /// The input's value at the gait.
    pub u_star: f64,
    /// The gait's start-of-step state and step length.
    pub x_star: [f64; N],
    pub step_length: f64,
    pub a: [[f64; N]; N],
    pub b: [f64; N],
    /// `dL / dx` and `dL / du` of this step's length.
    pub c: [f64; N],
    pub d: f64,
}

/// The value of parameter `input` of `walker`, or the error that names the valid ones.
pub fn input_value<W: Walker<N>, const N: usize>(walker: &W, input: &str) -> Result<f64> {
    match walker.params().pairs().iter().find(|(n, _)| *n == input) {
        Some((_, v)) => Ok(*v),
        None => walker.with_param(input, 0.0).map(|_| f64::NAN),
    }
}

/// The valid range `[min, max]` of parameter `input`.
pub fn input_range<W: Walker<N>, const N: usize>(walker: &W, input: &str) -> (f64, f64) {
    walker
        .params()
        .specs
        .iter()
        .find(|s| s.name == input)
        .map_or((f64::NEG_INFINITY, f64::INFINITY), |s| (s.min, s.max))
}

fn stride_at<W: Walker<N>, const N: usize>(
    walker: &W,
    options: Options,
    input: &str,
    u: f64,
    x: &[f64; N],
) -> Result<([f64; N], f64)> {
    let w = walker.with_param(input, u)?;
    let mut map = StrideMap::new(&w, options);
    let s = map.stride(x).map_err(|e| AmblerError::StrideFailed { reason: e.to_string() })?;
    Ok((s.next, w.step_length(&s.pre)))
}

/// Linearise `walker`'s stride function about its gait `fp` in the state and parameter
/// `input`, with difference step `h` for the input and the step length.
pub fn linearise<W: Walker<N>, const N: usize>(
    walker: &W,
    options: Options,
    fp: &FixedPoint<N>,
    input: &str,
    h: f64,
) -> Result<Linearisation<N>> {
    let u_star = input_value(walker, input)?;
    let x_star = fp.state;
    let step_length = walker.step_length(&fp.stride.pre);
    // input derivative: central if both sides are valid, else one-sided second order
    let (lo, hi) = input_range(walker, input);
    let eval = |u: f64| stride_at(walker, options, input, u, &x_star);
    let (b, d) = if u_star - h > lo && u_star + h < hi {
        let (p, lp) = eval(u_star + h)?;
        let (m, lm) = eval(u_star - h)?;
        (std::array::from_fn(|i| (p[i] - m[i]) / (2.0 * h)), (lp - lm) / (2.0 * h))
    } else {
        let s = if u_star - h > lo { -h } else { h };
        let (p1, l1) = eval(u_star + s)?;
        let (p2, l2) = eval(u_star + 2.0 * s)?;
        let (p0, l0) = (fp.stride.next, step_length);
        (
            std::array::from_fn(|i| (-3.0 * p0[i] + 4.0 * p1[i] - p2[i]) / (2.0 * s)),
            (-3.0 * l0 + 4.0 * l1 - l2) / (2.0 * s),
        )
    };
    // step length against the state
    let mut c = [0.0; N];
    for (j, cj) in c.iter_mut().enumerate() {
        let (mut xp, mut xm) = (x_star, x_star);
        xp[j] += h;
        xm[j] -= h;
        let lp = stride_at(walker, options, input, u_star, &xp)?.1;
        let lm = stride_at(walker, options, input, u_star, &xm)?.1;
        *cj = (lp - lm) / (2.0 * h);
    }
    Ok(Linearisation { input: input.into(), u_star, x_star, step_length, a: fp.jacobian, b, c, d })
}
