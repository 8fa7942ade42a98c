//! The human models walking: measured and simulated overlaid on one ground.
//!
//! Overlaid rather than side by side: both start from the measured state on the same ground
//! and hold their contacts where the measured feet are, so one on the other shows directly
//! how far each joint and each foot's force has left the measurement, where a copy offset
//! sideways would have the eye compare two figures a metre apart. The measured body is drawn
//! grey and wider, under the simulated one in blue; the forces likewise (purple under
//! vermillion), and the legend in every frame says so, with the force scale.

use super::human_poses::{load_arrow, nine_segment_figure, seven_link_figure};
use super::human_scene::{MEASURED, SIMULATED, SceneFrame, body_animation};
use crate::human::error::Result;
use crate::human::inverse::plate_wrench;
use crate::human::nine_segment::{FootLoad, NineSegment};
use crate::human::seven_link::SevenLink;
use crate::human::seven_link_sim::{Sample, Workspace};
use crate::human::simulate::Simulation;
use crate::human::trial_motion::TrialMotion;
use crate::viz::Animation;

const NO_LOAD: FootLoad = FootLoad { force: [0.0; 2], moment: 0.0, cop: f64::NAN };

/// The force scale line of a legend.
fn scale_line(scale: f64) -> String {
    format!("arrows: ground force from the centre of pressure, {} N per m", crate::io::shortest(scale))
}

/// Frames per second for playback in real time of samples `dt` apart.
fn real_time(dt: f64) -> f64 {
    if dt.is_finite() && dt > 0.0 { (1.0 / dt).clamp(1.0, 120.0) } else { 30.0 }
}

/// The nine-segment model's simulated gait cycle `sim` over the measured motion of the trial
/// `motion` it was simulated on: at each sample the measured pose (the trial's coordinates at
/// that frame, as the inverse dynamics uses them) with the plates' loads moved with the feet,
/// and the simulated pose with its contact forces; forces at `scale` \[N/m\].
pub fn nine_segment_animation(
    model: &NineSegment,
    motion: &TrialMotion,
    sim: &Simulation,
    scale: f64,
) -> Result<Animation> {
    let mut m = model.clone();
    let mut frames = Vec::with_capacity(sim.samples.len());
    let mut changes = 0;
    for (k, s) in sim.samples.iter().enumerate() {
        if k > 0 && sim.samples[k - 1].phase != s.phase {
            changes += 1;
        }
        let i = motion.time.partition_point(|&t| t < s.time - 1e-9).min(motion.len().saturating_sub(1));
        // the plate wrench needs kinematics at the measured pose, which the figure leaves
        let mut measured = nine_segment_figure(&mut m, &motion.q[i], Some(&s.phase), &[NO_LOAD; 2])?;
        let plates = [0, 1].map(|side| FootLoad::from_wrench(plate_wrench(&m, motion, side, i)));
        measured.loads = plates.iter().filter_map(load_arrow).collect();
        let simulated = nine_segment_figure(&mut m, &s.q, Some(&s.phase), &s.loads)?;
        frames.push(SceneFrame {
            time: s.time,
            step: changes,
            bodies: vec![(measured, MEASURED), (simulated, SIMULATED)],
            notes: vec![format!(
                "{:.0} % of the gait cycle, feet {} (left-right)",
                sim.percent(s.time),
                s.phase.label()
            )],
        });
    }
    let dt = if sim.samples.len() > 1 { sim.samples[1].time - sim.samples[0].time } else { 0.0 };
    let legend = vec![
        "grey: measured (markers; plate forces)".to_string(),
        "blue: simulated (contact constraint forces)".to_string(),
        scale_line(scale),
    ];
    let title = format!("Nine-segment model, gait cycle {}: measured and simulated", sim.settings.stride);
    Ok(body_animation(&title, &frames, scale, real_time(dt), &legend))
}

/// The seven-link model's run `shown` (samples of one stride of `period` seconds or more; the
/// readout's step counts the strides), every `every`-th sample, forces at `scale` \[N/m\]; with `reference`, the prescribed run (its joints on the
/// measured angles, its base by Newton's law) sampled at the same times, drawn under it as the
/// measured motion. Without one, `shown` is the prescribed run itself: its joints are the
/// measured ones, so there is no other pose to draw.
pub fn seven_link_animation(
    sl: &SevenLink,
    shown: &[Sample],
    reference: Option<&[Sample]>,
    period: f64,
    scale: f64,
    every: usize,
) -> Result<Animation> {
    let every = every.max(1);
    let mut ws = Workspace::new(sl);
    let mut frames = Vec::with_capacity(shown.len() / every + 1);
    for (k, s) in shown.iter().enumerate().step_by(every) {
        let mut bodies = Vec::with_capacity(2);
        if let Some(r) = reference.and_then(|r| r.get(k)) {
            bodies.push((seven_link_figure(sl, &mut ws, &r.q, &r.v)?, MEASURED));
        }
        bodies.push((seven_link_figure(sl, &mut ws, &s.q, &s.v)?, SIMULATED));
        let stride = (s.t / period).floor().max(0.0);
        let note = format!("{:.0} % of the stride", 100.0 * (s.t / period - stride));
        frames.push(SceneFrame { time: s.t, step: stride as usize, bodies, notes: vec![note] });
    }
    let dt = if shown.len() > every { shown[every].t - shown[0].t } else { 0.0 };
    let mut legend = match reference {
        Some(_) => vec![
            "grey: measured joint angles (prescribed run)".to_string(),
            "blue: torque-driven with tracking".to_string(),
        ],
        None => vec!["blue: measured joint angles, base by Newton's law".to_string()],
    };
    legend.push("circles: sole spheres; thin arrows: each sphere's spring-damper force".into());
    legend.push(scale_line(scale));
    let title = if reference.is_some() {
        "Seven-link model: measured and tracked"
    } else {
        "Seven-link model on the measured stride"
    };
    Ok(body_animation(title, &frames, scale, real_time(dt), &legend))
}
