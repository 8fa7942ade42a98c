//! Ballistic walking: Mochon and McMahon (1980), "Ballistic walking", J. Biomech. 13:49-57.
//! The swing phase of a step as a two-point boundary-value problem: no muscle acts during the
//! swing, so the legs move under gravity alone between two given heel strikes.
//!
//! The legs are the compass gait's (`walkers/compass.rs`: the stance leg an inverted pendulum
//! about its foot, the swing leg a pendulum from the hip, point masses `m` on each and `mh` at
//! the hip), on level ground or a slope `gamma`. A step of length `L` places both feet on the
//! ground, the legs symmetric about the slope normal at the half-angle `alpha` with
//! `2 l sin(alpha) = L`:
//!   start  theta_st = gamma - alpha,   theta_sw = gamma + alpha,
//!   end    theta_st = gamma + alpha,   theta_sw = gamma - alpha   (at the step time `T`).
//! Shooting (`ballistic_shoot.rs`): Newton's method on the two unknown starting rates
//! `(theta_st', theta_sw')` so that the flow of the unpowered double pendulum reaches the end
//! angles at `T`, with the exact Jacobian of the variational equations. A step is possible
//! when the shooting converges and the ground's normal force on the stance foot stays positive
//! throughout (Mochon and McMahon's condition); the swing foot's passage through the ground at
//! mid-swing is ignored, as for the compass gait (the kneed swing, `ballistic_knee.rs`, lifts
//! it).
//!
//! The reference time is the swing leg's natural half-period as a pendulum about a fixed
//! hip, small amplitude: `T_n = pi sqrt(b / g)` for its point mass at `b` from the hip.

use super::ballistic_shoot::{Lowest, check_time, grid, half_angle, sample_swing, shoot};
use crate::error::Result;
use crate::num::Options;
use crate::walkers::{CompassGait, Walker, ground_reaction, slope_components};

pub use super::ballistic_shoot::ANGLE_TOLERANCE;

/// A solved swing: the starting rates that join the two heel strikes, and its checks.
#[derive(Clone, Debug, PartialEq)]
pub struct BallisticStep {
    /// Step length \[m\] and step time \[s\].
    pub length: f64,
    pub time: f64,
    /// State `(theta_st, theta_sw, theta_st', theta_sw')` just after the first heel strike.
    pub start: [f64; 4],
    /// State at the step time, just before the second heel strike.
    pub end: [f64; 4],
    /// Smallest normal force of the ground on the stance foot along the swing \[N\], and when.
    pub min_normal_force: f64,
    pub min_normal_force_at: f64,
    pub iterations: usize,
}

impl BallisticStep {
    /// Whether the ground only pushes: the normal force stays positive through the swing.
    pub fn feasible(&self) -> bool {
        self.min_normal_force > 0.0
    }
}

/// The half-angle between the legs of a step of length `length`, `asin(L / (2 l))`.
pub fn step_half_angle(walker: &CompassGait, length: f64) -> Result<f64> {
    half_angle(walker.l, length)
}

/// The swing leg's natural half-period about a fixed hip, `pi sqrt(b / g)` \[s\].
pub fn natural_swing_time(walker: &CompassGait) -> f64 {
    std::f64::consts::PI * (walker.b / walker.g).sqrt()
}

/// Start guess: the small-angle motion with the legs' masses small against the hip's,
/// `theta_st'' = (g/l) theta_st`, `theta_sw'' = (g/b) (theta_st - theta_sw)` about the slope
/// normal (the swing leg hangs from a hip that moves with the stance leg), solved in closed
/// form for the starting rates.
pub fn linear_start_rates(l: f64, b: f64, g: f64, alpha: f64, time: f64) -> [f64; 2] {
    let (lam, om) = ((g / l).sqrt(), (g / b).sqrt());
    // theta_st = -alpha cosh(lam t) + B sinh(lam t), theta_st(T) = alpha
    let big_b = alpha * (1.0 + (lam * time).cosh()) / (lam * time).sinh();
    // theta_sw = C theta_st + D cos(om t) + E sin(om t), C = om^2 / (om^2 + lam^2)
    let cc = om * om / (om * om + lam * lam);
    let d = alpha + cc * alpha;
    let e = (-alpha - cc * alpha - d * (om * time).cos()) / (om * time).sin();
    [lam * big_b, cc * lam * big_b + om * e]
}

/// Solve the swing from `length` \[m\] and `time` \[s\], from `guess` (the starting rates) and,
/// when there is none or it fails, from the small-angle closed form.
pub fn solve(
    walker: &CompassGait,
    length: f64,
    time: f64,
    guess: Option<[f64; 2]>,
    options: Options,
) -> Result<BallisticStep> {
    match solve_from(walker, length, time, guess, options) {
        Err(_) if guess.is_some() => solve_from(walker, length, time, None, options),
        step => step,
    }
}

/// [`solve`] from `guess` or, with none, from the small-angle closed form.
fn solve_from(
    walker: &CompassGait,
    length: f64,
    time: f64,
    guess: Option<[f64; 2]>,
    options: Options,
) -> Result<BallisticStep> {
    check_time(time)?;
    let alpha = step_half_angle(walker, length)?;
    let gamma = walker.slope();
    let w = guess.unwrap_or_else(|| linear_start_rates(walker.l, walker.b, walker.g, alpha, time));
    let shot = shoot(
        walker,
        0,
        &[gamma - alpha, gamma + alpha],
        &w,
        &[gamma + alpha, gamma - alpha],
        time,
        options,
    )?;
    let mut force = Lowest::new();
    sample_swing(walker, 0, &shot.start, time, options, |t, x| {
        force.see(t, slope_components(gamma, ground_reaction(walker, 0, x)).0)
    })?;
    Ok(BallisticStep {
        length,
        time,
        start: shot.start,
        end: shot.end,
        min_normal_force: force.value,
        min_normal_force_at: force.at,
        iterations: shot.iterations,
    })
}

/// One cell of a grid of step lengths and times: the solved swing, or why there is none.
#[derive(Clone, Debug)]
pub struct BallisticCell {
    pub length: f64,
    pub time: f64,
    pub step: std::result::Result<BallisticStep, String>,
}

/// Solve every `(length, time)` pair, lengths outer; each cell starts Newton's method from
/// the last solved cell's rates when it has one (the solutions change smoothly along a row),
/// and from the small-angle closed form otherwise or when that fails.
pub fn ballistic_grid(
    walker: &CompassGait,
    lengths: &[f64],
    times: &[f64],
    options: Options,
) -> Result<Vec<BallisticCell>> {
    for &length in lengths {
        step_half_angle(walker, length)?;
    }
    let cells = grid(
        lengths,
        times,
        |length, time, guess| solve(walker, length, time, guess, options),
        |s: &BallisticStep| [s.start[2], s.start[3]],
    );
    Ok(cells.into_iter().map(|(length, time, step)| BallisticCell { length, time, step }).collect())
}
