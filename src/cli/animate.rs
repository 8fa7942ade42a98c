//! `ambler animate MODEL --out FILE.gif|FILE.html`.

use super::AnimateArgs;
use super::simulate::{prepare, walk};
use ambler::num::Options;
use ambler::plots::{timeline, walker_animation};
use ambler::viz::save_animation;
use ambler::walkers::Walker;
use ambler::with_walker;
use anyhow::{Result, bail};

/// Most steps in an animation (every frame is kept until the file is written).
const MAX_STEPS: usize = 1000;

pub fn run(a: &AnimateArgs) -> Result<()> {
    if !(a.fps.is_finite() && (1.0..=120.0).contains(&a.fps)) {
        bail!("--fps {} is outside its valid range [1, 120]", a.fps);
    }
    let ext = a.out.extension().and_then(|e| e.to_str()).unwrap_or("");
    if ext != "gif" && ext != "html" {
        bail!("--out {}: the animation is written as FILE.gif or FILE.html", a.out.display());
    }
    if a.run.steps > MAX_STEPS {
        bail!(
            "--steps {}: an animation holds every frame in memory, so it shows at most {MAX_STEPS} steps",
            a.run.steps
        );
    }
    super::output::check_targets([Some(a.out.as_path())])?;
    let (walker, options) = prepare(&a.run)?;
    with_walker!(&walker, w => animate(w, options, a))
}

fn animate<const N: usize, W: Walker<N>>(w: &W, options: Options, a: &AnimateArgs) -> Result<()> {
    let (traj, origin) = walk(w, options, &a.run, Some(1.0 / a.fps))?;
    let anim = walker_animation(w, &timeline(w, &traj), a.fps);
    save_animation(&anim, &a.out)?;
    outln!("{}: {} steps from {origin}", w.name(), a.run.steps);
    outln!("outcome: {}", traj.outcome);
    outln!("animation: {} ({} frames at {} fps)", a.out.display(), anim.frames.len(), a.fps);
    Ok(())
}
