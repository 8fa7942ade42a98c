//! Staged files and the transaction that renames them together.

use super::WriteError;
use super::stale::{remove_stale_temporaries, temporary_name};
use super::target::{check_target, parent_of};
use std::cell::RefCell;
use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

/// A complete temporary file waiting to be renamed over its target.
#[derive(Debug)]
struct Staged {
    tmp: PathBuf,
    target: PathBuf,
    path: PathBuf,
}

type Pending = Option<(Vec<Staged>, Vec<PathBuf>)>;

thread_local! {
    /// The staged files of this thread's transaction (`None`: no transaction, rename at
    /// once), and the files to remove once they are in place. Per thread, so that a
    /// transaction covers the files its own thread writes.
    static ACTIVE: RefCell<Pending> = const { RefCell::new(None) };
}

fn with_active<R>(f: impl FnOnce(&mut Pending) -> R) -> R {
    ACTIVE.with(|a| f(&mut a.borrow_mut()))
}

/// All the files a run writes, put in place together by [`Transaction::commit`]. While one
/// is open on a thread, [`write_atomic`] and [`StagedFile::finish`] stage their files instead of renaming
/// them; dropping the transaction uncommitted removes every staged file.
#[derive(Debug)]
pub struct Transaction {
    committed: bool,
}

impl Transaction {
    /// Open this thread's transaction (one at a time: a second `begin` joins the first).
    pub fn begin() -> Transaction {
        with_active(|a| {
            if a.is_none() {
                *a = Some((Vec::new(), Vec::new()));
            }
        });
        Transaction { committed: false }
    }

    /// Remove `path` once every staged file is in place (a checkpoint made redundant by the
    /// file it was kept for).
    pub fn remove_after_commit(path: &Path) {
        let pending = with_active(|a| match a.as_mut() {
            Some((_, after)) => {
                after.push(path.to_path_buf());
                true
            }
            None => false,
        });
        if !pending {
            let _ = std::fs::remove_file(path);
        }
    }

    /// Rename every staged file over its target, in the order they were staged.
    pub fn commit(mut self) -> Result<(), WriteError> {
        self.committed = true;
        let (staged, after) = with_active(Option::take).unwrap_or_default();
        let mut result = Ok(());
        for s in staged {
            if result.is_ok() {
                result = std::fs::rename(&s.tmp, &s.target).map_err(|e| WriteError::io(&s.path, e));
            }
            if result.is_err() {
                let _ = std::fs::remove_file(&s.tmp);
            }
        }
        if result.is_ok() {
            for p in after {
                let _ = std::fs::remove_file(p);
            }
        }
        result
    }
}

impl Drop for Transaction {
    fn drop(&mut self) {
        if !self.committed
            && let Some((staged, _)) = with_active(Option::take)
        {
            for s in staged {
                let _ = std::fs::remove_file(&s.tmp);
            }
        }
    }
}

/// A file being written to its temporary beside the target; [`StagedFile::finish`] puts it in
/// place (or stages it in the open [`Transaction`]). Dropped unfinished, it is removed.
#[derive(Debug)]
pub struct StagedFile {
    file: Option<BufWriter<File>>,
    staged: Staged,
}

/// Start writing `path` (checked with [`check_target`]): a new temporary file with the
/// permissions of the file it will replace, after removing the temporaries of killed runs.
pub fn create_staged(path: &Path) -> Result<StagedFile, WriteError> {
    static COUNTER: AtomicU64 = AtomicU64::new(0);
    let target = check_target(path)?;
    remove_stale_temporaries(&target);
    let name = target.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    let n = COUNTER.fetch_add(1, Ordering::Relaxed);
    let tmp = parent_of(&target).join(temporary_name(&name, std::process::id(), n));
    let file =
        File::options().write(true).create_new(true).open(&tmp).map_err(|e| WriteError::io(path, e))?;
    let staged = Staged { tmp, target, path: path.to_path_buf() };
    if let Ok(m) = std::fs::metadata(&staged.target)
        && let Err(e) = file.set_permissions(m.permissions())
    {
        let _ = std::fs::remove_file(&staged.tmp);
        return Err(WriteError::io(path, e));
    }
    Ok(StagedFile { file: Some(BufWriter::with_capacity(1 << 16, file)), staged })
}

impl StagedFile {
    /// The path the user gave.
    pub fn path(&self) -> &Path {
        &self.staged.path
    }

    /// Flush and sync the file, then rename it over its target, or stage it in the open
    /// transaction.
    pub fn finish(mut self) -> Result<(), WriteError> {
        let path = self.staged.path.clone();
        let file = self.file.take().expect("finished once");
        let synced = file.into_inner().map_err(|e| e.into_error()).and_then(|f| f.sync_all());
        let staged = Staged {
            tmp: std::mem::take(&mut self.staged.tmp),
            target: self.staged.target.clone(),
            path: path.clone(),
        };
        if let Err(e) = synced {
            let _ = std::fs::remove_file(&staged.tmp);
            return Err(WriteError::io(&path, e));
        }
        let unstaged = with_active(|a| match a.as_mut() {
            Some((list, _)) => {
                list.push(staged);
                None
            }
            None => Some(staged),
        });
        match unstaged {
            None => Ok(()),
            Some(s) => std::fs::rename(&s.tmp, &s.target).map_err(|e| {
                let _ = std::fs::remove_file(&s.tmp);
                WriteError::io(&path, e)
            }),
        }
    }
}

impl Write for StagedFile {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        self.file.as_mut().expect("not finished").write(buf)
    }
    fn write_all(&mut self, buf: &[u8]) -> std::io::Result<()> {
        self.file.as_mut().expect("not finished").write_all(buf)
    }
    fn flush(&mut self) -> std::io::Result<()> {
        self.file.as_mut().expect("not finished").flush()
    }
}

impl Drop for StagedFile {
    fn drop(&mut self) {
        if self.file.is_some() {
            let _ = std::fs::remove_file(&self.staged.tmp);
        }
    }
}

/// Write `bytes` to `path` whole or not at all (see the module documentation).
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), WriteError> {
    let mut f = create_staged(path)?;
    f.write_all(bytes).map_err(|e| WriteError::io(path, e))?;
    f.finish()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch(tag: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("ambler-io-{tag}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        dir
    }

    fn names(dir: &Path) -> Vec<String> {
        let mut v: Vec<String> = std::fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into())
            .collect();
        v.sort();
        v
    }

    #[test]
    fn transaction_is_all_or_nothing() {
        let dir = scratch("tx");
        let (a, b) = (dir.join("a.csv"), dir.join("b.csv"));
        {
            let _t = Transaction::begin();
            write_atomic(&a, b"a").unwrap();
            let mut f = create_staged(&b).unwrap();
            f.write_all(b"b").unwrap();
            f.finish().unwrap();
            assert!(!a.exists() && !b.exists());
            // dropped without commit: nothing in place, nothing left over
        }
        assert!(names(&dir).is_empty(), "{:?}", names(&dir));
        let t = Transaction::begin();
        write_atomic(&a, b"a").unwrap();
        write_atomic(&b, b"b").unwrap();
        let ckpt = dir.join("a.csv.checkpoint");
        std::fs::write(&ckpt, b"c").unwrap();
        Transaction::remove_after_commit(&ckpt);
        assert!(!a.exists());
        t.commit().unwrap();
        assert_eq!(names(&dir), ["a.csv", "b.csv"]);
        // an unfinished staged file is removed when dropped
        drop(create_staged(&dir.join("c.csv")).unwrap());
        assert_eq!(names(&dir), ["a.csv", "b.csv"]);
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[cfg(unix)]
    #[test]
    fn mode_is_kept_and_symlinks_written_through() {
        use std::os::unix::fs::PermissionsExt;
        let dir = scratch("mode");
        let real = dir.join("real.csv");
        std::fs::write(&real, b"old").unwrap();
        std::fs::set_permissions(&real, std::fs::Permissions::from_mode(0o600)).unwrap();
        std::os::unix::fs::symlink("real.csv", dir.join("link.csv")).unwrap();
        write_atomic(&dir.join("link.csv"), b"new").unwrap();
        assert!(std::fs::symlink_metadata(dir.join("link.csv")).unwrap().file_type().is_symlink());
        assert_eq!(std::fs::read(&real).unwrap(), b"new");
        assert_eq!(std::fs::metadata(&real).unwrap().permissions().mode() & 0o777, 0o600);
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
