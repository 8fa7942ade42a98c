//! What the human verbs draw: `--animate FILE.html|gif` (the models walking, measured and
//! simulated overlaid) and `--report DIR` (DIR/index.html: the run's numbers, the animation and
//! the figures), with `--grf-scale` for the force arrows. Targets are checked before any work;
//! files are written whole or not at all.

use super::output::check_targets;
use ambler::viz::plot::Figure;
use ambler::viz::{Animation, Report, Section, html_escape, save_animation};
use anyhow::{Context, Result, bail};
use clap::Args;
use std::path::{Path, PathBuf};

#[derive(Args, Debug, Clone)]
pub struct ViewArgs {
    /// Animate the model walking, measured and simulated overlaid, to FILE.html (a player) or
    /// FILE.gif.
    #[arg(long)]
    pub animate: Option<PathBuf>,
    /// Write a report page DIR/index.html: the run's numbers, the animation and the figures.
    #[arg(long)]
    pub report: Option<PathBuf>,
    /// Newtons per metre of the ground-force arrows, in [10, 1e6].
    #[arg(long, default_value_t = 1000.0, allow_negative_numbers = true)]
    pub grf_scale: f64,
}

impl ViewArgs {
    /// Anything to draw.
    pub fn wanted(&self) -> bool {
        self.animate.is_some() || self.report.is_some()
    }

    /// Check every target and the scale before any work.
    pub fn check(&self) -> Result<()> {
        if !(self.grf_scale.is_finite() && (10.0..=1e6).contains(&self.grf_scale)) {
            bail!(
                "--grf-scale {} is outside its valid range [10, 1e6] N per m",
                ambler::io::shortest(self.grf_scale)
            );
        }
        if let Some(p) = &self.animate {
            let ext = p.extension().and_then(|e| e.to_str()).map(str::to_ascii_lowercase);
            if !matches!(ext.as_deref(), Some("html") | Some("gif")) {
                bail!("--animate {}: the animation is written as FILE.html or FILE.gif", p.display());
            }
            check_targets([Some(p.as_path())])?;
        }
        if let Some(dir) = &self.report {
            check_folder(dir)?;
        }
        Ok(())
    }

    /// Write what was asked for: the animation, and the report with `lines` (the run's
    /// summary), `about` (HTML on what the animation shows) and `figures`. Prints what it wrote
    /// unless `quiet`.
    pub fn write(
        &self,
        anim: &Animation,
        lines: &[String],
        about: &str,
        figures: &[(String, Figure)],
        quiet: bool,
    ) -> Result<()> {
        if let Some(p) = &self.animate {
            save_animation(anim, p)?;
            if !quiet {
                outln!("animation: {} ({} frames)", p.display(), anim.frames.len());
            }
        }
        if let Some(dir) = &self.report {
            let mut run = String::from("<pre>");
            for l in lines {
                run.push_str(&html_escape(l));
                run.push('\n');
            }
            run.push_str("</pre>");
            let mut figs = Section::new("Figures", "");
            for (_, f) in figures {
                figs = figs.image(f.title.clone(), f.to_svg());
            }
            let report = Report::new(anim.title.clone())
                .section(Section::new("The run", run))
                .section(Section::new("Walking", about).animation(anim.clone()))
                .section(figs);
            std::fs::create_dir_all(dir)
                .with_context(|| format!("cannot create the folder {}", dir.display()))?;
            let page = dir.join("index.html");
            report.save(&page)?;
            if !quiet {
                outln!("report: {}", page.display());
            }
        }
        Ok(())
    }
}

/// A report folder can be made: it is a folder already, or the nearest part of its path that
/// exists is a folder (nothing is created until the report is written).
fn check_folder(dir: &Path) -> Result<()> {
    let mut at = Some(dir);
    while let Some(p) = at {
        if p.as_os_str().is_empty() {
            return Ok(());
        }
        if let Ok(m) = std::fs::metadata(p) {
            if m.is_dir() {
                return Ok(());
            }
            bail!("--report {}: cannot create the folder, {} is not a folder", dir.display(), p.display());
        }
        at = p.parent();
    }
    Ok(())
}
