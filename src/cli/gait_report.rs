//! `ambler report FILE.c3d`: the gait-lab analysis of a trial as one self-contained page.

use super::ReportArgs;
use super::gait::{TrialArgs, analyse};
use super::gait_output::{panels, summary_rows};
use ambler::viz::{Picture, Report, Section, html_escape, table_html};
use anyhow::{Context, Result, bail};

/// Does `ambler report` get a gait file rather than a walker?
pub fn is_gait_file(model: &str) -> bool {
    let lower = model.to_ascii_lowercase();
    lower.ends_with(".c3d") || lower.ends_with(".txt")
}

pub fn run(a: &ReportArgs) -> Result<()> {
    if !a.set.is_empty() {
        bail!("--set sets walker parameters; a gait report takes none");
    }
    let t = TrialArgs::defaults(a.model.clone().into());
    let analysis = analyse(&t)?;
    let figs = panels(&analysis);
    let mut report = Report::new(format!("Ambler gait report: {}", analysis.file));
    let (head, rows) = summary_rows(&analysis);
    let heads: Vec<&str> = head.iter().map(String::as_str).collect();
    report = report.section(Section::new(
        "Trial and model",
        format!(
            "<p>{}</p><p>{}</p><p>Segments: {}. Body mass {:.2} kg ({}).</p>{}",
            html_escape(&analysis.description),
            html_escape(&analysis.model),
            html_escape(&analysis.anthro.source),
            analysis.mass_kg,
            html_escape(&analysis.mass_source),
            table_html(&heads, &rows)
        ),
    ));
    let mut section = Section::new(
        "Over the gait cycle",
        "<p>Mean of each side (solid) and mean +/- one standard deviation (dashed) across strides, \
         foot off dotted. Angles and moments: hip flexion, knee flexion and ankle plantarflexion \
         positive; per kg of body mass.</p>",
    );
    for (stem, fig) in &figs {
        section = section.image(stem.replace('-', " "), fig.svg());
    }
    report = report.section(section);
    std::fs::create_dir_all(&a.out)
        .with_context(|| format!("cannot create the folder {}", a.out.display()))?;
    let path = a.out.join("index.html");
    report.save(&path)?;
    outln!("report: {}", path.display());
    Ok(())
}
