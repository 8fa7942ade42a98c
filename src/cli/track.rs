//! `ambler track FRAMES --markers SET.toml`: coloured markers through a folder of frames, a
//! GIF or a video; angles with rates and accelerations; plots; the model set against them.

use super::output::{num, write_atomic};
use super::plot::write_figures;
use super::track_plot::{angle_figure, compare_figure, rate_figure, tracks_picture};
use ambler::vision::compare::{Comparison, FRACTIONS};
use ambler::vision::csv::tracking_csv;
use ambler::vision::track_request::{TrackRequest, track_frames};
use ambler::vision::{Flag, MarkerSet, Tracking};
use anyhow::{Context, Result, bail};
use clap::Args;
use std::path::PathBuf;

/// `ambler track` options.
#[derive(Args, Debug)]
pub struct TrackArgs {
    /// A folder of PNG/JPEG frames, an animated GIF, or a video file (read with ffmpeg).
    pub frames: PathBuf,
    /// The marker set (TOML): colour boxes, zones, angles, scale (models/markers/*.toml).
    #[arg(long)]
    pub markers: PathBuf,
    /// Frames per second (overrides the file's rate; needed for a folder of frames).
    #[arg(long)]
    pub fps: Option<f64>,
    /// Gap filling: linear (seed 002's regression), cubic (the same with a cubic), spline or
    /// none (overrides the set's).
    #[arg(long)]
    pub fill: Option<String>,
    /// Write the per-frame CSV here.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Draw the tracks over the first frame, the angles and rates against time (and the
    /// comparison with --compare) into this folder.
    #[arg(long)]
    pub plot: Option<PathBuf>,
    /// Compare the tracked angles with this walker's gait (see `ambler models`).
    #[arg(long, value_name = "MODEL")]
    pub compare: Option<String>,
    /// Set a parameter of the --compare walker, `NAME=VALUE`. Repeatable.
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<String>,
    /// Print the time spent decoding and tracking, and frames per second, on stderr.
    #[arg(long)]
    pub timing: bool,
}

impl TrackArgs {
    fn request(&self) -> TrackRequest {
        TrackRequest {
            frames: self.frames.clone(),
            markers: self.markers.clone(),
            fps: self.fps,
            fill: self.fill.clone(),
            compare: self.compare.clone(),
            set: self.set.clone(),
        }
    }
}

pub fn run(a: &TrackArgs) -> Result<()> {
    let run = track_frames(&a.request())?;
    let tr = &run.tracking;
    if a.timing {
        eprintln!(
            "decoded and tracked {} frames in {:.3} s: {:.1} frames/s on {} threads; detection alone {:.1} frames/s per thread",
            tr.info.count,
            run.seconds,
            tr.info.count as f64 / run.seconds,
            rayon::current_num_threads(),
            tr.info.count as f64 / tr.detect_seconds.max(1e-9)
        );
    }
    if let Some(path) = &a.out {
        write_atomic(path, tracking_csv(tr).as_bytes())?;
    }
    let mut written = Vec::new();
    if let Some(dir) = &a.plot {
        if dir.extension().is_some() {
            bail!(
                "--plot {}: give a folder (the tracks, angles and rates are separate pictures)",
                dir.display()
            );
        }
        std::fs::create_dir_all(dir)
            .with_context(|| format!("cannot create the folder {}", dir.display()))?;
        let first = run.source.first()?;
        let png = tracks_picture(&first, tr)?;
        let p = dir.join("tracks.png");
        write_atomic(&p, &png)?;
        written.push(p);
        let mut figs = vec![("angles".to_string(), angle_figure(tr)), ("rates".to_string(), rate_figure(tr))];
        if let Some((model, c)) = &run.comparison {
            figs.push(("compare".to_string(), compare_figure(tr, c, model)));
        }
        written.extend(write_figures(dir, &figs)?);
    }
    print_summary(a, &run.set, tr);
    if let Some((model, c)) = &run.comparison {
        print_comparison(model, tr, c);
    }
    if let Some(p) = &a.out {
        outln!("CSV: {}", p.display());
    }
    for p in written {
        outln!("plot: {}", p.display());
    }
    Ok(())
}

fn counts(flags: &[Flag]) -> (usize, usize, usize) {
    let c = |f: Flag| flags.iter().filter(|x| **x == f).count();
    (c(Flag::Found), c(Flag::Filled), c(Flag::Lost))
}

fn print_summary(a: &TrackArgs, set: &MarkerSet, tr: &Tracking) {
    let rate = if a.fps.is_some() { "--fps" } else { "the file's rate" };
    outln!(
        "{}: {} frames {}x{} at {} fps ({rate})",
        a.frames.display(),
        tr.info.count,
        tr.info.width,
        tr.info.height,
        ambler::io::shortest(tr.fps)
    );
    outln!(
        "scale {} m/px, gaps filled by {}, at most {} frames",
        num(tr.metres_per_pixel),
        set.limits.fill.name(),
        set.limits.max_gap
    );
    outln!();
    outln!("{:<14} {:>6} {:>7} {:>6}  {:>14}", "marker", "found", "filled", "lost", "partly hidden");
    for (k, t) in tr.tracks.iter().enumerate() {
        let (f, fi, l) = counts(&t.flags);
        outln!("{:<14} {:>6} {:>7} {:>6}  {:>14}", t.name, f, fi, l, tr.dropped[k]);
    }
    if tr.angles.is_empty() {
        return;
    }
    outln!();
    outln!(
        "{:<14} {:>6} {:>7} {:>6}  {:>10} {:>10} {:>14}",
        "angle",
        "found",
        "filled",
        "lost",
        "min [rad]",
        "max [rad]",
        "max |rate| [rad/s]"
    );
    for a in &tr.angles {
        let (f, fi, l) = counts(&a.flags);
        let fin = |v: &[f64]| v.iter().copied().filter(|x| x.is_finite()).collect::<Vec<_>>();
        let ang = fin(&a.angle);
        let lo = ang.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = ang.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let peak = fin(&a.rate).iter().fold(0.0f64, |m, v| m.max(v.abs()));
        outln!("{:<14} {:>6} {:>7} {:>6}  {:>10.4} {:>10.4} {:>14.4}", a.name, f, fi, l, lo, hi, peak);
    }
}

fn print_comparison(model: &str, tr: &Tracking, c: &Comparison) {
    outln!();
    outln!("against {model}: model time = camera time + {:.4} s (best fit over two steps)", c.shift);
    outln!("RMS difference over the {} frames where every angle is found:", c.frames);
    for (a, r) in tr.angles.iter().zip(&c.rms) {
        outln!("  {:<14} {:>9.4} rad ({:.3} deg)", a.name, r, r.to_degrees());
    }
    let Some(s) = &c.step else {
        outln!("no whole step of the model lies inside the video: no table");
        return;
    };
    outln!();
    outln!(
        "one step (seed 002, Table 3 layout): camera {:.4} s to {:.4} s, period {:.4} s",
        s.start,
        s.start + s.period,
        s.period
    );
    let mut head = format!("{:<14} {:<9}", "angle [rad]", "fraction");
    for f in FRACTIONS {
        head.push_str(&format!(" {f:>9}"));
    }
    outln!("{head}");
    let row = |v: &[f64]| {
        v.iter()
            .map(|x| format!(" {:>9}", if x.is_finite() { format!("{x:.4}") } else { "-".into() }))
            .collect::<String>()
    };
    for (k, a) in tr.angles.iter().enumerate() {
        let diff: Vec<f64> = s.tracked[k].iter().zip(&s.model[k]).map(|(t, m)| t - m).collect();
        outln!("{:<14} {:<9}{}", a.name, "tracked", row(&s.tracked[k]));
        outln!("{:<14} {:<9}{}", "", "model", row(&s.model[k]));
        outln!("{:<14} {:<9}{}", "", "diff", row(&diff));
    }
}
