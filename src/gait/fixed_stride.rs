//! Gaits at a fixed stride: one start-of-step variable held (McGeer's initial stance angle)
//! and a walker parameter solved for instead (the slope: McGeer's "equilibrium slope",
//! 1991, Sec. 3 and Fig. 13, "a stride of about 0.6 leg length (initial theta_C = -0.3)").
//!
//! The unknowns are the state `x` with `x_i = value` held, and the parameter `u`: Newton's
//! method on `G(x, u) = P_u(x) - x = 0`, whose Jacobian is `DP_u - I` (exact, variational
//! equations) with column `i` replaced by `dP_u/du` (central differences, as in the
//! continuation's corrector): the bordered system of the fixed-slope solve with the held
//! variable's column given to the parameter.

use super::FixedStrideError;
use super::gaits::{Gait, gait_from_fixed_point, seeds_with_attractors};
use super::newton::{FixedPoint, NewtonOptions};
use super::stride::{Stride, StrideMap};
use crate::error::{AmblerError, Result};
use crate::num::Options;
use crate::walkers::Walker;
use nalgebra::{DMatrix, DVector};

/// What is held and what is solved for.
#[derive(Clone, Debug, PartialEq)]
pub struct FixedStride {
    /// The held start-of-step variable (an index into the walker's state) and its value.
    pub variable: usize,
    pub value: f64,
    /// The walker parameter solved for.
    pub param: String,
}

/// A gait at a fixed stride: the parameter's solved value and the gait of the walker there.
#[derive(Clone, Debug)]
pub struct FixedStrideGait<const N: usize> {
    pub value: f64,
    pub gait: Gait<N>,
}

/// The gaits found, and why the guesses that found none failed.
#[derive(Clone, Debug)]
pub struct FixedStrideSearch<const N: usize> {
    pub gaits: Vec<FixedStrideGait<N>>,
    pub failures: Vec<String>,
}

impl FixedStride {
    /// `NAME=VALUE` for a state variable of `walker`, and the parameter `param`; errors name
    /// the valid choices.
    pub fn parse<W: Walker<N>, const N: usize>(walker: &W, fix: &str, param: &str) -> Result<Self> {
        let names = walker.state_names();
        let Some((name, value)) = fix.split_once('=') else {
            return Err(FixedStrideError::NotAssignment { text: fix.into(), names: names.join(", ") }.into());
        };
        let Some(variable) = names.iter().position(|n| *n == name.trim()) else {
            return Err(FixedStrideError::UnknownVariable {
                model: walker.name().into(),
                name: name.trim().into(),
                names: names.join(", "),
            }
            .into());
        };
        let value: f64 = value.trim().parse().map_err(|_| FixedStrideError::NotNumber {
            name: name.trim().into(),
            value: value.trim().into(),
        })?;
        if !value.is_finite() || value == 0.0 {
            return Err(FixedStrideError::ZeroStride { name: name.trim().into(), value }.into());
        }
        if !walker.params().specs.iter().any(|s| s.name == param) {
            let valid: Vec<&str> = walker.params().specs.iter().map(|s| s.name).collect();
            return Err(FixedStrideError::UnknownParameter {
                model: walker.name().into(),
                param: param.into(),
                valid: valid.join(", "),
            }
            .into());
        }
        Ok(FixedStride { variable, value, param: param.to_string() })
    }
}

/// Largest relative change of the parameter in one Newton iteration (a slope that halves or
/// doubles at most).
const MAX_PARAM_STEP: f64 = 0.5;

/// Relative central-difference step in the parameter.
const PARAM_H: f64 = 1e-5;

fn residual<const N: usize>(x: &[f64; N], p: &[f64; N]) -> f64 {
    (0..N).map(|i| (p[i] - x[i]).abs()).fold(0.0, f64::max)
}

/// One evaluation: the walker at `u`, its stride with the Jacobian, `dP/du`.
struct Eval<W, const N: usize> {
    walker: W,
    stride: Stride<N>,
    jacobian: [[f64; N]; N],
    residual: f64,
}

fn eval<W: Walker<N>, const N: usize>(
    walker: &W,
    options: Options,
    param: &str,
    x: &[f64; N],
    u: f64,
) -> Result<Eval<W, N>> {
    let failed = |e: super::stride::StrideFailure| AmblerError::StrideFailed { reason: e.to_string() };
    let w = walker.with_param(param, u)?;
    let mut map = StrideMap::new(&w, options);
    let stride = map.stride_with_jacobian(x).map_err(failed)?;
    let jacobian = stride.jacobian.expect("asked for the Jacobian");
    let residual = residual(x, &stride.next);
    drop(map);
    Ok(Eval { walker: w, stride, jacobian, residual })
}

/// `dP/du` at `(x, u)` by central differences.
fn param_derivative<W: Walker<N>, const N: usize>(
    walker: &W,
    options: Options,
    param: &str,
    x: &[f64; N],
    u: f64,
) -> Result<[f64; N]> {
    let failed = |e: super::stride::StrideFailure| AmblerError::StrideFailed { reason: e.to_string() };
    let h = PARAM_H * u.abs().max(1e-3);
    let (wp, wm) = (walker.with_param(param, u + h)?, walker.with_param(param, u - h)?);
    let p = StrideMap::new(&wp, options).stride(x).map_err(failed)?.next;
    let m = StrideMap::new(&wm, options).stride(x).map_err(failed)?.next;
    Ok(std::array::from_fn(|k| (p[k] - m[k]) / (2.0 * h)))
}

/// Solve `P_u(x) = x` with `x[variable] = value` held, from the guess `(x0, u0)`; returns the
/// walker at the solved parameter and its fixed point.
pub fn fixed_stride_point<W: Walker<N>, const N: usize>(
    walker: &W,
    options: Options,
    spec: &FixedStride,
    x0: &[f64; N],
    u0: f64,
    newton: &NewtonOptions,
) -> Result<(W, FixedPoint<N>)> {
    let i = spec.variable;
    let mut x = *x0;
    x[i] = spec.value;
    let mut u = u0;
    let mut e = eval(walker, options, &spec.param, &x, u)?;
    for it in 0..newton.max_iters {
        if e.residual < newton.tol {
            let fp = FixedPoint {
                state: x,
                stride: e.stride,
                jacobian: e.jacobian,
                iterations: it,
                residual: e.residual,
            };
            return Ok((e.walker, fp));
        }
        let fu = param_derivative(walker, options, &spec.param, &x, u)?;
        let a = DMatrix::<f64>::from_fn(N, N, |r, col| {
            if col == i { fu[r] } else { e.jacobian[r][col] - if r == col { 1.0 } else { 0.0 } }
        });
        let rhs = DVector::<f64>::from_fn(N, |r, _| x[r] - e.stride.next[r]);
        let Some(d) = a.lu().solve(&rhs) else {
            return Err(AmblerError::FixedPointNotConverged { iters: it, residual: e.residual });
        };
        let state_step = (0..N).filter(|&k| k != i).map(|k| d[k].abs()).fold(0.0, f64::max);
        let mut lambda = 1.0f64;
        if state_step > newton.max_step {
            lambda = newton.max_step / state_step;
        }
        let largest_du = MAX_PARAM_STEP * u.abs().max(1e-3);
        if (lambda * d[i]).abs() > largest_du {
            lambda = largest_du / d[i].abs();
        }
        let mut accepted = None;
        for _ in 0..12 {
            let trial: [f64; N] =
                std::array::from_fn(|k| if k == i { spec.value } else { x[k] + lambda * d[k] });
            let ut = u + lambda * d[i];
            match eval(walker, options, &spec.param, &trial, ut) {
                Ok(et)
                    if et.residual.is_finite()
                        && (et.residual < e.residual || lambda < 1e-3 || et.residual < 10.0 * newton.tol) =>
                {
                    accepted = Some((trial, ut, et));
                    break;
                }
                Ok(_) | Err(_) => {}
            }
            lambda *= 0.5;
        }
        let Some((xn, un, en)) = accepted else {
            return Err(AmblerError::FixedPointNotConverged { iters: it + 1, residual: e.residual });
        };
        x = xn;
        u = un;
        e = en;
    }
    if e.residual < newton.tol {
        let fp = FixedPoint {
            state: x,
            stride: e.stride,
            jacobian: e.jacobian,
            iterations: newton.max_iters,
            residual: e.residual,
        };
        return Ok((e.walker, fp));
    }
    Err(AmblerError::FixedPointNotConverged { iters: newton.max_iters, residual: e.residual })
}

/// Two gaits closer than this (max norm over the state and the parameter) are the same.
const SAME_GAIT: f64 = 1e-6;

/// A guess scaled to the held value: every state component by `k = value / x_i`, and a slope
/// by `k^3` (both gaits of a passive walker scale as `theta ~ gamma^(1/3)` on shallow slopes,
/// Garcia et al. 1998, Sec. 5); any other parameter is left at its value.
fn scaled_guess<const N: usize>(spec: &FixedStride, x: &[f64; N], u: f64) -> Option<([f64; N], f64)> {
    let xi = x[spec.variable];
    if xi == 0.0 || !xi.is_finite() || xi.signum() != spec.value.signum() {
        return None;
    }
    let k = spec.value / xi;
    let u0 = if spec.param == "slope" { u * k.powi(3) } else { u };
    Some((std::array::from_fn(|m| x[m] * k), u0))
}

/// Gaits at a fixed stride with no guess from the user: from the walker's own seeds (and
/// where walking from them leads) and from the gaits at its present parameters, each scaled
/// to the held value (`scaled_guess`); distinct gaits sorted by period and named by the walker.
pub fn find_fixed_stride_gaits<W: Walker<N>, const N: usize>(
    walker: &W,
    options: Options,
    spec: &FixedStride,
) -> FixedStrideSearch<N> {
    let u = walker.params().get(&spec.param);
    let newton = NewtonOptions::default();
    let mut guesses: Vec<[f64; N]> =
        super::find_gaits(walker, options).gaits.iter().map(|g| g.fixed_point.state).collect();
    guesses.extend(seeds_with_attractors(walker, options));
    let mut found: Vec<(W, FixedPoint<N>)> = Vec::new();
    let mut failures = Vec::new();
    for g in guesses {
        let Some((x0, u0)) = scaled_guess(spec, &g, u) else { continue };
        match fixed_stride_point(walker, options, spec, &x0, u0, &newton) {
            Ok((w, fp)) => {
                let value = w.params().get(&spec.param);
                let walking = fp.stride.period > 0.0 && w.step_length(&fp.stride.pre) > 1e-9;
                let new = found.iter().all(|(wo, o)| {
                    let d = (0..N).map(|k| (o.state[k] - fp.state[k]).abs()).fold(0.0, f64::max);
                    d.max((wo.params().get(&spec.param) - value).abs()) > SAME_GAIT
                });
                if walking && new {
                    found.push((w, fp));
                }
            }
            Err(e) => failures.push(e.to_string()),
        }
    }
    found.sort_by(|a, b| a.1.stride.period.total_cmp(&b.1.stride.period));
    let names = walker.gait_names(found.len());
    let mut gaits = Vec::new();
    for ((w, fp), name) in found.into_iter().zip(names) {
        let value = w.params().get(&spec.param);
        match gait_from_fixed_point(&w, name, fp) {
            Ok(gait) => gaits.push(FixedStrideGait { value, gait }),
            Err(e) => failures.push(e.to_string()),
        }
    }
    FixedStrideSearch { gaits, failures }
}
