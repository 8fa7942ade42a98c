//! What the rough-terrain verbs (`passage`, `metastable`, `roughness`) share: the terrain
//! option, the gait to start from, and checkpoints of finished items.

use super::start::parse_state;
use ambler::gait::{Gait, Roughness, find_gaits};
use ambler::num::Options;
use ambler::walkers::Walker;
use anyhow::{Context, Result, bail};
use clap::Args;
use serde::Serialize;
use serde::de::DeserializeOwned;
use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::sync::Mutex;

/// `--terrain` and `--seed`.
#[derive(Args, Debug, Clone)]
pub struct TerrainArgs {
    /// Per-step slope change [rad]: `normal:SD`, `uniform:HALF_WIDTH` or `file:PATH` (measured
    /// slope changes, one a line, drawn at random).
    #[arg(long, default_value = "normal:0.01")]
    pub terrain: String,
    /// Seed of the terrain draws (the same seed gives the same terrain on any number of
    /// threads).
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
}

/// The distribution named by `--terrain`.
pub fn parse_roughness(text: &str) -> Result<Roughness> {
    let (kind, value) = text.split_once(':').unwrap_or((text, ""));
    let number = |what: &str| -> Result<f64> {
        let v: f64 = value.trim().parse().ok().filter(|v: &f64| v.is_finite()).with_context(|| {
            format!("--terrain {text}: '{value}' is not a number ({what} in rad, in [0, 1])")
        })?;
        Ok(v)
    };
    let r = match kind.trim() {
        "normal" => Roughness::Normal { sd: number("the standard deviation")? },
        "uniform" => Roughness::Uniform { half_width: number("the half-width")? },
        "file" => {
            let body = std::fs::read_to_string(value)
                .with_context(|| format!("--terrain {text}: cannot read the file '{value}'"))?;
            Roughness::parse_samples(&body).with_context(|| format!("--terrain {text}"))?
        }
        _ => bail!(
            "--terrain '{text}' is not normal:SD, uniform:HALF_WIDTH or file:PATH (for example normal:0.02)"
        ),
    };
    r.validate().with_context(|| format!("--terrain {text}"))?;
    Ok(r)
}

/// The gait to start from: the one named, else the first stable one.
pub fn start_gait<const N: usize, W: Walker<N>>(
    w: &W,
    options: Options,
    name: Option<&str>,
) -> Result<Gait<N>> {
    let search = find_gaits(w, options);
    let names: Vec<String> = search.gaits.iter().map(|g| g.name.clone()).collect();
    let found = match name {
        Some(n) => search.gaits.into_iter().find(|g| g.name == n),
        None => search.gaits.into_iter().find(|g| g.stable),
    };
    match (found, name) {
        (Some(g), _) => Ok(g),
        (None, Some(n)) => bail!("{} has no gait '{n}'; its gaits are: {}", w.name(), names.join(", ")),
        (None, None) if names.is_empty() => {
            bail!("no gait of {} found to start from; check its parameters with `ambler cycle`", w.name())
        }
        (None, None) => bail!(
            "{} has no stable gait to start from (its gaits: {}); name one with --gait",
            w.name(),
            names.join(", ")
        ),
    }
}

/// `NAME=VALUE,...` over a gait's state: the base state of a grid.
pub fn base_state<const N: usize, W: Walker<N>>(
    w: &W,
    gait: &[f64; N],
    at: Option<&str>,
) -> Result<[f64; N]> {
    let mut base = *gait;
    if let Some(text) = at {
        for (b, v) in base.iter_mut().zip(parse_state(w, text, false)?) {
            if let Some(v) = v {
                *b = v;
            }
        }
    }
    Ok(base)
}

/// `FILE.checkpoint` beside `FILE`.
pub fn checkpoint_path(out: &Path) -> PathBuf {
    let mut s = out.as_os_str().to_owned();
    s.push(".checkpoint");
    PathBuf::from(s)
}

/// Finished items kept, one `INDEX JSON` a line after a header naming the run, so an
/// interrupted run started again with the same arguments resumes where it stopped.
pub struct Checkpoint {
    path: PathBuf,
    file: Mutex<std::fs::File>,
}

impl Checkpoint {
    /// Open (or start) the checkpoint of the run `print` with `len` items; returns the items
    /// already finished. A torn last line is ignored.
    pub fn open<T: DeserializeOwned + Clone>(
        path: PathBuf,
        verb: &str,
        print: &str,
        len: usize,
    ) -> Result<(Checkpoint, Vec<Option<T>>)> {
        let header = format!("# ambler {verb} checkpoint v1 {print}");
        let mut done: Vec<Option<T>> = vec![None; len];
        let mut fresh = true;
        if let Ok(text) = std::fs::read_to_string(&path) {
            let mut lines = text.lines();
            if lines.next() != Some(header.as_str()) {
                bail!(
                    "{} is the checkpoint of a different {verb} run (other model, terrain or options); delete it or choose another --out",
                    path.display()
                );
            }
            fresh = false;
            for line in lines {
                if let Some((i, item)) = line.split_once(' ')
                    && let (Ok(i), Ok(item)) = (i.parse::<usize>(), serde_json::from_str::<T>(item))
                    && i < len
                {
                    done[i] = Some(item);
                }
            }
        }
        let mut f = std::fs::OpenOptions::new()
            .create(true)
            .append(!fresh)
            .write(true)
            .truncate(fresh)
            .open(&path)
            .with_context(|| format!("cannot write the checkpoint {}", path.display()))?;
        if fresh {
            writeln!(f, "{header}")?;
        } else {
            // a torn line from an interrupted run must not swallow the next one
            writeln!(f)?;
        }
        Ok((Checkpoint { path, file: Mutex::new(f) }, done))
    }

    pub fn record<T: Serialize>(&self, i: usize, item: &T) {
        if let Ok(mut f) = self.file.lock() {
            let _ = writeln!(f, "{i} {}", serde_json::to_string(item).unwrap_or_default());
        }
    }

    /// Remove the checkpoint once the results are written whole.
    pub fn remove(self) {
        let path = self.path.clone();
        drop(self);
        let _ = std::fs::remove_file(path);
    }
}

/// A count with its share, for the summaries.
pub fn share(part: f64, whole: f64) -> String {
    format!("{:6.2}%", 100.0 * part / whole.max(f64::MIN_POSITIVE))
}

/// `the NAME gait`, or `the gait` for a walker whose one gait is called `gait`.
pub fn the_gait(name: &str) -> String {
    if name == "gait" { "the gait".into() } else { format!("the {name} gait") }
}
