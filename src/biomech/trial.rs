//! A 3-D C3D walking trial through the sagittal model, both legs.
//!
//! The model is planar, so every point is projected onto the plane of progression: the forward
//! axis is the horizontal part of the pelvis's anterior direction (mid-PSIS to mid-ASIS),
//! averaged over the trial, and the vertical is the lab's up axis. A point p becomes
//! `(p . forward, p . up)` in metres; ground reactions are projected the same way and their
//! moment taken about the lab origin in that plane (`x F_y - y F_x` at the centre of pressure;
//! the free moment is about the vertical and has no part in it).
//!
//! Joint centres (by default, [`JointCentres::Markers`]): hip by Harrington et al. 2007 (J
//! Biomech 40:595-602) from the pelvis markers, knee and ankle at the mid-points of the
//! epicondyle and malleolus markers; or the trial's own model outputs
//! ([`JointCentres::Model`]). Segments:
//! pelvis (the hip angle's reference, its axis perpendicular to the ASIS-PSIS line), thigh
//! hip -> knee, shank knee -> ankle, foot heel -> MT2 for its angle and ankle -> MT2 as the body
//! (Winter's definition).
//!
//! Loads through double support: at every analog sample each loaded plate's reaction goes to
//! the foot nearest its centre of pressure (horizontal distance to the heel-MT2 line), and a
//! foot's load is the sum of what it gets from every plate. On a split-belt treadmill a foot
//! that lands partly on the other belt is thus followed onto it; while both feet share one
//! plate the whole of its load goes to the nearer foot, so the loads are approximate then.
//! Foot strike is where a foot's vertical load rises through the threshold. Foot off is taken
//! from the toe's motion (its most backward position relative to the pelvis, Zeni et al. 2008),
//! because on a split belt the end of one foot's load cannot be told from the other foot
//! landing on the same belt; a foot with no plate under it gets both events from kinematics.

use crate::biomech::anthropometry::Anthropometry;
use crate::biomech::error::{BiomechError, Result};
use crate::biomech::events::{EventKind, GaitEvent, force_events, kinematic_events, times};
use crate::biomech::inverse::{GRAVITY, LegResult, LegTracks, inverse_dynamics};
use crate::biomech::inverse3d::{Load3, inverse_dynamics_3d};
use crate::biomech::io::{C3d, force_plates, plate_load};
use crate::biomech::leg2d::{FilterSettings, check_mass};
use crate::biomech::segments::Track;
use crate::biomech::signal::lowpass_values;
use crate::biomech::trial3d::{check_segments, plug_in_gait_leg};
use crate::biomech::vec3::{add, cross, dot, mid, scale, sub, unit};

/// Left or right.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Side {
    Left,
    Right,
}

impl Side {
    pub fn prefix(self) -> &'static str {
        match self {
            Side::Left => "L",
            Side::Right => "R",
        }
    }
    pub fn name(self) -> &'static str {
        match self {
            Side::Left => "left",
            Side::Right => "right",
        }
    }
    /// As C3D EVENT:CONTEXTS writes it.
    pub fn context(self) -> &'static str {
        match self {
            Side::Left => "Left",
            Side::Right => "Right",
        }
    }
}

/// How to run a trial.
#[derive(Debug, Clone)]
pub struct TrialSettings {
    pub filter: FilterSettings,
    pub anthro: Anthropometry,
    /// Body mass \[kg\]; from PROCESSING:Bodymass when `None`.
    pub mass_kg: Option<f64>,
    /// Vertical force above which a plate is loaded \[N\].
    pub fz_threshold: f64,
    pub sides: Vec<Side>,
    pub joint_centres: JointCentres,
    pub moments: Moments,
}

/// Which joint moments a C3D trial gives.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Moments {
    /// The planar model's moments about the normal of the plane of progression.
    #[default]
    Sagittal,
    /// Newton-Euler in 3-D on the file's Plug-in Gait segments (`crate::biomech::inverse3d`),
    /// each joint's flexion moment on the distal segment's lateral axis, as Plug-in Gait
    /// reports it; the angles stay the planar model's on the model's joint centres.
    Distal3d,
}

/// Where the hip, knee and ankle joint centres come from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum JointCentres {
    /// From the markers: hip by Harrington et al. 2007, knee and ankle at the mid-points of
    /// the epicondyle and malleolus markers.
    #[default]
    Markers,
    /// The trial's own model outputs, as Vicon Plug-in Gait writes its bones: the femur's
    /// proximal point `{L,R}FEP` (hip), the femur's origin `{L,R}FEO` (knee) and the tibia's
    /// origin `{L,R}TIO` (ankle). Used to compare with the lab's own angles and moments.
    Model,
}

impl JointCentres {
    /// The three point labels of one side in a file's model outputs.
    pub fn model_labels(side: Side) -> [String; 3] {
        let p = side.prefix();
        [format!("{p}FEP"), format!("{p}FEO"), format!("{p}TIO")]
    }
}

/// One leg of a trial.
#[derive(Debug, Clone)]
pub struct SideResult {
    pub side: Side,
    pub result: LegResult,
    /// Zero-based plates this foot stood on.
    pub plates: Vec<usize>,
    /// From the foot's load (or from kinematics when no plate was under it).
    pub events: Vec<GaitEvent>,
    /// From the foot's kinematics (Zeni et al. 2008), always.
    pub kinematic_events: Vec<GaitEvent>,
    /// Vertical ground reaction on this foot at each frame, in body weights.
    pub vertical_grf_bw: Vec<f64>,
    /// Forward velocity of the MT2 marker at each frame [m/s].
    pub toe_velocity: Vec<f64>,
    /// This foot's sagittal ground reaction per kg at each frame, filtered: (F_x, F_y) [N/kg]
    /// and its moment about the lab origin in the plane [N m/kg] (zero off the plates).
    pub load: Vec<[f64; 3]>,
}

/// Both legs of a trial.
#[derive(Debug, Clone)]
pub struct TrialResult {
    pub mass_kg: f64,
    pub forward: [f64; 3],
    pub time: Vec<f64>,
    pub sides: Vec<SideResult>,
    /// Sum of every plate's vertical force at each analog sample \[N\], and the sample times.
    pub analog_time: Vec<f64>,
    pub total_vertical_n: Vec<f64>,
}

/// A 3-D trajectory.
pub type Points = Vec<[f64; 3]>;

/// The lab's up axis: +Y when POINT:Y_SCREEN says so, +Z otherwise.
fn lab_up(c3d: &C3d) -> [f64; 3] {
    match c3d.parameters.strings("POINT", "Y_SCREEN").and_then(|v| v.first().cloned()).as_deref() {
        Some("+Y") => [0.0, 1.0, 0.0],
        _ => [0.0, 0.0, 1.0],
    }
}

/// The plane of progression of a C3D trial (see the module notes): unit forward and up axes
/// in lab coordinates, and the factor from the file's point unit to metres.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SagittalPlane {
    pub forward: [f64; 3],
    pub up: [f64; 3],
    pub to_m: f64,
}

/// The pelvis of a trial at every frame, in metres (lab axes): mid-ASIS, a point 0.1 m below
/// it along the pelvis's up axis, and the hip joint centres (left, right).
#[derive(Debug, Clone)]
pub struct Pelvis {
    pub top: Points,
    pub bottom: Points,
    pub hips: [Points; 2],
}

impl SagittalPlane {
    /// Forward: the horizontal part of mid-PSIS -> mid-ASIS, averaged over the trial.
    pub fn of(c3d: &C3d) -> Result<SagittalPlane> {
        let to_m = match c3d.point_units.to_ascii_lowercase().as_str() {
            "m" => 1.0,
            "cm" => 0.01,
            _ => 0.001,
        };
        let up = lab_up(c3d);
        let mut plane = SagittalPlane { forward: [0.0; 3], up, to_m };
        let (lasis, rasis) = (plane.marker(c3d, "LASIS")?, plane.marker(c3d, "RASIS")?);
        let (lpsis, rpsis) = (plane.marker(c3d, "LPSIS")?, plane.marker(c3d, "RPSIS")?);
        let mut fwd = [0.0; 3];
        for i in 0..c3d.n_frames {
            let a = sub(mid(lasis[i], rasis[i]), mid(lpsis[i], rpsis[i]));
            if a.iter().all(|c| c.is_finite()) {
                fwd = add(fwd, sub(a, scale(up, dot(a, up))));
            }
        }
        if dot(fwd, fwd) == 0.0 {
            return Err(BiomechError::Invalid {
                what: c3d.path.clone(),
                reason: "the pelvis markers give no forward direction".into(),
            });
        }
        plane.forward = unit(fwd);
        Ok(plane)
    }

    /// A marker's trajectory in metres (lab axes).
    pub fn marker(&self, c3d: &C3d, label: &str) -> Result<Points> {
        Ok(c3d.point(label)?.into_iter().map(|p| scale(p, self.to_m)).collect())
    }

    /// `(p . forward, p . up)` of a point in metres.
    pub fn project(&self, p: [f64; 3]) -> [f64; 2] {
        [dot(p, self.forward), dot(p, self.up)]
    }

    /// Pelvis frame and hip joint centres (Harrington et al. 2007, mm: posterior -0.24 PD -
    /// 9.9, inferior -0.30 PW - 10.9, lateral 0.33 PW + 7.3; PW the inter-ASIS width, PD the
    /// pelvis depth between the ASIS and PSIS mid-points).
    pub fn pelvis(&self, c3d: &C3d) -> Result<Pelvis> {
        let n = c3d.n_frames;
        let (lasis, rasis) = (self.marker(c3d, "LASIS")?, self.marker(c3d, "RASIS")?);
        let (lpsis, rpsis) = (self.marker(c3d, "LPSIS")?, self.marker(c3d, "RPSIS")?);
        let mut top = Vec::with_capacity(n);
        let mut bottom = Vec::with_capacity(n);
        let mut hips = [Vec::with_capacity(n), Vec::with_capacity(n)];
        for i in 0..n {
            let masis = mid(lasis[i], rasis[i]);
            let mpsis = mid(lpsis[i], rpsis[i]);
            let right = unit(sub(rasis[i], lasis[i]));
            let ant0 = sub(masis, mpsis);
            let ant = unit(sub(ant0, scale(right, dot(ant0, right))));
            let pelvis_up = cross(right, ant);
            // Positions are in metres here; the regression is in millimetres.
            let pw_mm = dot(sub(rasis[i], lasis[i]), sub(rasis[i], lasis[i])).sqrt() * 1000.0;
            let pd_mm = dot(ant0, ant0).sqrt() * 1000.0;
            let back = (-0.24 * pd_mm - 9.9) / 1000.0;
            let down = (-0.30 * pw_mm - 10.9) / 1000.0;
            let lat = (0.33 * pw_mm + 7.3) / 1000.0;
            for (s, lateral) in [(0, scale(right, -1.0)), (1, right)] {
                hips[s].push(add(
                    add(masis, scale(ant, back)),
                    add(scale(pelvis_up, down), scale(lateral, lat)),
                ));
            }
            top.push(masis);
            bottom.push(sub(masis, scale(pelvis_up, 0.1)));
        }
        Ok(Pelvis { top, bottom, hips })
    }
}

/// Run the sagittal inverse dynamics on both legs (or those in `settings.sides`).
pub fn c3d_inverse(c3d: &C3d, settings: &TrialSettings) -> Result<TrialResult> {
    let mass = match settings.mass_kg {
        Some(m) => m,
        None => c3d.processing("Bodymass").ok_or_else(|| BiomechError::BadParameter {
            path: c3d.path.clone(),
            group: "PROCESSING".into(),
            name: "Bodymass".into(),
            reason: "absent: give the body mass (--mass KG)".into(),
        })?,
    };
    check_mass(mass)?;
    settings.anthro.check()?;
    settings.filter.check(c3d.point_rate)?;
    let n = c3d.n_frames;
    if n < 3 {
        return Err(BiomechError::Invalid {
            what: c3d.path.clone(),
            reason: format!("{n} frames; at least 3 needed"),
        });
    }
    let plane = SagittalPlane::of(c3d)?;
    let (to_m, up, forward) = (plane.to_m, plane.up, plane.forward);
    let normal = cross(forward, up);
    if settings.moments == Moments::Distal3d {
        if settings.joint_centres != JointCentres::Model {
            return Err(BiomechError::Invalid {
                what: c3d.path.clone(),
                reason: "3-D moments on the distal segments take the joint centres of the file's Plug-in Gait segments; use the model's joint centres".into(),
            });
        }
        check_segments(c3d, &settings.sides)?;
    }
    let marker = |label: &str| plane.marker(c3d, label);
    let project = |p: [f64; 3]| plane.project(p);
    let time: Vec<f64> = (0..n).map(|i| c3d.frame_time(i)).collect();
    let f = settings.filter;
    let track = |pts: &[[f64; 3]], name: &str| -> Result<Track> {
        let (x, y): (Vec<f64>, Vec<f64>) = pts.iter().map(|&p| project(p)).map(|q| (q[0], q[1])).unzip();
        Track::filtered(&time, &x, &y, f.cutoff_hz, f.start, &format!("{}: {name}", c3d.path))
    };
    let Pelvis { top: pelvis_top, bottom: pelvis_bottom, hips: hjc } = plane.pelvis(c3d)?;
    let pelvis_top_t = track(&pelvis_top, "pelvis")?;
    let pelvis_bottom_t = track(&pelvis_bottom, "pelvis")?;

    // Plates: load per analog sample, and which foot stands on each.
    let plates = force_plates(c3d)?;
    let loads: Vec<_> = plates.iter().map(|p| plate_load(c3d, p, settings.fz_threshold)).collect();
    let per_frame = c3d.analog_per_frame().max(1);
    let n_analog_samples = loads.first().map_or(0, |l| l.force.len());
    let analog_time: Vec<f64> =
        (0..n_analog_samples).map(|s| c3d.frame_time(0) + s as f64 / c3d.analog_rate).collect();
    let total_vertical_n: Vec<f64> =
        (0..n_analog_samples).map(|s| loads.iter().map(|l| l.force[s][2]).sum()).collect();
    let foot_line = |side: Side| -> Result<(Points, Points)> {
        let p = side.prefix();
        Ok((marker(&format!("{p}HEE"))?, marker(&format!("{p}MT2"))?))
    };
    let feet = [foot_line(Side::Left)?, foot_line(Side::Right)?];
    // Horizontal distance from q to the segment a-b.
    let distance = |q: [f64; 3], a: [f64; 3], b: [f64; 3]| {
        let flat = |v: [f64; 3]| sub(v, scale(up, dot(v, up)));
        let (q, a, b) = (flat(q), flat(a), flat(b));
        let ab = sub(b, a);
        let w = (dot(sub(q, a), ab) / dot(ab, ab)).clamp(0.0, 1.0);
        let d = sub(q, add(a, scale(ab, w)));
        dot(d, d).sqrt()
    };
    // owner[plate][sample]: 0 left, 1 right, 2 unloaded.
    let owner: Vec<Vec<u8>> = loads
        .iter()
        .map(|l| {
            l.cop
                .iter()
                .enumerate()
                .map(|(s, cop)| {
                    if !cop[0].is_finite() {
                        return 2;
                    }
                    let frame = (s / per_frame).min(n - 1);
                    let c = scale(*cop, to_m);
                    let dl = distance(c, feet[0].0[frame], feet[0].1[frame]);
                    let dr = distance(c, feet[1].0[frame], feet[1].1[frame]);
                    if dl.is_nan() && dr.is_nan() {
                        2
                    } else if dr.is_nan() || dl <= dr {
                        0
                    } else {
                        1
                    }
                })
                .collect()
        })
        .collect();

    let mut sides = Vec::new();
    for &side in &settings.sides {
        let p = side.prefix();
        let si = if side == Side::Left { 0 } else { 1 };
        let (hip, kjc, ajc) = match settings.joint_centres {
            JointCentres::Markers => {
                let kjc: Vec<[f64; 3]> = marker(&format!("{p}LEK"))?
                    .iter()
                    .zip(&marker(&format!("{p}MEK"))?)
                    .map(|(a, b)| mid(*a, *b))
                    .collect();
                let ajc: Vec<[f64; 3]> = marker(&format!("{p}LM"))?
                    .iter()
                    .zip(&marker(&format!("{p}MM"))?)
                    .map(|(a, b)| mid(*a, *b))
                    .collect();
                (hjc[si].clone(), kjc, ajc)
            }
            JointCentres::Model => {
                let [h, k, a] = JointCentres::model_labels(side);
                (marker(&h)?, marker(&k)?, marker(&a)?)
            }
        };
        let heel = marker(&format!("{p}HEE"))?;
        let toe = marker(&format!("{p}MT2"))?;
        let hip_t = track(&hip, &format!("{} hip joint centre", side.name()))?;
        let knee_t = track(&kjc, &format!("{} knee joint centre", side.name()))?;
        let ankle_t = track(&ajc, &format!("{} ankle joint centre", side.name()))?;
        let heel_t = track(&heel, &format!("{p}HEE"))?;
        let toe_t = track(&toe, &format!("{p}MT2"))?;
        let plates: Vec<usize> =
            (0..loads.len()).filter(|&k| owner[k].iter().any(|&o| o as usize == si)).collect();
        let mut load = vec![[0.0; 3]; n];
        let mut load3 = vec![Load3::default(); n];
        let mut vertical_grf_bw = vec![0.0; n];
        let mut events = Vec::new();
        if !plates.is_empty() {
            // This foot's ground reaction per kg in lab axes: the force and its moment about the
            // lab origin (centre of pressure x force, plus the free moment about the plates'
            // vertical, lab Z), and its vertical force.
            let mut foot = vec![Load3::default(); n_analog_samples];
            let mut fz = vec![0.0; n_analog_samples];
            for &k in &plates {
                let l = &loads[k];
                for s in (0..n_analog_samples).filter(|&s| owner[k][s] as usize == si) {
                    let force = l.force[s];
                    let moment =
                        add(cross(scale(l.cop[s], to_m), force), [0.0, 0.0, l.free_moment[s] * to_m]);
                    foot[s].force = add(foot[s].force, scale(force, 1.0 / mass));
                    foot[s].moment = add(foot[s].moment, scale(moment, 1.0 / mass));
                    fz[s] += force[2];
                }
            }
            let filtered = |g: &dyn Fn(&Load3) -> f64| {
                lowpass_values(&analog_time, &foot.iter().map(g).collect::<Vec<_>>(), f.cutoff_hz, f.start)
            };
            let at_frame = |i: usize| (i * per_frame).min(n_analog_samples.saturating_sub(1));
            match settings.moments {
                // The sagittal load, (F . forward, F . up) and the moment about the plane's normal
                // (`x F_y - y F_x` at the centre of pressure; the free moment has no part in it).
                Moments::Sagittal => {
                    let ch = [
                        filtered(&|l| dot(l.force, forward)),
                        filtered(&|l| dot(l.force, up)),
                        filtered(&|l| dot(l.moment, normal)),
                    ];
                    for (i, l) in load.iter_mut().enumerate() {
                        *l = ch.each_ref().map(|c| c[at_frame(i)]);
                    }
                }
                // The whole load filtered, and its projection for the sagittal angles.
                Moments::Distal3d => {
                    let fc = [0, 1, 2].map(|k| filtered(&|l| l.force[k]));
                    let mc = [0, 1, 2].map(|k| filtered(&|l| l.moment[k]));
                    for i in 0..n {
                        let s = at_frame(i);
                        let l3 =
                            Load3 { force: fc.each_ref().map(|c| c[s]), moment: mc.each_ref().map(|c| c[s]) };
                        load[i] = [dot(l3.force, forward), dot(l3.force, up), dot(l3.moment, normal)];
                        load3[i] = l3;
                    }
                }
            }
            for (i, v) in vertical_grf_bw.iter_mut().enumerate() {
                *v = fz[at_frame(i)] / (mass * GRAVITY);
            }
            events = force_events(&analog_time, &fz, settings.fz_threshold, 0.05);
        }
        let leg = LegTracks {
            trunk_top: pelvis_top_t.clone(),
            trunk_bottom: pelvis_bottom_t.clone(),
            hip: hip_t,
            knee: knee_t,
            ankle: ankle_t.clone(),
            heel: heel_t.clone(),
            toe: toe_t.clone(),
            foot_from: ankle_t,
            foot_to: toe_t.clone(),
        };
        let mut result = inverse_dynamics(&time, &leg, &load, &settings.anthro);
        if settings.moments == Moments::Distal3d {
            let leg3 = plug_in_gait_leg(c3d, &plane, side, &time, f)?;
            let r3 = inverse_dynamics_3d(&leg3, &load3, &settings.anthro, up);
            for j in 0..3 {
                result.force[j] = [0, 1].map(|k| r3.force[j].iter().map(|v| plane.project(*v)[k]).collect());
            }
            result.moment = r3.flexion_moment;
            result.power = r3.power;
        }
        let pelvis_x: Vec<f64> = pelvis_top_t.p.iter().map(|q| q[0]).collect();
        let heel_rel: Vec<f64> = heel_t.p.iter().zip(&pelvis_x).map(|(q, px)| q[0] - px).collect();
        let toe_rel: Vec<f64> = toe_t.p.iter().zip(&pelvis_x).map(|(q, px)| q[0] - px).collect();
        let kin = kinematic_events(&time, &heel_rel, &toe_rel, 0.3);
        if plates.is_empty() {
            events = kin.clone();
        } else {
            // Foot off from the toe's motion (see the module notes); foot strike from the load.
            events.retain(|e| e.kind == EventKind::FootStrike);
            events.extend(kin.iter().filter(|e| e.kind == EventKind::FootOff).cloned());
            events.sort_by(|a, b| a.time.total_cmp(&b.time));
        }
        let toe_velocity = toe_t.v.iter().map(|v| v[0]).collect();
        sides.push(SideResult {
            side,
            result,
            plates,
            events,
            kinematic_events: kin,
            vertical_grf_bw,
            toe_velocity,
            load,
        });
    }
    Ok(TrialResult { mass_kg: mass, forward, time, sides, analog_time, total_vertical_n })
}

/// Foot strikes and foot offs of one side.
pub fn strikes_and_offs(events: &[GaitEvent]) -> (Vec<f64>, Vec<f64>) {
    (times(events, EventKind::FootStrike), times(events, EventKind::FootOff))
}
