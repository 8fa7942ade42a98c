//! `ambler report [MODEL]`: one self-contained HTML page about a walker.

use super::ReportArgs;
use super::cycle::gait_figures;
use super::output::num;
use ambler::gait::{ContinuationOptions, Scale, continue_gaits};
use ambler::gait::{Gait, find_gaits, spectral_radius};
use ambler::hybrid::simulate;
use ambler::num::Options;
use ambler::plots::{
    continuation_figure, grf_figure, hip_path_figure, multiplier_figure, timeline, walker_animation,
};
use ambler::viz::{Report, Section, html_escape, table_html};
use ambler::walkers::{ParamKind, Walker, build, model_info};
use ambler::with_walker;
use anyhow::{Context, Result, bail};

pub fn run(a: &ReportArgs) -> Result<()> {
    if super::gait_report::is_gait_file(&a.model) {
        return super::gait_report::run(a);
    }
    if a.steps == 0 || a.steps > 200 {
        bail!("--steps {} is outside its valid range [1, 200]", a.steps);
    }
    let walker = build(&a.model, &a.set)?;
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
        report = report.section(
            Section::new(
                format!("The {} gait walking", gait.name),
                format!(
                    "<p>{} steps from the fixed point, one {} of walking per second of playback. Outcome: {}.</p>",
                    a.steps,
                    html_escape(w.units().time),
                    html_escape(&traj.outcome.to_string())
                ),
            )
            .animation(walker_animation(w, &tl, fps))
            .image(hip.title.clone(), hip.to_svg())
            .image(grf.title.clone(), grf.to_svg()),
        );
    }
    if let Some(section) = slope_sweep_section(w, options) {
        report = report.section(section);
    }
    std::fs::create_dir_all(&a.out)
        .with_context(|| format!("cannot create the folder {}", a.out.display()))?;
    let page = a.out.join("index.html");
    report.save(&page)?;
    println!("report: {}", page.display());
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
    let summary: Vec<Vec<String>> = gaits
        .iter()
        .map(|g| {
            vec![
                g.name.clone(),
                if g.stable { "stable".into() } else { "unstable".into() },
                num(g.period),
                num(g.step_length),
                num(g.speed),
                num(g.collision_loss),
                num(g.cost_of_transport),
                num(spectral_radius(&g.modes)),
            ]
        })
        .collect();
    let headers = [
        "gait".to_string(),
        "stability".into(),
        format!("period [{}]", u.time),
        format!("step length [{}]", u.length),
        format!("speed [{}/{}]", u.length, u.time),
        format!("collision loss [{}]", u.energy),
        "cost of transport".into(),
        "max |multiplier|".into(),
    ];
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
        html.push_str(&format!("<h3>{} gait: state just after heel strike</h3>", html_escape(&g.name)));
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
        html.push_str(&format!("<h3>{} gait: multipliers and mode shapes</h3>", html_escape(&g.name)));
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

/// Each gait followed in the slope from a quarter of the walker's slope to twice it, with its
/// bifurcations (pseudo-arclength continuation, `ambler sweep`).
fn slope_sweep_section<const N: usize, W: Walker<N>>(w: &W, options: Options) -> Option<Section> {
    let slope = w.slope();
    if slope <= 0.0 || !w.params().specs.iter().any(|s| s.name == "slope") {
        return None;
    }
    let (from, to) = (0.25 * slope, (2.1 * slope).min(1.5));
    let opts = ContinuationOptions::new("slope", from, to, Scale::Linear, options);
    let cont = continue_gaits(w, &opts).ok()?;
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
    let fig = continuation_figure(w.name(), "slope [rad]", names[0], 0, false, &cont);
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
