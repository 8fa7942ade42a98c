//! Ballistic walking with a knee: Mochon and McMahon (1980), "Ballistic walking: an improved
//! model", Math. Biosci. 52:241-260, after their "Ballistic walking", J. Biomech. 13:49-57.
//!
//! The stance leg is rigid (its knee locked), an inverted pendulum about its foot; the swing
//! leg is a thigh and a shank (with the foot) joined at a free knee; the head, arms and trunk
//! ride at the hip. The mechanism is a kneed walker file's (`walkers/mech_walker`, evaluated
//! by the planar multibody engine `mech`): its mode 0, `knee free`, is exactly this swing, so
//! the shooting runs on that vector field and its dual-number variational equations rather
//! than on a second set of equations of motion. Masses are what the file gives: point masses
//! (`chen-kneed`) or segments with inertia (`models/ballistic/human-knee.toml`, Winter 2009).
//!
//! State `(theta_st, theta_th, theta_sh, rates)`, each link's angle from the vertical, positive
//! leaning forward; the knee's flexion is `phi = theta_sh - theta_th` (the knee-strike guard's
//! sign: `phi > 0` flexed, `phi < 0` hyperextended). With legs of length `l` (thigh plus
//! shank) and a step of length `L`, `2 l sin(alpha) = L`, the swing knee straight at toe-off
//! and reaching full extension exactly at heel strike:
//!   start  theta_st = gamma - alpha,  theta_th = theta_sh = gamma + alpha,
//!   end    theta_st = gamma + alpha,  theta_th = theta_sh = gamma - alpha   (at T).
//! The unknowns are the three starting rates; the targets the three end angles (`phi(T) = 0`
//! is `theta_sh(T) = theta_th(T)`). A step is possible when the shooting converges, the
//! stance foot's normal force stays positive and the knee never hyperextends (`phi >= 0`
//! along the swing, flexing at toe-off and extending into the stop at heel strike). The swing
//! foot's clearance is its lowest height above the ground over the middle half of the swing,
//! `T/4 <= t <= 3T/4` (at the two ends it is on the ground by construction).

use super::BallisticError;
use super::ballistic::linear_start_rates;
use super::ballistic_shoot::{Lowest, Shot, check_time, grid, half_angle, sample_swing, shoot};
use crate::error::Result;
use crate::hybrid::HybridModel;
use crate::mech;
use crate::num::Options;
use crate::walkers::{MechPlant, Walker};

/// Knee flexion below which the knee counts as hyperextended \[rad\]: round-off about the
/// stop at the two ends, where the knee is straight by construction.
const KNEE_SLACK: f64 = 1e-9;
/// First guesses of the knee's starting rate, added to the thigh's \[rad/s\]: the knee
/// flexes after toe-off, by an amount Newton's method does not know in advance. From a knee
/// rate of zero Newton's method finds the time-symmetric swing whose knee hyperextends in its
/// first half (the leg straight and vertical at mid-swing, the foot touching the ground), so
/// the flexing guesses come first.
const KNEE_RATE_GUESSES: [f64; 5] = [5.0, 2.0, 10.0, 0.0, -2.0];

/// A solved kneed swing and its checks along the way.
#[derive(Clone, Debug, PartialEq)]
pub struct KneedStep {
    /// Step length \[m\] and step time \[s\].
    pub length: f64,
    pub time: f64,
    /// State `(theta_st, theta_th, theta_sh, rates)` just after the first heel strike (toe-off
    /// of the swing leg) and at the step time, just before the second heel strike.
    pub start: [f64; 6],
    pub end: [f64; 6],
    /// Smallest normal force of the ground on the stance foot \[N\].
    pub min_normal_force: Lowest,
    /// Smallest knee flexion `theta_sh - theta_th` strictly inside the swing \[rad\].
    pub min_knee_flexion: Lowest,
    /// Largest knee flexion \[rad\].
    pub max_knee_flexion: f64,
    /// Lowest height of the swing foot above the ground over `T/4 <= t <= 3T/4` \[m\].
    pub clearance: Lowest,
    pub iterations: usize,
}

impl KneedStep {
    /// Knee flexion rate at toe-off and at heel strike \[rad/s\].
    pub fn knee_rates(&self) -> (f64, f64) {
        (self.start[5] - self.start[4], self.end[5] - self.end[4])
    }
    /// Whether the knee stays on the flexed side: flexion never below zero inside the swing,
    /// flexing (or still) at toe-off and extending (or still) into the stop at heel strike.
    pub fn hyperextends(&self) -> bool {
        let (w0, w1) = self.knee_rates();
        self.min_knee_flexion.value < -KNEE_SLACK || w0 < 0.0 || w1 > 0.0
    }
    /// The ground only pushes and the knee never hyperextends.
    pub fn feasible(&self) -> bool {
        self.min_normal_force.value > 0.0 && !self.hyperextends()
    }
    /// The swing foot stays above the ground over the middle of the swing.
    pub fn clears(&self) -> bool {
        self.clearance.value > 0.0
    }
}

/// The walker must be a passive kneed one the swing geometry fits: knees, no torso, point
/// feet, a knee that locks straight.
pub fn check_kneed(walker: &MechPlant<6>) -> Result<()> {
    let m = &walker.model;
    let why = if m.knees.is_none() {
        Some("it has no knees")
    } else if m.torso.is_some() {
        Some("it has a torso")
    } else if m.radius != 0.0 {
        Some("its feet are round (the step geometry takes point feet)")
    } else if m.knee_stop != 0.0 {
        Some("its knee stop is not straight (knee.angle must be 0)")
    } else {
        None
    };
    match why {
        Some(reason) => Err(BallisticError::NotKneed { model: walker.name().into(), reason }.into()),
        None => Ok(()),
    }
}

/// The swing leg as a rigid pendulum (knee locked) about a fixed hip, from the mechanism:
/// its moment of inertia about the hip `I = e^T M e` with `e = (0, 1, 1)` (the thigh and shank
/// turning together, the stance leg still), and its gravity moment `m d g`, from the potential
/// energy `V(s) = V0 - m d g cos s` of the leg turned by `s` from hanging:
/// `m d g = (V(pi) - V(0)) / 2`. Returns `(I, m d g)`.
pub fn swing_pendulum(walker: &MechPlant<6>) -> (f64, f64) {
    let model = &walker.model;
    let hanging = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0];
    let m = mech::mass_matrix(model, 0, &hanging);
    let inertia = m[1][1] + 2.0 * m[1][2] + m[2][2];
    let pi = std::f64::consts::PI;
    let up = [0.0, pi, pi, 0.0, 0.0, 0.0];
    let mdg = (mech::potential_energy(model, &up) - mech::potential_energy(model, &hanging)) / 2.0;
    (inertia, mdg)
}

/// The swing leg's natural half-period as a rigid pendulum about a fixed hip, small
/// amplitude: `pi sqrt(I / (m d g))` \[s\] (for a point mass at `b`, `pi sqrt(b / g)`).
pub fn kneed_natural_swing_time(walker: &MechPlant<6>) -> f64 {
    let (i, mdg) = swing_pendulum(walker);
    std::f64::consts::PI * (i / mdg).sqrt()
}

/// The legs' length, thigh plus shank \[m\].
pub fn kneed_leg_length(walker: &MechPlant<6>) -> f64 {
    walker.model.leg_length()
}

/// First guesses of the three starting rates: the stiff small-angle closed form
/// (`linear_start_rates`) with the swing leg's equivalent pendulum length `I / (m d)`, the
/// shank starting with the thigh's rate plus each of [`KNEE_RATE_GUESSES`].
fn first_guesses(walker: &MechPlant<6>, alpha: f64, time: f64) -> Vec<[f64; 3]> {
    let (i, mdg) = swing_pendulum(walker);
    let g = walker.model.gravity;
    let b = i * g / mdg;
    let [w_st, w_sw] = linear_start_rates(kneed_leg_length(walker), b, g, alpha, time);
    KNEE_RATE_GUESSES.iter().map(|k| [w_st, w_sw, w_sw + k]).collect()
}

/// Solve the kneed swing from `length` \[m\] and `time` \[s\]: from `guess` (the three starting
/// rates, as a grid's row continues) and then from each first guess in turn, keeping the
/// first swing that is possible ([`KneedStep::feasible`]). The problem has several solutions,
/// so a converged swing that is not possible does not end the search; when no guess gives a
/// possible one, the first converged swing is returned (with its failed checks), and when
/// none converges, the last failure.
pub fn solve_kneed(
    walker: &MechPlant<6>,
    length: f64,
    time: f64,
    guess: Option<[f64; 3]>,
    options: Options,
) -> Result<KneedStep> {
    check_kneed(walker)?;
    check_time(time)?;
    let alpha = half_angle(kneed_leg_length(walker), length)?;
    let gamma = walker.slope();
    let angles = [gamma - alpha, gamma + alpha, gamma + alpha];
    let target = [gamma + alpha, gamma - alpha, gamma - alpha];
    let mut last_err = None;
    let mut first_converged = None;
    for g in guess.into_iter().chain(first_guesses(walker, alpha, time)) {
        let step = shoot(walker, 0, &angles, &g, &target, time, options)
            .and_then(|shot| checked_step(walker, length, time, &shot, options));
        match step {
            Ok(s) if s.feasible() => return Ok(s),
            Ok(s) => {
                first_converged.get_or_insert(s);
            }
            Err(e) => last_err = Some(e),
        }
    }
    match first_converged {
        Some(s) => Ok(s),
        None => Err(last_err.expect("at least one guess was tried")),
    }
}

/// The checks along a solved swing: the normal force, the knee's flexion and the swing
/// foot's clearance.
fn checked_step(
    walker: &MechPlant<6>,
    length: f64,
    time: f64,
    shot: &Shot<6>,
    options: Options,
) -> Result<KneedStep> {
    let (mut force, mut knee, mut clearance) = (Lowest::new(), Lowest::new(), Lowest::new());
    let mut max_knee = f64::NEG_INFINITY;
    sample_swing(walker, 0, &shot.start, time, options, |t, x| {
        force.see(t, walker.ground_reaction(0, x, &[])[1]);
        let phi = x[2] - x[1];
        max_knee = max_knee.max(phi);
        if t > 0.0 && t < time {
            knee.see(t, phi);
        }
        if (0.25 * time..=0.75 * time).contains(&t) {
            clearance.see(t, walker.swing_foot(x).0);
        }
    })?;
    Ok(KneedStep {
        length,
        time,
        start: shot.start,
        end: shot.end,
        min_normal_force: force,
        min_knee_flexion: knee,
        max_knee_flexion: max_knee,
        clearance,
        iterations: shot.iterations,
    })
}

/// The energy of the swing's state (the multibody engine's, mode 0) \[J\].
pub fn kneed_energy(walker: &MechPlant<6>, x: &[f64; 6]) -> f64 {
    walker.energy(0, x)
}

/// One cell of a grid of step lengths and times.
#[derive(Clone, Debug)]
pub struct KneedCell {
    pub length: f64,
    pub time: f64,
    pub step: std::result::Result<KneedStep, String>,
}

/// Solve every `(length, time)` pair, lengths outer, each row continuing from its last solved
/// cell (the shared `ballistic_shoot::grid`).
pub fn kneed_grid(
    walker: &MechPlant<6>,
    lengths: &[f64],
    times: &[f64],
    options: Options,
) -> Result<Vec<KneedCell>> {
    check_kneed(walker)?;
    for &length in lengths {
        half_angle(kneed_leg_length(walker), length)?;
    }
    let cells = grid(
        lengths,
        times,
        |length, time, guess| solve_kneed(walker, length, time, guess, options),
        |s: &KneedStep| [s.start[3], s.start[4], s.start[5]],
    );
    Ok(cells.into_iter().map(|(length, time, step)| KneedCell { length, time, step }).collect())
}
