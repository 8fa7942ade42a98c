//! Forward simulation of the nine-segment model on a trial (seed 004, Fig. 3): from the
//! measured state at a right foot strike, the joint moments of the whole-body inverse dynamics
//! ([`crate::human::inverse`]) drive the model through the trial's phase sequence for one gait
//! cycle, and the simulated joint angles are compared with the measured ones.
//!
//! Between two frames the phase is the trial's ([`foot_contact`]) and the moments are
//! interpolated linearly; the model is integrated by the adaptive integrator under the phase's
//! constraints ([`NineSegment`]) and projected back onto them after every frame. When a contact
//! starts, the new point is held where it is along the ground and at the height of the measured
//! point (`Holds`), the configuration moved there by mass-weighted Gauss-Newton steps and the
//! velocity by the `M`-orthogonal projection (a plastic impact).
//!
//! Open loop the model is unstable and leaves the measured motion; tracking adds PD feedback on
//! the measured trajectory `q_m(t)` (the frames joined by cubic Hermite pieces through their
//! `(q, v)`) to the six hip, knee and ankle moments (the toes are locked):
//! `u = u_id + K_p (q_m - q) + K_d (q_m' - q')` on the joint coordinates.
//!
//! The measured motion does not fit the model's contacts exactly: the rigid sole and locked
//! toes cannot roll as the shod foot does (the measured heel, ball and toe tip of the model
//! geometry move 1 to 2 cm up and down while in contact), so the tracked model keeps a few
//! degrees of ankle error, and the feedback fights the contacts through the closed chain.

use crate::human::error::{HumanError, Result, out_of_range};
use crate::human::inverse::{WholeBodyInverse, foot_contact};
use crate::human::nine_segment::{ContactMargins, FootLoad, NU, NineSegment, Phase};
use crate::human::trial_motion::{NQ, TrialMotion};
use crate::mech::multibody::Constraint;
use crate::num::{
    Integrator, Method, NumError, OdeSystem, Options, Rosenbrock, RosenbrockOptions, Stats, StiffSystem,
};
use std::cell::RefCell;

/// The six driven joints (hip, knee, ankle; left, right) as indices into the moments `u`.
pub const DRIVEN: [usize; 6] = [0, 1, 2, 4, 5, 6];
/// Their names.
pub const DRIVEN_NAMES: [&str; 6] = ["hip_l", "knee_l", "ankle_l", "hip_r", "knee_r", "ankle_r"];

/// Feedback on the measured trajectory.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Tracking {
    /// Open loop: the inverse-dynamics moments alone.
    None,
    /// `K_p` [N m/rad], `K_d` [N m s/rad] on each joint.
    Pd { kp: f64, kd: f64 },
}

impl Tracking {
    pub fn label(&self) -> &'static str {
        match self {
            Tracking::None => "none",
            Tracking::Pd { .. } => "pd",
        }
    }
}

/// Which inverse-dynamics moments drive the model.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Moments {
    /// With each foot's plate load.
    Plates,
    /// From kinematics alone.
    Kinematic,
}

/// The integrator of a simulation.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stepper {
    /// Dormand-Prince 8(5,3), explicit ([`crate::num::Method::Dop853`]).
    Dop853,
    /// The Rosenbrock-W method ROS34PW2, linearly implicit ([`crate::num::rosenbrock`]): the
    /// tracked model is stiff (the PD feedback on the light feet gives damping rates `kd / I`
    /// of the order of 10^4 /s, which bound an explicit method's step), and at tolerance 1e-4
    /// this takes a third of dop853's right-hand sides; at 1e-8 its order 3 needs more steps
    /// than dop853's stability does (README, Speed).
    Ros34pw2,
}

impl Stepper {
    pub fn label(&self) -> &'static str {
        match self {
            Stepper::Dop853 => "dop853",
            Stepper::Ros34pw2 => "ros34pw2",
        }
    }
}

/// What to simulate.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SimulationSettings {
    pub tracking: Tracking,
    pub moments: Moments,
    /// Which gait cycle: right foot strike `stride` to the next.
    pub stride: usize,
    /// Tolerance (relative and absolute) of the integrator.
    pub tol: f64,
    /// The integrator ([`SimulationSettings::new`]: dop853).
    pub stepper: Stepper,
    /// A joint farther than this from the measured angle has departed \[rad\].
    pub departure: f64,
    /// The run stops when a joint is farther than this \[rad\].
    pub give_up: f64,
}

impl SimulationSettings {
    pub fn new(tracking: Tracking) -> SimulationSettings {
        SimulationSettings {
            tracking,
            stepper: Stepper::Dop853,
            moments: Moments::Plates,
            stride: 1,
            tol: 1e-8,
            departure: 5f64.to_radians(),
            give_up: 30f64.to_radians(),
        }
    }
}

/// The state at one frame.
#[derive(Debug, Clone, PartialEq)]
pub struct SimSample {
    pub time: f64,
    pub phase: Phase,
    pub q: [f64; NQ],
    pub v: [f64; NQ],
    /// The measured coordinates at this time.
    pub q_measured: [f64; NQ],
    /// The moments applied and their inverse-dynamics part [N m].
    pub u: [f64; NU],
    pub u_inverse: [f64; NU],
    /// Each foot's ground reaction (left, right).
    pub loads: [FootLoad; 2],
    pub margins: ContactMargins,
}

impl SimSample {
    /// Simulated minus measured angle of each driven joint \[rad\].
    pub fn joint_errors(&self) -> [f64; 6] {
        std::array::from_fn(|k| {
            let j = 3 + DRIVEN[k];
            self.q[j] - self.q_measured[j]
        })
    }
}

/// When a joint first left the measured motion.
#[derive(Debug, Clone, PartialEq)]
pub struct Departure {
    /// A name of [`DRIVEN_NAMES`].
    pub joint: &'static str,
    /// Time \[s\] (between two frames, by linear interpolation of the error).
    pub time: f64,
    /// Share of the gait cycle [%].
    pub percent: f64,
}

/// A simulated gait cycle.
#[derive(Debug, Clone)]
pub struct Simulation {
    pub settings: SimulationSettings,
    pub start: f64,
    pub end: f64,
    /// One sample per frame, from the start.
    pub samples: Vec<SimSample>,
    pub departure: Option<Departure>,
    /// Why the run ended before `end`, if it did.
    pub stopped: Option<String>,
    /// Phase changes along the run.
    pub phase_changes: usize,
    pub stats: Stats,
}

impl Simulation {
    pub fn percent(&self, t: f64) -> f64 {
        100.0 * (t - self.start) / (self.end - self.start)
    }

    /// RMS over the samples of each driven joint's angle error \[rad\], and of the HAT's.
    pub fn rms_errors(&self) -> ([f64; 6], f64) {
        let n = self.samples.len().max(1) as f64;
        let mut out = [0.0; 6];
        let mut hat = 0.0;
        for s in &self.samples {
            for (o, e) in out.iter_mut().zip(s.joint_errors()) {
                *o += e * e;
            }
            hat += (s.q[2] - s.q_measured[2]).powi(2);
        }
        (out.map(|x| (x / n).sqrt()), (hat / n).sqrt())
    }

    /// The feedback's share of the driven moments: RMS of `u - u_id` over RMS of `u`, over the
    /// samples and the six driven joints.
    pub fn feedback_share(&self) -> f64 {
        let (mut fb, mut tot) = (0.0, 0.0);
        for s in &self.samples {
            for k in DRIVEN {
                fb += (s.u[k] - s.u_inverse[k]).powi(2);
                tot += s.u[k].powi(2);
            }
        }
        if tot > 0.0 { (fb / tot).sqrt() } else { 0.0 }
    }

    /// The first sample whose contacts are not physical (a normal force not positive, or a force
    /// outside the friction cone), and how many are not.
    pub fn unphysical_contacts(&self) -> (Option<&SimSample>, usize) {
        let bad = |s: &&SimSample| s.margins.normal <= 0.0 || s.margins.friction < 0.0;
        (self.samples.iter().find(bad), self.samples.iter().filter(bad).count())
    }
}

/// The frames of gait cycle `stride`: right foot strike to the next, as frame indices
/// `[first, last]` with `last` the frame at or just before the next strike.
pub fn stride_frames(motion: &TrialMotion, stride: usize) -> Result<(usize, usize)> {
    let strikes: Vec<f64> = motion.strikes[1].clone();
    let cycles = strikes.len().saturating_sub(1);
    if stride >= cycles {
        return Err(HumanError::Invalid {
            what: format!("--stride {stride}"),
            reason: format!(
                "{} has {cycles} whole gait cycles (right foot strike to right foot strike), so give 0 to {}",
                motion.path,
                cycles.saturating_sub(1)
            ),
        });
    }
    let frame = |t: f64| motion.time.iter().position(|&x| x >= t - 1e-9);
    let (Some(a), Some(b)) = (frame(strikes[stride]), frame(strikes[stride + 1])) else {
        return Err(HumanError::Invalid {
            what: format!("--stride {stride}"),
            reason: "its foot strikes lie outside the frames".into(),
        });
    };
    Ok((a, b))
}

/// The measured trajectory on one frame interval: a cubic Hermite piece through the frames'
/// `(q, v)` (so `q_m'` is its derivative), and the moments linear in time.
#[derive(Debug, Clone, Copy)]
struct Interval {
    t0: f64,
    h: f64,
    q: [[f64; NQ]; 2],
    v: [[f64; NQ]; 2],
    u: [[f64; NU]; 2],
}

impl Interval {
    /// `(q_m, q_m')` of coordinate `j` at `t`.
    fn measured(&self, j: usize, t: f64) -> [f64; 2] {
        let h = self.h;
        let s = (t - self.t0) / h;
        let (s2, s3) = (s * s, s * s * s);
        let (q0, q1, m0, m1) = (self.q[0][j], self.q[1][j], h * self.v[0][j], h * self.v[1][j]);
        let p = (2.0 * s3 - 3.0 * s2 + 1.0) * q0
            + (s3 - 2.0 * s2 + s) * m0
            + (-2.0 * s3 + 3.0 * s2) * q1
            + (s3 - s2) * m1;
        let dp = (6.0 * s2 - 6.0 * s) * q0
            + (3.0 * s2 - 4.0 * s + 1.0) * m0
            + (-6.0 * s2 + 6.0 * s) * q1
            + (3.0 * s2 - 2.0 * s) * m1;
        [p, dp / h]
    }

    fn inverse_moments(&self, t: f64) -> [f64; NU] {
        let s = ((t - self.t0) / self.h).clamp(0.0, 1.0);
        std::array::from_fn(|k| (1.0 - s) * self.u[0][k] + s * self.u[1][k])
    }
}

struct Work {
    model: NineSegment,
    tau: Vec<f64>,
}

/// The state equation on one frame interval, with the moments of `tracking`.
struct IntervalOde {
    work: RefCell<Work>,
    constraints: Vec<Constraint>,
    interval: Interval,
    tracking: Tracking,
    actuated: [usize; NU],
    nv: usize,
}

impl IntervalOde {
    /// The moments at `(t, q, v)`.
    fn moments(&self, t: f64, q: &[f64], v: &[f64]) -> [f64; NU] {
        let ff = self.interval.inverse_moments(t);
        match self.tracking {
            Tracking::None => ff,
            Tracking::Pd { kp, kd } => {
                let mut u = ff;
                for k in DRIVEN {
                    let j = self.actuated[k];
                    let [qm, vm] = self.interval.measured(j, t);
                    u[k] += kp * (qm - q[j]) + kd * (vm - v[j]);
                }
                u
            }
        }
    }

    fn accelerations(&self, t: f64, x: &[f64], dx: &mut [f64]) -> Result<()> {
        let nv = self.nv;
        let (q, v) = x.split_at(nv);
        dx[..nv].copy_from_slice(v);
        let u = self.moments(t, q, v);
        let mut w = self.work.borrow_mut();
        let w = &mut *w;
        w.tau.fill(0.0);
        for (k, j) in self.actuated.iter().enumerate() {
            w.tau[*j] = u[k];
        }
        let qdd = w.model.rates(q, v, &w.tau, &self.constraints)?;
        dx[nv..].copy_from_slice(qdd);
        Ok(())
    }
}

impl OdeSystem for IntervalOde {
    fn dim(&self) -> usize {
        2 * self.nv
    }
    /// A state the model cannot solve (a singular constraint matrix) gives NaN rates, which the
    /// integrator rejects.
    fn rhs(&self, t: f64, x: &[f64], dx: &mut [f64]) {
        if self.accelerations(t, x, dx).is_err() {
            dx.fill(f64::NAN);
        }
    }
}

/// Its Jacobian by forward differences (the stepper's).
impl StiffSystem for IntervalOde {}

/// Either integrator, stepped the same way.
enum Steps {
    Explicit(Integrator),
    Stiff(Rosenbrock),
}

impl Steps {
    fn restart(&mut self, t: f64, x: &[f64]) {
        match self {
            Steps::Explicit(i) => i.restart(t, x),
            Steps::Stiff(r) => r.restart(t, x),
        }
    }
    fn step(&mut self, sys: &IntervalOde, t_end: f64) -> std::result::Result<(), NumError> {
        match self {
            Steps::Explicit(i) => i.step(sys, t_end),
            Steps::Stiff(r) => r.step(sys, t_end),
        }
    }
    /// A new phase: its constraints move the stiff directions.
    fn new_phase(&mut self) {
        if let Steps::Stiff(r) = self {
            r.refresh_jacobian();
        }
    }
    fn t(&self) -> f64 {
        match self {
            Steps::Explicit(i) => i.t(),
            Steps::Stiff(r) => r.t(),
        }
    }
    fn x(&self) -> &[f64] {
        match self {
            Steps::Explicit(i) => i.x(),
            Steps::Stiff(r) => r.x(),
        }
    }
    fn stats(&self) -> Stats {
        match self {
            Steps::Explicit(i) => i.stats(),
            Steps::Stiff(r) => r.stats(),
        }
    }
}

/// Where each contact point is held: `[x, y]` while it is in contact, and whether its x is held
/// (a full contact) or only its height (a normal row).
#[derive(Debug, Clone, Default)]
struct Holds {
    at: Vec<Option<([f64; 2], bool)>>,
}

impl Holds {
    /// The anchors of `phase`'s rows. A point that comes into contact is held where the
    /// simulated point is along the ground and at the height of the measured point at that
    /// frame (`measured`: every contact point of the measured configuration): the model's rigid
    /// sole does not match the shod foot, so its ground is where the measured feet find it. A
    /// point already in contact keeps its hold.
    fn anchors(
        &mut self,
        model: &mut NineSegment,
        q: &[f64],
        phase: &Phase,
        measured: &[[f64; 3]],
    ) -> Result<Vec<f64>> {
        let simulated = model.contact_points(q)?;
        let cons = model.constraints(phase);
        let mut keep = vec![None; simulated.len()];
        let mut anchors = Vec::with_capacity(cons.len() * 2);
        for c in &cons {
            match *c {
                Constraint::Contact(k) => {
                    let hold = match self.at.get(k).copied().flatten() {
                        Some((p, true)) => p,
                        Some((p, false)) => [simulated[k][0], p[1]],
                        None => [simulated[k][0], measured[k][1]],
                    };
                    keep[k] = Some((hold, true));
                    anchors.extend_from_slice(&hold);
                }
                Constraint::ContactNormal(k) => {
                    let hold = match self.at.get(k).copied().flatten() {
                        Some((p, _)) => p,
                        None => [simulated[k][0], measured[k][1]],
                    };
                    keep[k] = Some((hold, false));
                    anchors.push(hold[1]);
                }
                // the toes are locked at zero
                Constraint::Lock(_) => anchors.push(0.0),
            }
        }
        self.at = keep;
        Ok(anchors)
    }
}

fn phase_at(motion: &TrialMotion, i: usize) -> Phase {
    Phase { feet: [foot_contact(motion, 0, i), foot_contact(motion, 1, i)], toes_locked: true }
}

/// Simulate gait cycle `settings.stride` of `motion` with the moments of `inverse` (computed
/// on `motion` with the same body as `model`).
pub fn simulate(
    model: &NineSegment,
    motion: &TrialMotion,
    inverse: &WholeBodyInverse,
    settings: &SimulationSettings,
) -> Result<Simulation> {
    if !(settings.tol.is_finite() && (1e-14..=1e-2).contains(&settings.tol)) {
        return Err(out_of_range("tolerance", settings.tol, "[1e-14, 1e-2]"));
    }
    let (first, last) = stride_frames(motion, settings.stride)?;
    let nv = model.tree.model.nv;
    let actuated = model.actuated();
    let moments = |i: usize| match settings.moments {
        Moments::Plates => inverse.frames[i].moments_plates,
        Moments::Kinematic => inverse.frames[i].moments_kinematic,
    };
    let mut m = model.clone();
    let mut q = motion.q[first].to_vec();
    let mut v = motion.v[first].to_vec();
    // the toes are locked at zero, as the trial measures them
    for leg in &m.tree.legs {
        q[leg.joints[3]] = 0.0;
        v[leg.joints[3]] = 0.0;
    }
    let opts = Options { rtol: settings.tol, atol: settings.tol, ..Options::with_method(Method::Dop853) };
    let mut integ = match settings.stepper {
        Stepper::Dop853 => Steps::Explicit(Integrator::new(opts, 2 * nv)),
        Stepper::Ros34pw2 => {
            let tol = settings.tol;
            let o =
                RosenbrockOptions { rtol: tol, atol: tol, h_max: f64::INFINITY, jacobian_age: usize::MAX };
            Steps::Stiff(Rosenbrock::new(o, 2 * nv))
        }
    };
    let mut stats = Stats::default();
    let mut samples = Vec::with_capacity(last - first + 1);
    let mut phase = phase_at(motion, first);
    let mut holds = Holds::default();
    let measured = m.contact_points(&motion.q[first])?;
    let mut anchors = holds.anchors(&mut m, &q, &phase, &measured)?;
    m.project(&mut q, &mut v, &phase, &anchors)?;
    let mut phase_changes = 0;
    let mut stopped = None;
    let mut departure: Option<Departure> = None;
    let (start, end) = (motion.time[first], motion.time[last]);
    let pct = |t: f64| 100.0 * (t - start) / (end - start);
    let mut x: Vec<f64> = q.iter().chain(&v).copied().collect();
    for i in first..=last {
        let next = (i + 1).min(last);
        let interval = Interval {
            t0: motion.time[i],
            h: (motion.time[next] - motion.time[i]).max(1e-9),
            q: [motion.q[i], motion.q[next]],
            v: [motion.v[i], motion.v[next]],
            u: [moments(i), moments(next)],
        };
        let now = phase_at(motion, i);
        if now != phase {
            phase = now;
            phase_changes += 1;
            let measured = m.contact_points(&motion.q[i])?;
            let (qs, vs) = x.split_at_mut(nv);
            anchors = holds.anchors(&mut m, qs, &phase, &measured)?;
            m.project(qs, vs, &phase, &anchors)?;
            integ.new_phase();
        }
        let ode = IntervalOde {
            work: RefCell::new(Work { model: m.clone(), tau: vec![0.0; nv] }),
            constraints: m.constraints(&phase).to_vec(),
            interval,
            tracking: settings.tracking,
            actuated,
            nv,
        };
        // the sample at the frame
        let t = motion.time[i];
        let (qs, vs) = x.split_at(nv);
        let u = ode.moments(t, qs, vs);
        let (_, l) = m.accelerations(qs, vs, &u, &phase)?;
        let sample = SimSample {
            time: t,
            phase,
            q: std::array::from_fn(|k| x[k]),
            v: std::array::from_fn(|k| x[nv + k]),
            q_measured: motion.q[i],
            u,
            u_inverse: interval.inverse_moments(t),
            loads: m.foot_loads(&phase, &l),
            margins: m.contact_margins(&phase, &l),
        };
        let errors = sample.joint_errors();
        if departure.is_none()
            && let Some((k, e)) = errors
                .iter()
                .enumerate()
                .filter(|(_, e)| e.abs() > settings.departure)
                .max_by(|a, b| a.1.abs().total_cmp(&b.1.abs()))
        {
            // between the last sample and this one, linearly
            let time = match samples.last() {
                Some(p) => {
                    let p: &SimSample = p;
                    let e0 = p.joint_errors()[k].abs();
                    let w = ((settings.departure - e0) / (e.abs() - e0)).clamp(0.0, 1.0);
                    p.time + w * (t - p.time)
                }
                None => t,
            };
            departure = Some(Departure { joint: DRIVEN_NAMES[k], time, percent: pct(time) });
        }
        let worst = errors.iter().fold(0.0f64, |a, e| a.max(e.abs()));
        samples.push(sample);
        if worst > settings.give_up {
            stopped =
                Some(format!("a joint is {:.0} deg from the measured angle", settings.give_up.to_degrees()));
            break;
        }
        if i == last {
            break;
        }
        let t1 = motion.time[next];
        integ.restart(t, &x);
        let mut failed = None;
        let mut steps = 0;
        while integ.t() < t1 {
            steps += 1;
            if steps > opts.max_steps {
                failed = Some(format!("more than {} steps in one frame", opts.max_steps));
                break;
            }
            if let Err(e) = integ.step(&ode, t1) {
                failed = Some(e.to_string());
                break;
            }
        }
        stats = integ.stats();
        if let Some(e) = failed {
            stopped = Some(format!("the integrator failed at {:.3} s: {e}", integ.t()));
            break;
        }
        x.copy_from_slice(integ.x());
        let (qs, vs) = x.split_at_mut(nv);
        m.project(qs, vs, &phase, &anchors)?;
        if x.iter().any(|a| !a.is_finite()) {
            stopped = Some(format!("the state is not finite at {t1:.3} s"));
            break;
        }
    }
    Ok(Simulation { settings: *settings, start, end, samples, departure, stopped, phase_changes, stats })
}
