//! The checkpoint of a basin run: `FILE.checkpoint` beside its `--out FILE`, holding the
//! finished cells so that an interrupted run resumes where it stopped.
//!
//! Format (v2): a header line `# ambler basin checkpoint v2 FINGERPRINT`, where the
//! fingerprint is the run's JSON (model, parameters, slice, steps, attractors, integrator),
//! then one line per finished cell, `INDEX CHECKSUM CELL_JSON`. The checksum is FNV-1a
//! (64 bits, hexadecimal) of the fingerprint and the line's `INDEX CELL_JSON`, so an edited
//! cell, or a cell from another run, does not match. Only a torn last line (no newline: the
//! run was killed while writing it) is dropped; anything else that does not check is refused
//! with the line number, never silently discarded or overwritten.

use anyhow::{Context, Result, bail};
use serde::{Serialize, de::DeserializeOwned};
use std::fs::File;
use std::io::Write;
use std::path::{Path, PathBuf};

const HEADER: &str = "# ambler basin checkpoint v2 ";
const FNV_OFFSET: u64 = 0xcbf2_9ce4_8422_2325;
const FNV_PRIME: u64 = 0x0000_0100_0000_01b3;

fn fnv1a(mut h: u64, bytes: &[u8]) -> u64 {
    for &b in bytes {
        h ^= u64::from(b);
        h = h.wrapping_mul(FNV_PRIME);
    }
    h
}

/// An open checkpoint: finished cells are appended to it as they come.
pub struct Checkpoint {
    path: PathBuf,
    file: File,
    /// FNV-1a state after the fingerprint and a newline.
    seed: u64,
}

/// `FILE.checkpoint` for `--out FILE`.
pub fn path_for(out: &Path) -> PathBuf {
    let mut s = out.as_os_str().to_owned();
    s.push(".checkpoint");
    PathBuf::from(s)
}

impl Checkpoint {
    /// Open the checkpoint at `path` for the run `fingerprint`: the finished cells it holds
    /// (index < `len`), and the file ready to append to. A missing file starts afresh (its
    /// header written to a temporary file and renamed, so the file is never empty).
    pub fn open<C: DeserializeOwned>(
        path: &Path,
        fingerprint: &str,
        len: usize,
    ) -> Result<(Checkpoint, Vec<Option<C>>)> {
        let seed = fnv1a(fnv1a(FNV_OFFSET, fingerprint.as_bytes()), b"\n");
        let mut done: Vec<Option<C>> = (0..len).map(|_| None).collect();
        let delete = || format!("delete {} to start afresh, or choose another --out", path.display());
        let bytes = match std::fs::read(path) {
            Ok(b) => b,
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
                let text = format!("{HEADER}{fingerprint}\n");
                ambler::io::check_target(path)?;
                let tmp = path.with_extension(format!("checkpoint.tmp{}", std::process::id()));
                std::fs::write(&tmp, text).and_then(|()| std::fs::rename(&tmp, path)).with_context(|| {
                    let _ = std::fs::remove_file(&tmp);
                    format!("cannot write the checkpoint {}", path.display())
                })?;
                let file = File::options().append(true).open(path)?;
                return Ok((Checkpoint { path: path.into(), file, seed }, done));
            }
            Err(e) => {
                return Err(e).with_context(|| format!("cannot read the checkpoint {}", path.display()));
            }
        };
        if bytes.is_empty() {
            bail!("{} is empty, so it is no checkpoint of this basin run; {}", path.display(), delete());
        }
        let Ok(text) = std::str::from_utf8(&bytes) else {
            bail!("{} is not an Ambler basin checkpoint (it is not text); {}", path.display(), delete());
        };
        let mut lines = text.split_inclusive('\n');
        let header = lines.next().unwrap_or("").trim_end_matches('\n');
        if !header.starts_with("# ambler basin checkpoint ") {
            bail!(
                "{} is not an Ambler basin checkpoint (its first line is not the header); {}",
                path.display(),
                delete()
            );
        }
        if header != format!("{HEADER}{fingerprint}") {
            bail!(
                "{} is the checkpoint of a different basin run (another model, slice, grid, step count or format version); {}",
                path.display(),
                delete()
            );
        }
        let mut valid_end = header.len() + 1;
        for (k, line) in lines.enumerate() {
            let number = k + 2;
            let Some(body) = line.strip_suffix('\n') else {
                break; // a torn last line from a killed run
            };
            let bad = |why: &str| anyhow::anyhow!("{} line {number} {why}; {}", path.display(), delete());
            let mut parts = body.splitn(3, ' ');
            let (Some(i), Some(sum), Some(json)) = (parts.next(), parts.next(), parts.next()) else {
                return Err(bad("is not INDEX CHECKSUM CELL"));
            };
            let expected = fnv1a(fnv1a(fnv1a(seed, i.as_bytes()), b" "), json.as_bytes());
            if u64::from_str_radix(sum, 16).ok() != Some(expected) {
                return Err(bad(
                    "does not match its checksum: the file was edited, damaged or belongs to another run",
                ));
            }
            let index: usize = i.parse().map_err(|_| bad("has no cell index"))?;
            if index >= len {
                return Err(bad(&format!("names cell {index}, but the grid has {len}")));
            }
            done[index] = Some(serde_json::from_str(json).map_err(|_| bad("holds no cell"))?);
            valid_end += line.len();
        }
        // drop a torn last line, so that the next record starts on a line of its own
        let file = File::options().write(true).open(path)?;
        file.set_len(valid_end as u64)?;
        drop(file);
        let file = File::options().append(true).open(path)?;
        Ok((Checkpoint { path: path.into(), file, seed }, done))
    }

    /// Append a finished cell.
    pub fn record<C: Serialize>(&mut self, index: usize, cell: &C) -> Result<()> {
        let json = serde_json::to_string(cell)?;
        let i = index.to_string();
        let sum = fnv1a(fnv1a(fnv1a(self.seed, i.as_bytes()), b" "), json.as_bytes());
        writeln!(self.file, "{i} {sum:016x} {json}")
            .with_context(|| format!("cannot write the checkpoint {}", self.path.display()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch(tag: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("ambler-ckpt-{tag}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        dir.join("basin.csv.checkpoint")
    }

    // issue 12: edited cells were trusted, garbage silently overwritten, an empty file
    // reported as "a different basin run"
    #[test]
    fn issue_12_checkpoints_refuse_edits_garbage_and_foreign_files() {
        let p = scratch("refuse");
        {
            let (mut c, done) = Checkpoint::open::<f64>(&p, "{run}", 4).unwrap();
            assert!(done.iter().all(Option::is_none));
            c.record(1, &0.5).unwrap();
            c.record(3, &2.0).unwrap();
        }
        let (_, done) = Checkpoint::open::<f64>(&p, "{run}", 4).unwrap();
        assert_eq!(done, [None, Some(0.5), None, Some(2.0)]);
        let good = std::fs::read_to_string(&p).unwrap();
        // a torn last line is dropped, and the file cut back to the last whole record
        std::fs::write(&p, format!("{good}2 00ab")).unwrap();
        let (_, done) = Checkpoint::open::<f64>(&p, "{run}", 4).unwrap();
        assert_eq!(done[2], None);
        assert_eq!(std::fs::read_to_string(&p).unwrap(), good);
        let cases = [
            (good.replace(" 0.5\n", " 0.7\n"), "checksum"),
            (good.replace("{run}", "{other}"), "different basin run"),
            (String::new(), "is empty"),
            ("garbage\n".to_string(), "not an Ambler basin checkpoint"),
        ];
        for (text, message) in cases {
            std::fs::write(&p, &text).unwrap();
            let e = Checkpoint::open::<f64>(&p, "{run}", 4).err().unwrap().to_string();
            assert!(e.contains(message), "{e}");
            assert_eq!(std::fs::read_to_string(&p).unwrap(), text, "a refused checkpoint is left alone");
        }
        std::fs::write(&p, [0xff, 0xfe, b'\n']).unwrap();
        assert!(Checkpoint::open::<f64>(&p, "{run}", 4).err().unwrap().to_string().contains("not text"));
        // records of another run with the same header do not check either
        let other = scratch("other");
        {
            let (mut c, _) = Checkpoint::open::<f64>(&other, "{other}", 4).unwrap();
            c.record(0, &1.0).unwrap();
        }
        let foreign = std::fs::read_to_string(&other).unwrap();
        let record = foreign.lines().nth(1).unwrap();
        std::fs::write(&p, format!("{good}{record}\n")).unwrap();
        assert!(Checkpoint::open::<f64>(&p, "{run}", 4).err().unwrap().to_string().contains("checksum"));
        for f in [&p, &other] {
            let _ = std::fs::remove_dir_all(f.parent().unwrap());
        }
    }
}
