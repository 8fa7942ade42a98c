//! `ambler render MODEL --markers SET.toml --out DIR|FILE.gif|FILE.mp4`: the synthetic camera,
//! a walker's gait drawn as frames with coloured markers and a camera's faults, with the truth.

use super::output::{check_targets, write_atomic};
use ambler::io::shortest;
use ambler::vision::csv::truth_csv;
use ambler::vision::encode::{gif_bytes, png_frames};
use ambler::vision::ffmpeg::write_video;
use ambler::vision::{Faults, MarkerSet, Motion, RenderOptions, Rendered, render};
use ambler::walkers::{Walker, build};
use ambler::with_walker;
use anyhow::{Context, Result, bail};
use clap::Args;
use std::path::{Path, PathBuf};

/// `ambler render` options.
#[derive(Args, Debug)]
pub struct RenderArgs {
    /// Model name (see `ambler models`).
    pub model: String,
    /// Set a parameter, `NAME=VALUE`. Repeatable.
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<String>,
    /// The marker set (TOML): where each marker sits on the walker, its colour, the camera's
    /// scale and origin.
    #[arg(long)]
    pub markers: PathBuf,
    /// A folder of PNG frames, FILE.gif, or a video file (FILE.mp4, .mkv, .avi, .mov; needs ffmpeg).
    #[arg(long)]
    pub out: PathBuf,
    /// Steps of the gait to film.
    #[arg(long, default_value_t = 3)]
    pub steps: usize,
    /// Frames per second.
    #[arg(long, default_value_t = 60.0)]
    pub fps: f64,
    /// Sensor noise: standard deviation per channel [grey levels, 0-100].
    #[arg(long, default_value_t = 0.0)]
    pub noise: f64,
    /// Motion blur: exposure as a fraction of the frame interval [0-1].
    #[arg(long, default_value_t = 0.0)]
    pub blur: f64,
    /// Uneven lighting: the fraction the gain falls across the picture [0-0.9].
    #[arg(long, default_value_t = 0.0)]
    pub light: f64,
    /// Compress every frame as JPEG at this quality [1-100].
    #[arg(long)]
    pub jpeg: Option<u8>,
    /// Add a distractor of a marker's colour outside that marker's zones.
    #[arg(long)]
    pub distractor: bool,
    /// Seed of the noise.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Write the truth (markers' pixels, angles and rates per frame) as CSV here.
    #[arg(long)]
    pub truth: Option<PathBuf>,
}

enum Target {
    Folder,
    Gif,
    Video,
}

fn target(out: &Path) -> Result<Target> {
    match out.extension().and_then(|e| e.to_str()).map(str::to_ascii_lowercase).as_deref() {
        None => Ok(Target::Folder),
        Some("gif") => Ok(Target::Gif),
        Some("mp4" | "mkv" | "avi" | "mov") => Ok(Target::Video),
        Some(other) => bail!(
            "--out {}: '.{other}' is not a frame format; give a folder (PNG frames), FILE.gif or FILE.mp4",
            out.display()
        ),
    }
}

pub fn run(a: &RenderArgs) -> Result<()> {
    if a.steps == 0 || a.steps > 1000 {
        bail!("--steps {} is outside its valid range [1, 1000]", a.steps);
    }
    if !(a.fps.is_finite() && a.fps > 0.0 && a.fps <= 1000.0) {
        bail!("--fps {} is outside its valid range (0, 1000]", shortest(a.fps));
    }
    let kind = target(&a.out)?;
    if matches!(kind, Target::Video) && !ambler::vision::ffmpeg::available() {
        bail!(
            "--out {}: video files are written by the ffmpeg program, which is not installed; install it (Debian/Ubuntu: apt-get install ffmpeg) or write a folder of PNG frames or a .gif",
            a.out.display()
        );
    }
    let file_out = if matches!(kind, Target::Folder) { None } else { Some(a.out.as_path()) };
    check_targets([file_out, a.truth.as_deref()])?;
    let set = MarkerSet::load(&a.markers)?;
    let walker = build(&a.model, &a.set)?;
    let faults = Faults {
        noise: a.noise,
        blur: a.blur,
        light: a.light,
        jpeg: a.jpeg,
        distractor: a.distractor,
        seed: a.seed,
    };
    let opts = RenderOptions { fps: a.fps, faults, ..RenderOptions::default() };
    let (name, rendered) = with_walker!(&walker, w => film(w, &set, a, &opts))?;
    write_frames(&kind, &a.out, &rendered)?;
    if let Some(p) = &a.truth {
        write_atomic(p, truth_csv(&rendered, &set).as_bytes())?;
    }
    let first = &rendered.frames[0];
    outln!(
        "{name}: {} steps of the gait, {} frames {}x{} at {} fps",
        a.steps,
        rendered.frames.len(),
        first.width,
        first.height,
        shortest(a.fps)
    );
    let mut f = Vec::new();
    if a.noise > 0.0 {
        f.push(format!("noise {}", shortest(a.noise)));
    }
    if a.blur > 0.0 {
        f.push(format!("blur {}", shortest(a.blur)));
    }
    if a.light > 0.0 {
        f.push(format!("light {}", shortest(a.light)));
    }
    if let Some(q) = a.jpeg {
        f.push(format!("JPEG quality {q}"));
    }
    if let Some(d) = rendered.distractor {
        f.push(format!("distractor at ({:.0}, {:.0}) px", d[0], d[1]));
    } else if a.distractor {
        f.push("no place for a distractor outside the zones".into());
    }
    outln!("faults: {}", if f.is_empty() { "none".to_string() } else { f.join(", ") });
    outln!("frames: {}", a.out.display());
    if let Some(p) = &a.truth {
        outln!("truth CSV: {}", p.display());
    }
    Ok(())
}

fn film<const N: usize, W: Walker<N>>(
    w: &W,
    set: &MarkerSet,
    a: &RenderArgs,
    opts: &RenderOptions,
) -> Result<(String, Rendered)> {
    // the commands' default integrator: DOP853 at 1e-10
    let options = ambler::num::Options::default();
    let motion = Motion::of_gait(w, options, a.steps, (1.0 / a.fps / 20.0).min(1e-3))?;
    Ok((w.name().to_string(), render(set, &motion, opts)?))
}

/// Write the frames through the run's transaction, so that they are put in place with its
/// other files or not at all: a GIF or a folder of PNG frames directly, a video encoded by
/// ffmpeg into a temporary file and then staged.
fn write_frames(kind: &Target, out: &Path, r: &Rendered) -> Result<()> {
    match kind {
        Target::Gif => write_atomic(out, &gif_bytes(&r.frames, r.fps)?),
        Target::Video => {
            let ext = out.extension().and_then(|e| e.to_str()).unwrap_or("mp4");
            let tmp = std::env::temp_dir().join(format!("ambler-render-{}.{ext}", std::process::id()));
            let encoded = write_video(&tmp, &r.frames, r.fps)
                .map_err(anyhow::Error::from)
                .and_then(|()| std::fs::read(&tmp).with_context(|| format!("cannot read {}", tmp.display())));
            let _ = std::fs::remove_file(&tmp);
            write_atomic(out, &encoded?)
        }
        Target::Folder => write_folder(out, r),
    }
}

/// The frames as `frame_00000.png`, ... in the folder `out` (created if missing); the frames
/// of an earlier, longer film there are removed when the new ones are in place.
fn write_folder(out: &Path, r: &Rendered) -> Result<()> {
    let is_frame = |name: &str| name.starts_with("frame_") && name.ends_with(".png");
    let mut old = Vec::new();
    if out.exists() {
        let entries: Vec<_> = std::fs::read_dir(out)
            .with_context(|| format!("cannot read {}", out.display()))?
            .filter_map(|e| e.ok())
            .collect();
        let ours = entries.iter().all(|e| is_frame(&e.file_name().to_string_lossy()) && e.path().is_file());
        if !out.is_dir() || !ours {
            bail!(
                "--out {}: exists and is not a folder of frames written by ambler render; remove it or choose another",
                out.display()
            );
        }
        old = entries.iter().map(|e| e.path()).collect();
    } else {
        let parent = match out.parent() {
            Some(d) if !d.as_os_str().is_empty() => d,
            _ => Path::new("."),
        };
        if !parent.is_dir() {
            bail!("cannot write {}: the folder {} does not exist", out.display(), parent.display());
        }
        std::fs::create_dir(out).with_context(|| format!("cannot create the folder {}", out.display()))?;
    }
    let mut new = Vec::new();
    for (i, png) in png_frames(&r.frames)?.iter().enumerate() {
        let p = out.join(format!("frame_{i:05}.png"));
        write_atomic(&p, png)?;
        new.push(p);
    }
    for p in old.into_iter().filter(|p| !new.contains(p)) {
        ambler::io::Transaction::remove_after_commit(&p);
    }
    Ok(())
}
