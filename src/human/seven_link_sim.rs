//! The seven-link model in motion, two ways.
//!
//! **Prescribed joints** ([`Prescribed`]): the six hinges follow a [`GaitMotion`] and only the
//! base (the upper body's x and y) is free. With the joint accelerations known, the base's
//! equation is Newton's law for the whole body, `M_bb a_b = -tau_0,b` with `tau_0` the
//! generalized forces of inverse dynamics at `a = (0, 0, q''_joints)` under the contact forces,
//! and `M_bb = m I` (the two prismatic joints carry every body); a second inverse dynamics at
//! the full `a` gives the driving torques. State `(x, y, x', y')`.
//!
//! **Driven joints** ([`Tracked`]): all eight coordinates free (forward dynamics by ABA), the
//! joints driven by feed-forward torques (the prescribed run's) plus a PD law on the measured
//! trajectory, `tau = tau_ff(t) + K_p (q_ref - q) + K_d (v_ref - v)`. State `(q, v)`.

use super::seven_link::{LEG, NQ, SevenLink, X, Y};
use super::seven_link_motion::{GaitMotion, interpolate};
use crate::mech::multibody::spatial::Force;
use crate::mech::multibody::{
    Data, SphereContact, centre_of_mass, compliant_forces, forward_dynamics, forward_kinematics,
    inverse_dynamics,
};
use crate::num::{Integrator, NumError, OdeSystem, Options, Stats};
use std::cell::RefCell;

/// Scratch space of one model, allocated once: kinematics, the spheres' forces on the bodies,
/// and each sphere's contact.
#[derive(Debug, Clone)]
pub struct Workspace {
    pub data: Data<f64>,
    pub f_ext: Vec<Force<f64>>,
    pub contacts: Vec<SphereContact<f64>>,
}

impl Workspace {
    pub fn new(sl: &SevenLink) -> Workspace {
        Workspace {
            data: Data::new(&sl.model),
            f_ext: vec![Force::zero(); sl.model.nb()],
            contacts: vec![SphereContact::zero(); sl.spheres.len()],
        }
    }
}

/// The model at one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    pub t: f64,
    pub q: [f64; NQ],
    pub v: [f64; NQ],
    /// Whole-body mass centre \[m\].
    pub com: [f64; 2],
    /// Ground force on the left and the right foot (x, y) \[N\].
    pub grf: [[f64; 2]; 2],
    /// Joint torques (left hip, knee, ankle, right hip, knee, ankle) [N m], about +z on the
    /// distal segment.
    pub torque: [f64; 6],
    /// Of those, the part from the feedback law (zero for prescribed joints).
    pub feedback: [f64; 6],
}

impl Sample {
    /// Total vertical ground force \[N\].
    pub fn vertical(&self) -> f64 {
        self.grf[0][1] + self.grf[1][1]
    }
}

/// The contact forces summed per foot.
fn foot_forces(sl: &SevenLink, ws: &Workspace) -> [[f64; 2]; 2] {
    let mut grf = [[0.0; 2]; 2];
    for (s, c) in sl.spheres.iter().zip(&ws.contacts) {
        let k = if s.body == sl.feet[0] { 0 } else { 1 };
        grf[k][0] += c.force[0];
        grf[k][1] += c.force[1];
    }
    grf
}

fn com_2d(sl: &SevenLink, data: &Data<f64>) -> [f64; 2] {
    let c = centre_of_mass(&sl.model, data).unwrap_or([f64::NAN; 3]);
    [c[0], c[1]]
}

/// The seven-link model with its joints on a prescribed motion.
pub struct Prescribed<'a> {
    pub model: &'a SevenLink,
    pub motion: &'a GaitMotion,
    ws: RefCell<Workspace>,
}

impl<'a> Prescribed<'a> {
    pub fn new(model: &'a SevenLink, motion: &'a GaitMotion) -> Prescribed<'a> {
        Prescribed { model, motion, ws: RefCell::new(Workspace::new(model)) }
    }

    /// `q`, `v` and `a` with the base acceleration still zero.
    fn coordinates(&self, t: f64, x: &[f64]) -> ([f64; NQ], [f64; NQ], [f64; NQ]) {
        let (qj, vj, aj) = self.motion.eval(t);
        let (mut q, mut v, mut a) = ([0.0; NQ], [0.0; NQ], [0.0; NQ]);
        (q[X], q[Y], v[X], v[Y]) = (x[0], x[1], x[2], x[3]);
        q[LEG[0]..].copy_from_slice(&qj);
        v[LEG[0]..].copy_from_slice(&vj);
        a[LEG[0]..].copy_from_slice(&aj);
        (q, v, a)
    }

    /// The base's acceleration (Newton's law for the whole body) at `(t, x)`, with `a`
    /// completed in place and the contacts in the workspace.
    fn base_acceleration(&self, ws: &mut Workspace, q: &[f64; NQ], v: &[f64; NQ], a: &mut [f64; NQ]) {
        let m = &self.model.model;
        forward_kinematics(m, &mut ws.data, q, v).expect("seven-link sizes");
        compliant_forces(&ws.data, &self.model.spheres, &self.model.ground, &mut ws.contacts, &mut ws.f_ext);
        let tau0 = inverse_dynamics(m, &mut ws.data, q, v, a, Some(&ws.f_ext)).expect("seven-link sizes");
        let mass = self.model.mass();
        a[X] = -tau0[X] / mass;
        a[Y] = -tau0[Y] / mass;
    }

    /// Everything at `(t, x)`: coordinates, mass centre, contact forces, driving torques.
    pub fn sample(&self, t: f64, x: &[f64]) -> Sample {
        let ws = &mut *self.ws.borrow_mut();
        let (q, v, mut a) = self.coordinates(t, x);
        self.base_acceleration(ws, &q, &v, &mut a);
        let grf = foot_forces(self.model, ws);
        let m = &self.model.model;
        let tau = inverse_dynamics(m, &mut ws.data, &q, &v, &a, Some(&ws.f_ext)).expect("seven-link sizes");
        let mut torque = [0.0; 6];
        torque.copy_from_slice(&tau[LEG[0]..]);
        let com = com_2d(self.model, &ws.data);
        Sample { t, q, v, com, grf, torque, feedback: [0.0; 6] }
    }

    /// A start at `t = 0`: the base where the lowest sphere is pressed in by `w / (2 k)` and
    /// moving so that sphere's contact point is at rest.
    pub fn initial_state(&self) -> [f64; 4] {
        let ws = &mut *self.ws.borrow_mut();
        let (q, v, _) = self.coordinates(0.0, &[0.0; 4]);
        let sl = self.model;
        forward_kinematics(&sl.model, &mut ws.data, &q, &v).expect("seven-link sizes");
        compliant_forces(&ws.data, &sl.spheres, &sl.ground, &mut ws.contacts, &mut ws.f_ext);
        let lowest = (0..sl.spheres.len())
            .min_by(|&i, &j| ws.contacts[i].point[1].total_cmp(&ws.contacts[j].point[1]));
        let Some(k) = lowest else { return [0.0; 4] };
        let s = &sl.spheres[k];
        let p = ws.contacts[k].point;
        let vc = crate::mech::multibody::point_velocity(&ws.data, s.body, s.centre);
        let w = crate::mech::multibody::angular_velocity(&ws.data, s.body);
        // velocity of the contact point, centre - r n: v_c + w x (-r e_y)
        let vp = [vc[0] + w[2] * s.radius, vc[1]];
        let squeeze = sl.weight() / (2.0 * sl.ground.stiffness);
        [-p[0], -p[1] - squeeze, -vp[0], -vp[1]]
    }
}

impl OdeSystem for Prescribed<'_> {
    fn dim(&self) -> usize {
        4
    }
    fn rhs(&self, t: f64, x: &[f64], dx: &mut [f64]) {
        let ws = &mut *self.ws.borrow_mut();
        let (q, v, mut a) = self.coordinates(t, x);
        self.base_acceleration(ws, &q, &v, &mut a);
        dx[0] = x[2];
        dx[1] = x[3];
        dx[2] = a[X];
        dx[3] = a[Y];
    }
}

/// PD gains of the tracking law.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Gains {
    /// [N m/rad]
    pub kp: f64,
    /// [N m s/rad]
    pub kd: f64,
}

/// The seven-link model with every coordinate free, its joints driven by feed-forward torques
/// plus tracking feedback.
pub struct Tracked<'a> {
    pub model: &'a SevenLink,
    pub motion: &'a GaitMotion,
    pub gains: Gains,
    /// Feed-forward torques at `ff_time` (from the stride's start, periodic) [N m].
    ff_time: Vec<f64>,
    ff_torque: [Vec<f64>; 6],
    ws: RefCell<Workspace>,
}

impl<'a> Tracked<'a> {
    /// Driven by the torques of `reference` (a prescribed run over one stride or more).
    pub fn new(
        model: &'a SevenLink,
        motion: &'a GaitMotion,
        reference: &[Sample],
        gains: Gains,
    ) -> Tracked<'a> {
        let ff_time = reference.iter().map(|s| s.t).collect();
        let ff_torque = std::array::from_fn(|j| reference.iter().map(|s| s.torque[j]).collect());
        Tracked { model, motion, gains, ff_time, ff_torque, ws: RefCell::new(Workspace::new(model)) }
    }

    /// The joint torques at `(t, q, v)`: total and feedback part.
    fn torques(&self, t: f64, q: &[f64], v: &[f64]) -> ([f64; 6], [f64; 6]) {
        let (qr, vr, _) = self.motion.eval(t);
        let tf = t.rem_euclid(self.motion.period);
        let (mut total, mut fb) = ([0.0; 6], [0.0; 6]);
        for j in 0..6 {
            let i = LEG[0] + j;
            fb[j] = self.gains.kp * (qr[j] - q[i]) + self.gains.kd * (vr[j] - v[i]);
            total[j] = interpolate(&self.ff_time, &self.ff_torque[j], tf) + fb[j];
        }
        (total, fb)
    }

    fn accelerations(&self, ws: &mut Workspace, t: f64, q: &[f64], v: &[f64]) -> ([f64; 6], [f64; 6]) {
        let sl = self.model;
        forward_kinematics(&sl.model, &mut ws.data, q, v).expect("seven-link sizes");
        compliant_forces(&ws.data, &sl.spheres, &sl.ground, &mut ws.contacts, &mut ws.f_ext);
        let (total, fb) = self.torques(t, q, v);
        let mut tau = [0.0; NQ];
        tau[LEG[0]..].copy_from_slice(&total);
        forward_dynamics(&sl.model, &mut ws.data, q, v, &tau, Some(&ws.f_ext)).expect("seven-link sizes");
        (total, fb)
    }

    /// Everything at `(t, x)`, `x = (q, v)`.
    pub fn sample(&self, t: f64, x: &[f64]) -> Sample {
        let ws = &mut *self.ws.borrow_mut();
        let (q, v) = x.split_at(NQ);
        let (torque, feedback) = self.accelerations(ws, t, q, v);
        let grf = foot_forces(self.model, ws);
        let com = com_2d(self.model, &ws.data);
        let mut qa = [0.0; NQ];
        let mut va = [0.0; NQ];
        qa.copy_from_slice(q);
        va.copy_from_slice(v);
        Sample { t, q: qa, v: va, com, grf, torque, feedback }
    }
}

impl OdeSystem for Tracked<'_> {
    fn dim(&self) -> usize {
        2 * NQ
    }
    fn rhs(&self, t: f64, x: &[f64], dx: &mut [f64]) {
        let ws = &mut *self.ws.borrow_mut();
        let (q, v) = x.split_at(NQ);
        self.accelerations(ws, t, q, v);
        dx[..NQ].copy_from_slice(v);
        dx[NQ..].copy_from_slice(&ws.data.qdd);
    }
}

/// A run: samples every `sample_dt` and the integrator's work.
#[derive(Debug, Clone)]
pub struct Run {
    pub samples: Vec<Sample>,
    pub stats: Stats,
}

/// Integrate `sys` from `x0` at `t = 0` to `duration`, sampling with `sample` every
/// `sample_dt`; `options.max_steps` bounds the steps between two samples.
pub fn run<S: OdeSystem>(
    sys: &S,
    sample: impl Fn(f64, &[f64]) -> Sample,
    x0: &[f64],
    options: Options,
    sample_dt: f64,
    duration: f64,
) -> Result<Run, NumError> {
    let mut integ = Integrator::new(options, sys.dim());
    integ.reset(0.0, x0);
    let n = (duration / sample_dt).round() as usize;
    let mut samples = Vec::with_capacity(n + 1);
    samples.push(sample(0.0, x0));
    for i in 1..=n {
        let ts = if i == n { duration } else { i as f64 * sample_dt };
        let mut steps = 0;
        while integ.t() < ts {
            if steps >= options.max_steps {
                return Err(NumError::TooManySteps { t: integ.t(), max_steps: options.max_steps });
            }
            integ.step(sys, ts)?;
            steps += 1;
        }
        samples.push(sample(ts, integ.x()));
    }
    Ok(Run { samples, stats: integ.stats() })
}

/// Prescribed joints over `strides` strides.
pub fn run_prescribed(
    sl: &SevenLink,
    motion: &GaitMotion,
    options: Options,
    sample_dt: f64,
    strides: usize,
) -> Result<Run, NumError> {
    let sys = Prescribed::new(sl, motion);
    let x0 = sys.initial_state();
    run(&sys, |t, x| sys.sample(t, x), &x0, options, sample_dt, strides as f64 * motion.period)
}

/// Driven joints over `strides` strides, from the prescribed run's start and with its torques
/// (of its first stride) as feed-forward.
pub fn run_tracked(
    sl: &SevenLink,
    motion: &GaitMotion,
    reference: &Run,
    gains: Gains,
    options: Options,
    sample_dt: f64,
    strides: usize,
) -> Result<Run, NumError> {
    let first: Vec<Sample> =
        reference.samples.iter().filter(|s| s.t <= motion.period + 1e-12).copied().collect();
    let sys = Tracked::new(sl, motion, &first, gains);
    let s0 = reference.samples[0];
    let mut x0 = [0.0; 2 * NQ];
    x0[..NQ].copy_from_slice(&s0.q);
    x0[NQ..].copy_from_slice(&s0.v);
    run(&sys, |t, x| sys.sample(t, x), &x0, options, sample_dt, strides as f64 * motion.period)
}

/// The vertical ground force's two maxima and the minimum between them over one foot's
/// longest stance (force above 2 % of body weight), in body weights, with their times.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Humps {
    pub first_max: (f64, f64),
    pub minimum: (f64, f64),
    pub second_max: (f64, f64),
    pub stance: (f64, f64),
}

/// [`Humps`] of foot `foot` (0 left, 1 right), if it has a stance with an interior minimum.
pub fn humps(samples: &[Sample], foot: usize, weight: f64) -> Option<Humps> {
    let f: Vec<f64> = samples.iter().map(|s| s.grf[foot][1] / weight).collect();
    let (mut best, mut start) = ((0, 0), None);
    for i in 0..=f.len() {
        let on = i < f.len() && f[i] > 0.02;
        match (on, start) {
            (true, None) => start = Some(i),
            (false, Some(s)) => {
                if i - s > best.1 - best.0 {
                    best = (s, i);
                }
                start = None;
            }
            _ => {}
        }
    }
    let (a, b) = best;
    if b < a + 5 {
        return None;
    }
    let mid = (a + b) / 2;
    let argmax = |r: std::ops::Range<usize>| r.max_by(|&i, &j| f[i].total_cmp(&f[j]));
    let i1 = argmax(a..mid)?;
    let i2 = argmax(mid..b)?;
    let im = (i1..=i2).min_by(|&i, &j| f[i].total_cmp(&f[j]))?;
    let at = |i: usize| (samples[i].t, f[i]);
    Some(Humps {
        first_max: at(i1),
        minimum: at(im),
        second_max: at(i2),
        stance: (samples[a].t, samples[b - 1].t),
    })
}

/// Root mean square of `a - b` over paired samples.
pub fn rms_difference(a: &[f64], b: &[f64]) -> f64 {
    let n = a.len().min(b.len()).max(1);
    (a.iter().zip(b).map(|(x, y)| (x - y) * (x - y)).sum::<f64>() / n as f64).sqrt()
}

/// The total vertical ground force of a run against the plates', RMS in body weights, over
/// the samples of the first stride.
pub fn plate_rms_bw(samples: &[Sample], motion: &GaitMotion, weight: f64) -> f64 {
    let first: Vec<&Sample> = samples.iter().filter(|s| s.t <= motion.period).collect();
    let sim: Vec<f64> = first.iter().map(|s| s.vertical() / weight).collect();
    let plates: Vec<f64> = first.iter().map(|s| motion.plate_vertical_bw(s.t)).collect();
    rms_difference(&sim, &plates)
}

/// Local maxima of the mass centre's height with more than `prominence` \[m\] on both sides
/// (its arcs, one per step), with their times.
pub fn com_arcs(samples: &[Sample], prominence: f64) -> Vec<(f64, f64)> {
    let y: Vec<f64> = samples.iter().map(|s| s.com[1]).collect();
    let mut peaks = Vec::new();
    for i in 1..y.len().saturating_sub(1) {
        if y[i] >= y[i - 1] && y[i] > y[i + 1] {
            let left = y[..i].iter().rev().take_while(|&&v| v <= y[i]).fold(y[i], |m, &v| m.min(v));
            let right = y[i + 1..].iter().take_while(|&&v| v <= y[i]).fold(y[i], |m, &v| m.min(v));
            if y[i] - left > prominence && y[i] - right > prominence {
                peaks.push((samples[i].t, y[i]));
            }
        }
    }
    peaks
}
