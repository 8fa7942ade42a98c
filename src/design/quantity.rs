//! The measures a design search can optimise or bound, each a function `m(x, p)` of a
//! start-of-step state `x` and the walker's parameters `p`, taken at the gait `x = x*(p)`.

use super::DesignError;
use crate::error::Result;
use crate::gait::{PassageSpec, PassageStats, Roughness, StrideMap, Terrain, check_tiltable, collision_loss};
use crate::gait::{StrideFailure, fall_cause, first_passage, modes, spectral_radius};
use crate::hybrid::{Sample, simulate};
use crate::num::Options;
use crate::walkers::Walker;

/// The names `--objective` and `--subject-to` take.
pub const QUANTITY_NAMES: &str = "max-multiplier, speed, cost-of-transport, clearance, knee-margin, mfpt:SD";

/// Monte Carlo walkers behind `mfpt:SD`, and the steps after which one is censored: at most
/// `MFPT_WALKERS * MFPT_CENSOR` strides a design.
pub const MFPT_WALKERS: usize = 100;
pub const MFPT_CENSOR: usize = 1000;

/// The terrain seed of `mfpt:SD`, the same for every design (common random numbers, so that
/// two designs are compared on the same ground).
const MFPT_SEED: u64 = 1;

/// Samples per step for the measures taken along the motion.
const SAMPLES_PER_STEP: f64 = 400.0;

/// Whether a measure is better small or large.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Sense {
    Minimise,
    Maximise,
}

impl Sense {
    /// `+1` to minimise, `-1` to maximise: the cost is `sign * value`.
    pub fn sign(self) -> f64 {
        if self == Sense::Minimise { 1.0 } else { -1.0 }
    }

    pub fn verb(self) -> &'static str {
        if self == Sense::Minimise { "minimise" } else { "maximise" }
    }
}

/// A measure of a gait.
#[derive(Clone, Debug, PartialEq)]
pub enum Quantity {
    /// Largest modulus of the stride Jacobian's eigenvalues, `|z|max` (minimised).
    MaxMultiplier,
    /// Step length over step period.
    Speed,
    /// Energy lost at the impacts per weight and distance (minimised).
    CostOfTransport,
    /// Height of the swing foot's lowest point above the ground as it passes the stance
    /// foot (mid-stance, where a straight-legged walker scuffs).
    Clearance,
    /// Least locking torque of the stance knee over the step (> 0: the knee stays locked).
    KneeMargin,
    /// Mean steps to failure by Monte Carlo on normal slope changes of this standard
    /// deviation \[rad\].
    Mfpt { sd: f64 },
}

impl Quantity {
    pub fn parse(text: &str) -> Result<Quantity> {
        Ok(match text.trim() {
            "max-multiplier" => Quantity::MaxMultiplier,
            "speed" => Quantity::Speed,
            "cost-of-transport" => Quantity::CostOfTransport,
            "clearance" => Quantity::Clearance,
            "knee-margin" => Quantity::KneeMargin,
            "basin" => {
                return Err(DesignError::BasinNotOffered.into());
            }
            t if t.starts_with("mfpt:") => {
                let v = &t[5..];
                let sd: f64 = v
                    .parse()
                    .ok()
                    .filter(|s: &f64| s.is_finite())
                    .ok_or_else(|| DesignError::SpreadNotNumber { text: t.into(), value: v.into() })?;
                if !(sd > 0.0 && sd <= 1.0) {
                    return Err(DesignError::SpreadOutOfRange { text: t.into(), value: v.into() }.into());
                }
                Quantity::Mfpt { sd }
            }
            t => return Err(DesignError::UnknownMeasure { name: t.into(), known: QUANTITY_NAMES }.into()),
        })
    }

    pub fn name(&self) -> String {
        match self {
            Quantity::MaxMultiplier => "max-multiplier".into(),
            Quantity::Speed => "speed".into(),
            Quantity::CostOfTransport => "cost-of-transport".into(),
            Quantity::Clearance => "clearance".into(),
            Quantity::KneeMargin => "knee-margin".into(),
            Quantity::Mfpt { sd } => format!("mfpt:{}", crate::io::shortest(*sd)),
        }
    }

    pub fn sense(&self) -> Sense {
        match self {
            Quantity::MaxMultiplier | Quantity::CostOfTransport => Sense::Minimise,
            _ => Sense::Maximise,
        }
    }

    /// The measure's unit for `walker`.
    pub fn unit<W: Walker<N>, const N: usize>(&self, walker: &W) -> String {
        let u = walker.units();
        match self {
            Quantity::MaxMultiplier | Quantity::CostOfTransport => "1".into(),
            Quantity::Speed => format!("{}/{}", u.length, u.time),
            Quantity::Clearance => u.length.into(),
            Quantity::KneeMargin => knee_column(walker)
                .and_then(|i| {
                    let c = walker.sample_columns()[i].clone();
                    c.split_once('[').map(|(_, r)| r.trim_end_matches(']').to_string())
                })
                .unwrap_or_else(|| u.energy.into()),
            Quantity::Mfpt { .. } => "steps".into(),
        }
    }

    /// Whether the measure is a smooth function of the design (the Monte Carlo MFPT is not).
    pub fn smooth(&self) -> bool {
        !matches!(self, Quantity::Mfpt { .. })
    }

    /// Whether the measure is taken along the motion (samples of one step).
    fn needs_samples(&self) -> bool {
        matches!(self, Quantity::Clearance | Quantity::KneeMargin)
    }

    /// Check that `walker` has what the measure needs, naming the walker when it does not.
    pub fn check_available<W: Walker<N>, const N: usize>(&self, walker: &W) -> Result<()> {
        match self {
            Quantity::KneeMargin if knee_column(walker).is_none() => Err(DesignError::MeasureNotAvailable {
                model: walker.name().into(),
                reason: "reports no stance knee torque, so 'knee-margin' does not apply (walker files with knees do)",
            }
            .into()),
            Quantity::Clearance if feet(walker).is_none() => Err(DesignError::MeasureNotAvailable {
                model: walker.name().into(),
                reason: "has no swing foot and stance foot to measure 'clearance' between",
            }
            .into()),
            Quantity::Mfpt { .. } => check_tiltable(walker),
            _ => Ok(()),
        }
    }
}

/// Column of the stance knee's torque among the walker's sample columns.
fn knee_column<W: Walker<N>, const N: usize>(walker: &W) -> Option<usize> {
    walker.sample_columns().iter().position(|c| c.starts_with("stance_knee_torque"))
}

/// Indices of the stance and swing feet among the walker's pose joints.
fn feet<W: Walker<N>, const N: usize>(walker: &W) -> Option<(usize, usize)> {
    let x = walker.gait_seeds().into_iter().next().unwrap_or([0.0; N]);
    let (joints, _) = walker.pose(&x);
    let stance = joints.iter().position(|j| j.name == "stance foot")?;
    let swing = joints.iter().position(|j| j.name == "swing foot")?;
    Some((stance, swing))
}

/// The measures `quantities` of the step from `x` of `walker`, or why they could not be got.
pub fn measure<W: Walker<N>, const N: usize>(
    walker: &W,
    options: Options,
    quantities: &[Quantity],
    x: &[f64; N],
) -> std::result::Result<Vec<f64>, String> {
    let mut map = StrideMap::new(walker, options);
    let wants_jacobian = quantities.contains(&Quantity::MaxMultiplier);
    let stride = if wants_jacobian { map.stride_with_jacobian(x) } else { map.stride(x) }
        .map_err(|f| format!("the step fell: {}", fall_cause(&f)))?;
    if walker.impact_admissible(&stride.pre) == Some(false) {
        return Err("heel-strike impulse not physical".into());
    }
    let samples = if quantities.iter().any(Quantity::needs_samples) {
        let dt = stride.period / SAMPLES_PER_STEP;
        let traj = simulate(walker, options, x, 1, walker.step_time_limit(), Some(dt));
        if !traj.outcome.is_completed() {
            return Err(format!("the step fell: {}", fall_cause(&StrideFailure(traj.outcome))));
        }
        traj.samples.into_iter().map(|(_, s)| s).collect()
    } else {
        Vec::new()
    };
    let length = walker.step_length(&stride.pre);
    let mut out = Vec::with_capacity(quantities.len());
    for q in quantities {
        let v = match q {
            Quantity::MaxMultiplier => {
                let jac = stride.jacobian.expect("asked for the Jacobian");
                spectral_radius(&modes(&jac).map_err(|e| e.to_string())?)
            }
            Quantity::Speed => length / stride.period,
            Quantity::CostOfTransport => {
                let last = walker.mode_names().len() - 1;
                (collision_loss(walker, last, &stride.pre, &stride.next) + stride.switch_loss)
                    / (walker.weight() * length)
            }
            Quantity::KneeMargin => knee_margin(walker, &samples)?,
            Quantity::Clearance => clearance(walker, &samples)?,
            Quantity::Mfpt { sd } => mfpt(walker, options, x, *sd)?,
        };
        if v.is_nan() {
            return Err(format!("{} is not a number here", q.name()));
        }
        out.push(v);
    }
    Ok(out)
}

/// `min` over the step of the stance knee's locking torque.
fn knee_margin<W: Walker<N>, const N: usize>(
    walker: &W,
    samples: &[Sample<N>],
) -> std::result::Result<f64, String> {
    let k = knee_column(walker).ok_or("no stance knee torque")?;
    Ok(samples.iter().map(|s| walker.sample_values(s.mode, &s.state)[k]).fold(f64::INFINITY, f64::min))
}

/// The swing foot's height above the ground where it passes the stance foot along the
/// ground, interpolated linearly between the samples either side. The height is the
/// walker's `swing_clearance` column when it has one (the lowest point of an arc foot), else
/// the swing foot point's height.
fn clearance<W: Walker<N>, const N: usize>(
    walker: &W,
    samples: &[Sample<N>],
) -> std::result::Result<f64, String> {
    let (stance, swing) = feet(walker).ok_or("no feet")?;
    let column = walker.sample_columns().iter().position(|c| c.starts_with("swing_clearance"));
    let (s, c) = walker.slope().sin_cos();
    let at = |smp: &Sample<N>| {
        let (j, _) = walker.pose(&smp.state);
        let (a, b) = (j[stance].at, j[swing].at);
        // along the ground (t = (cos, -sin)) and above it (n = (sin, cos))
        let ahead = (b[0] - a[0]) * c - (b[1] - a[1]) * s;
        let height = match column {
            Some(k) => walker.sample_values(smp.mode, &smp.state)[k],
            None => b[0] * s + b[1] * c,
        };
        (ahead, height)
    };
    let mut last: Option<(f64, f64)> = None;
    for smp in samples {
        let now = at(smp);
        if let Some((a0, h0)) = last
            && a0 < 0.0
            && now.0 >= 0.0
        {
            let f = -a0 / (now.0 - a0);
            return Ok(h0 + f * (now.1 - h0));
        }
        last = Some(now);
    }
    Err("the swing foot never passes the stance foot".into())
}

/// Mean steps to failure from `x` on normal slope changes of standard deviation `sd`; when no
/// walker falls, the steps walked, a lower bound.
fn mfpt<W: Walker<N>, const N: usize>(
    walker: &W,
    options: Options,
    x: &[f64; N],
    sd: f64,
) -> std::result::Result<f64, String> {
    let spec = PassageSpec {
        start: *x,
        terrain: Terrain { roughness: Roughness::Normal { sd }, seed: MFPT_SEED },
        max_steps: MFPT_CENSOR,
        walkers: MFPT_WALKERS,
        batch: MFPT_WALKERS,
        rel_tol: 0.0,
        min_falls: 0,
        integrator: options,
    };
    let walks = first_passage(walker, &spec, None, &[], &|_, _| {}).map_err(|e| e.to_string())?;
    let stats = PassageStats::of(&walks);
    Ok(if stats.falls == 0 { stats.steps as f64 } else { stats.mean })
}
