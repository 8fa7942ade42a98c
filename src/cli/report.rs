//! `ambler report [MODEL]`: one self-contained HTML page about a walker.

use super::ReportArgs;
use super::cycle::gait_figures;
use super::output::num;
use ambler::gait::{Continuation, ContinuationOptions, Scale, continue_gaits};
use ambler::gait::{Gait, find_gaits, gait_label, spectral_radius};
use ambler::hybrid::{simulate, switch_names};
use ambler::num::Options;
use ambler::plots::{
    continuation_figure, grf_figure, hip_path_figure, hip_sway_figure, multiplier_figure, timeline,
    walker_animation, yaw_roll_figure,
};
use ambler::viz::{Report, Section, html_escape, table_html};
use ambler::walkers::{ParamKind, Walker, model_info};
use ambler::with_walker;
use anyhow::{Context, Result, bail};

/// What the walking section of a 3-D walker shows beyond a planar one's.
const WALK_3D: &str = "<p>The walk in the world: each step's state describes the swing leg on the right, \
     and every other step is mirrored back, so the feet alternate sides. The animation shows the walker \
     from the side and, beside it, from behind looking down the slope, with the hip's path over the last \
     two steps; the figures give the hip's lateral sway against the distance walked (McGeer 1991, Fig. 5, \
     upper right panel) and the yaw and roll of the hips against time.</p>";

pub fn run(a: &ReportArgs) -> Result<()> {
    if super::gait_report::is_gait_file(&a.model) {
        return super::gait_report::run(a);
    }
    if a.steps == 0 || a.steps > 200 {
        bail!("--steps {} is outside its valid range [1, 200]", a.steps);
    }
    let walker = super::build_walker(&a.model, &a.set)?;
    with_walker!(&walker, w => write(w, a))
}

fn write<const N: usize, W: Walker<N>>(w: &W, a: &ReportArgs) -> Result<()> {
    let options = Options::default();
    let info = model_info(w.name())?;
    let search = find_gaits(w, options);
    let mut report = Report::new(format!("Ambler report: {}", w.name()));
    report = report.section(walker_section(w, info.title, info.source, info.units));
    if search.gaits.is_empty() {
        let why = search.failures.first().cloned().unwrap_or_default();
        report = report.section(Section::new(
            "Gaits",
            format!("<p>No gait was found on these parameters: {}</p>", html_escape(&why)),
        ));
    } else {
        report = report.section(gaits_section(w, &search.gaits));
        let mut figs = Section::new(
            "Stability and motion",
            "<p>Floquet multipliers against the unit circle (a gait is stable when all lie inside), \
             and each gait's angles and phase portrait over four steps; heel strikes are marked, \
             and their jumps dashed.</p>",
        );
        for (stem, fig) in gait_figures(w, options, &search.gaits) {
            let _ = stem;
            figs = figs.image(fig.title.clone(), fig.to_svg());
        }
        report = report.section(figs);
        let gait = search.gaits.iter().find(|g| g.stable).unwrap_or(&search.gaits[0]);
        let fps = 25.0;
        let traj =
            simulate(w, options, &gait.fixed_point.state, a.steps, w.step_time_limit(), Some(1.0 / fps));
        let tl = timeline(w, &traj);
        let hip = hip_path_figure(w, &tl);
        let grf = grf_figure(w, &tl);
        let mut walking = Section::new(
            format!("{} walking", ambler::gait::the_gait_capitalised(&gait.name)),
            format!(
                "<p>{} steps from the fixed point, one {} of walking per second of playback. Outcome: {}.</p>{}",
                a.steps,
                html_escape(w.units().time),
                html_escape(&traj.outcome.to_string()),
                if tl.walk3d.is_some() { WALK_3D } else { "" }
            ),
        )
        .animation(walker_animation(w, &tl, fps))
        .image(hip.title.clone(), hip.to_svg())
        .image(grf.title.clone(), grf.to_svg());
        if let Some(walk) = &tl.walk3d {
            for fig in [hip_sway_figure(w, walk), yaw_roll_figure(w, walk)] {
                walking = walking.image(fig.title.clone(), fig.to_svg());
            }
        }
        report = report.section(walking);
    }
    if let Some(section) = slope_sweep_section(w, options) {
        report = report.section(section);
    }
    std::fs::create_dir_all(&a.out)
        .with_context(|| format!("cannot create the folder {}", a.out.display()))?;
    let page = a.out.join("index.html");
    report.save(&page)?;
    outln!("report: {}", page.display());
    Ok(())
}

fn walker_section<const N: usize, W: Walker<N>>(w: &W, title: &str, source: &str, units: &str) -> Section {
    let p = w.params();
    let rows: Vec<Vec<String>> = p
        .specs
        .iter()
        .zip(&p.values)
        .map(|(s, v)| {
            let shown = if s.kind == ParamKind::Angle {
                format!("{v} ({:.4} deg)", v.to_degrees())
            } else {
                format!("{v}")
            };
            vec![s.name.to_string(), shown, s.unit.to_string(), s.range_text(), s.description.to_string()]
        })
        .collect();
    Section::new(
        "The walker",
        format!(
            "<p><b>{}</b>: {}.</p><p>Source: {}.</p><p>Units: {}.</p>{}",
            html_escape(w.name()),
            html_escape(title),
            html_escape(source),
            html_escape(units),
            table_html(&["parameter", "value", "unit", "valid range", "meaning"], &rows)
        ),
    )
}

fn gaits_section<const N: usize, W: Walker<N>>(w: &W, gaits: &[Gait<N>]) -> Section {
    let u = w.units();
    // a kneed walker also loses energy at its knee strike: the losses' sum, per weight and
    // distance, is the cost of transport in the same row
    let knees = gaits.iter().any(|g| g.switch_loss != 0.0);
    let summary: Vec<Vec<String>> = gaits
        .iter()
        .map(|g| {
            let mut row = vec![
                gait_label(&g.name),
                if g.stable { "stable".into() } else { "unstable".into() },
                num(g.period),
                num(g.step_length),
                num(g.speed),
                num(g.collision_loss),
            ];
            if knees {
                row.push(num(g.switch_loss));
            }
            row.push(num(g.cost_of_transport));
            row.push(num(spectral_radius(&g.modes)));
            row
        })
        .collect();
    let mut headers = vec![
        "gait".to_string(),
        "stability".into(),
        format!("period [{}]", u.time),
        format!("step length [{}]", u.length),
        format!("speed [{}/{}]", u.length, u.time),
        format!("heel-strike loss [{}]", u.energy),
    ];
    if knees {
        headers.push(format!("impact loss in the step ({}) [{}]", switch_names(w).join(", "), u.energy));
    }
    headers.push("cost of transport (all losses / weight / distance)".into());
    headers.push("max |multiplier|".into());
    let header_refs: Vec<&str> = headers.iter().map(String::as_str).collect();
    let mut html = format!(
        "<p>Period-one gaits found by Newton's method on the stride function from the walker's own guesses.</p>{}",
        table_html(&header_refs, &summary)
    );
    let names = w.state_names();
    let units = w.state_units();
    for g in gaits {
        let state: Vec<Vec<String>> = (0..N)
            .map(|i| vec![names[i].to_string(), num(g.fixed_point.state[i]), units[i].to_string()])
            .collect();
        html.push_str(&format!(
            "<h3>{}: state just after {}</h3>",
            html_escape(&capitalise(&gait_label(&g.name))),
            w.section()
        ));
        html.push_str(&table_html(&["variable", "value", "unit"], &state));
        let mut hdr = vec!["multiplier".to_string(), "|multiplier|".to_string()];
        hdr.extend(names.iter().map(|n| format!("mode shape: {n}")));
        let hdr_refs: Vec<&str> = hdr.iter().map(String::as_str).collect();
        let modes: Vec<Vec<String>> = g
            .modes
            .iter()
            .map(|m| {
                let mut row = vec![complex(m.value), format!("{:.6}", m.value.norm())];
                row.extend(m.vector.iter().map(|c| complex(*c)));
                row
            })
            .collect();
        html.push_str(&format!(
            "<h3>{}: multipliers and mode shapes</h3>",
            html_escape(&capitalise(&gait_label(&g.name)))
        ));
        html.push_str(&table_html(&hdr_refs, &modes));
    }
    Section::new("Gaits", html)
}

fn complex(c: ambler::gait::Complex<f64>) -> String {
    if c.im == 0.0 {
        format!("{:.6}", c.re)
    } else {
        format!("{:.6} {} {:.6}i", c.re, if c.im < 0.0 { '-' } else { '+' }, c.im.abs())
    }
}

/// Each gait followed in the slope from the walker's own slope, where its gaits exist, down
/// towards a quarter of it and up towards twice it, with its bifurcations (pseudo-arclength
/// continuation, `ambler sweep`). A range that starts where no gait exists would draw empty
/// axes.
fn slope_sweep_section<const N: usize, W: Walker<N>>(w: &W, options: Options) -> Option<Section> {
    let slope = w.slope();
    if slope <= 0.0 || !w.params().specs.iter().any(|s| s.name == "slope") {
        return None;
    }
    let (from, to) = (0.25 * slope, (2.1 * slope).min(1.5));
    if !w.report_slope_sweep() {
        return Some(Section::new(
            "Slope sweep",
            format!(
                "<p>Not followed here: a gait search of {} takes seconds, so the continuation would take                  many minutes. Run <code>ambler sweep {} --param slope --from {from} --to {to}</code>.</p>",
                html_escape(w.name()),
                html_escape(w.name())
            ),
        ));
    }
    let sweep =
        |end: f64| continue_gaits(w, &ContinuationOptions::new("slope", slope, end, Scale::Linear, options));
    let cont = joined(sweep(from).ok()?, sweep(to).ok()?);
    if cont.branches.iter().all(|b| b.points.len() < 2) {
        return Some(Section::new(
            "Slope sweep",
            format!(
                "<p>No gait could be followed in the slope from {slope:.5} rad (towards {from:.5} and {to:.5}), \
                 so there is nothing to draw.</p>"
            ),
        ));
    }
    let rows: Vec<Vec<String>> = cont
        .bifurcations
        .iter()
        .map(|b| {
            vec![
                b.kind.name().to_string(),
                format!("{:.8}", b.value),
                format!("{:.5}", b.value.to_degrees()),
                cont.branches[b.branch].gait.clone(),
            ]
        })
        .collect();
    let names = w.state_names();
    let state = format!("{} [{}]", names[0], w.state_units()[0]);
    let fig = continuation_figure(w.name(), "slope [rad]", &state, w.section(), 0, false, &cont);
    let mult = multiplier_figure(w.name(), "slope [rad]", false, &cont);
    let mut html = format!(
        "<p>Each gait followed in the slope from {from:.5} to {to:.5} rad by pseudo-arclength continuation \
         (<code>ambler sweep {} --param slope --from {from} --to {to}</code>); stable stretches solid, \
         unstable dashed; period-doubled branches followed from each period doubling.</p>",
        html_escape(w.name())
    );
    if rows.is_empty() {
        html.push_str("<p>No bifurcation in this range.</p>");
    } else {
        html.push_str(&table_html(&["bifurcation", "slope [rad]", "slope [deg]", "on branch"], &rows));
    }
    for note in &cont.notes {
        html.push_str(&format!("<p>{}</p>", html_escape(note)));
    }
    Some(
        Section::new("Slope sweep", html)
            .image(fig.title.clone(), fig.to_svg())
            .image(mult.title.clone(), mult.to_svg()),
    )
}

/// `text` with its first letter in upper case, for a heading.
fn capitalise(text: &str) -> String {
    let mut c = text.chars();
    c.next().map(|f| f.to_uppercase().chain(c).collect()).unwrap_or_default()
}

/// One continuation from two that start at the same value and go opposite ways: each
/// period-one branch of `down` is reversed and joined to the same gait's branch of `up`; the
/// other branches of `down` follow, their indices (and their parents') mapped.
fn joined<const N: usize>(down: Continuation<N>, mut up: Continuation<N>) -> Continuation<N> {
    let mut index = Vec::with_capacity(down.branches.len());
    let mut appended = Vec::new();
    for b in down.branches {
        let twin = up
            .branches
            .iter()
            .position(|u| u.period_multiple == 1 && b.period_multiple == 1 && u.gait == b.gait);
        match twin {
            Some(t) => {
                let mut points: Vec<_> = b.points.into_iter().rev().collect();
                points.pop(); // the start, which `up` has too
                points.append(&mut up.branches[t].points);
                up.branches[t].points = points;
                index.push(t);
            }
            None => {
                index.push(up.branches.len() + appended.len());
                appended.push(b);
            }
        }
    }
    for mut b in appended {
        b.parent = b.parent.map(|p| index[p]);
        up.branches.push(b);
    }
    for mut bif in down.bifurcations {
        bif.branch = index[bif.branch];
        up.bifurcations.push(bif);
    }
    up.bifurcations.sort_by(|a, b| a.value.total_cmp(&b.value));
    up.notes.extend(down.notes);
    up
}
