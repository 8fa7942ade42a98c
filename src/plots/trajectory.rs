//! Figures of a simulation over several steps.

use super::timeline::Timeline;
use super::timeline3d::hip_centre;
use crate::viz::{Figure, LineStyle, Series};
use crate::walkers::{Walker, ground_reaction, slope_components, slope_to_world};

/// Indices of the coordinates (the variables in the unit of the first, `rad` for the walkers'
/// angles, `m` for a runner's positions) and of their rates (`NAME_dot`), if any.
fn angle_pairs<const N: usize, W: Walker<N>>(w: &W) -> Vec<(usize, Option<usize>)> {
    let units = w.state_units();
    (0..N).filter(|&i| units[i] == units[0]).map(|i| (i, w.rate_of(i))).collect()
}

/// The heel strikes and the impacts inside the steps (knee strikes) as vertical lines, each
/// kind labelled once.
fn with_strikes<const N: usize>(mut fig: Figure, tl: &Timeline<N>) -> Figure {
    for (k, t) in tl.strikes.iter().enumerate() {
        fig = fig.vline(*t, if k == 0 { "heel strike" } else { "" });
    }
    let mut named: Vec<&str> = Vec::new();
    for (t, name) in &tl.switches {
        let label = if named.contains(name) { "" } else { name };
        named.push(name);
        fig = fig.vline(*t, label);
    }
    fig
}

/// Each angle against time, heel strikes marked (seed 000 Fig. 4; McGeer 1990 Fig. 2).
pub fn angles_figure<const N: usize, W: Walker<N>>(w: &W, tl: &Timeline<N>) -> Figure {
    let u = w.units();
    let unit = w.state_units()[0];
    let what = if unit == "rad" { "angle" } else { "position" };
    let mut fig = Figure::new(
        format!("{}: {what}s over {} steps", w.name(), tl.strikes.len()),
        format!("time [{}]", u.time),
        format!("{what} [{unit}]"),
    );
    for (i, _) in angle_pairs(w) {
        let pts = split_at_strikes(tl, |_, x| x[i]);
        fig = fig.with_series(Series::new(w.state_names()[i], pts).color(i));
    }
    with_strikes(fig, tl)
}

/// Points of `value` along the timeline with a break (NaN) at each heel strike, so the jump of
/// the impact is not drawn as motion.
fn split_at_strikes<const N: usize>(
    tl: &Timeline<N>,
    value: impl Fn(usize, &[f64; N]) -> f64,
) -> Vec<(f64, f64)> {
    let mut pts = Vec::with_capacity(tl.points.len() + tl.strikes.len());
    let mut last_step = usize::MAX;
    for (t, step, _, s) in &tl.points {
        if *step != last_step && last_step != usize::MAX {
            pts.push((f64::NAN, f64::NAN));
        }
        last_step = *step;
        pts.push((*t, value(s.mode, &s.state)));
    }
    pts
}

/// Each angle against its rate; the impact jumps dashed.
pub fn phase_figure<const N: usize, W: Walker<N>>(w: &W, tl: &Timeline<N>) -> Figure {
    let names = w.state_names();
    let units = w.state_units();
    let pairs: Vec<(usize, usize)> =
        angle_pairs(w).into_iter().filter_map(|(i, r)| r.map(|r| (i, r))).collect();
    let rate_unit = pairs.first().map_or("rad/s", |p| units[p.1]);
    let (what, rate) = if units[0] == "rad" { ("angle", "angular rate") } else { ("position", "velocity") };
    let mut fig = Figure::new(
        format!("{}: phase portrait", w.name()),
        format!("{what} [{}]", units[0]),
        format!("{rate} [{rate_unit}]"),
    );
    for (i, r) in pairs {
        let mut pts = Vec::new();
        let mut jumps = Vec::new();
        let mut last: Option<(usize, [f64; N])> = None;
        for (_, step, _, s) in &tl.points {
            if let Some((ls, lx)) = last
                && ls != *step
            {
                jumps.push((lx[i], lx[r]));
                jumps.push((s.state[i], s.state[r]));
                jumps.push((f64::NAN, f64::NAN));
                pts.push((f64::NAN, f64::NAN));
            }
            pts.push((s.state[i], s.state[r]));
            last = Some((*step, s.state));
        }
        fig = fig.with_series(Series::new(format!("{} vs {}", names[r], names[i]), pts).color(i));
        if !jumps.is_empty() {
            fig = fig.with_series(
                Series::new(format!("heel strike ({})", names[i]), jumps).style(LineStyle::Dashed).color(i),
            );
        }
    }
    fig
}

/// The hip's path in the world, with the slope, at equal aspect; a 3-D walker's is the
/// middle of its hip axle, seen from the side.
pub fn hip_path_figure<const N: usize, W: Walker<N>>(w: &W, tl: &Timeline<N>) -> Figure {
    let u = w.units();
    let mut hip = Vec::new();
    let mut last_step = usize::MAX;
    for (i, (_, step, foot, s)) in tl.points.iter().enumerate() {
        if *step != last_step && last_step != usize::MAX {
            hip.push((f64::NAN, f64::NAN));
        }
        last_step = *step;
        if let Some(h) = tl.walk3d.as_ref().and_then(|walk| hip_centre(&walk.points[i].2)) {
            let p = slope_to_world(w.slope(), [h[0], h[1]]);
            hip.push((p[0], p[1]));
            continue;
        }
        let (joints, _) = w.pose(&s.state);
        let h = joints.iter().find(|j| j.name == "hip" || j.name == "hub").map_or(joints[0].at, |j| j.at);
        hip.push((foot[0] + h[0], foot[1] + h[1]));
    }
    let first = tl.feet.first().copied().unwrap_or([0.0, 0.0]);
    let last = tl.feet.last().copied().unwrap_or([0.0, 0.0]);
    Figure::new(
        format!("{}: path of the hip", w.name()),
        format!("forward [{}]", u.length),
        format!("height [{}]", u.length),
    )
    .line("hip", hip, 0)
    .line("ground", vec![(first[0], first[1]), (last[0], last[1])], 7)
    // one length unit as long across as up, so the slope is drawn at its own angle
    .equal_aspect(true)
    .markers("contact points", tl.feet.iter().map(|p| (p[0], p[1])).collect(), 7)
}

/// Normal and tangential ground reaction on the stance foot over time.
pub fn grf_figure<const N: usize, W: Walker<N>>(w: &W, tl: &Timeline<N>) -> Figure {
    let u = w.units();
    let force_unit = if u.mass == "kg" { "N".to_string() } else { "M g".to_string() };
    let normal = split_at_strikes(tl, |mode, x| slope_components(w.slope(), ground_reaction(w, mode, x)).0);
    let tangential =
        split_at_strikes(tl, |mode, x| slope_components(w.slope(), ground_reaction(w, mode, x)).1);
    let fig = Figure::new(
        format!("{}: ground reaction on the stance foot", w.name()),
        format!("time [{}]", u.time),
        format!("force [{force_unit}]"),
    )
    .line("normal", normal, 0)
    .line("along the slope", tangential, 1);
    with_strikes(fig, tl)
}
