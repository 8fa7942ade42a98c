//! Temporary files of killed runs: `.NAME.tmpPID` or `.NAME.tmpPID-N` beside `NAME`, left
//! when a run was killed (kill -9) while writing. They are removed when the process `PID` no
//! longer exists; a live process's files are never touched.

use std::path::Path;

/// The name of the temporary file for `name` written by process `pid`, `n`-th in it.
pub(crate) fn temporary_name(name: &str, pid: u32, n: u64) -> String {
    format!(".{name}.tmp{pid}-{n}")
}

/// The process id in a temporary file name for `name`, if `file` is one.
fn temporary_pid(name: &str, file: &str) -> Option<u32> {
    let rest = file.strip_prefix('.')?.strip_prefix(name)?.strip_prefix(".tmp")?;
    let (pid, n) = rest.split_once('-').unwrap_or((rest, "0"));
    let digits = |s: &str| !s.is_empty() && s.bytes().all(|b| b.is_ascii_digit());
    (digits(pid) && digits(n)).then(|| pid.parse().ok()).flatten()
}

/// True when no process `pid` exists (`kill(pid, 0)` fails with ESRCH).
#[cfg(unix)]
fn process_is_gone(pid: u32) -> bool {
    let Ok(pid) = libc::pid_t::try_from(pid) else { return false };
    if pid <= 0 {
        return false;
    }
    // SAFETY: signal 0 only checks that the process exists; nothing is sent.
    let r = unsafe { libc::kill(pid, 0) };
    r == -1 && std::io::Error::last_os_error().raw_os_error() == Some(libc::ESRCH)
}

#[cfg(not(unix))]
fn process_is_gone(_pid: u32) -> bool {
    false
}

/// Remove the temporary files for `target` left by processes that no longer exist; returns
/// how many were removed. Errors (an unreadable folder) remove nothing.
pub fn remove_stale_temporaries(target: &Path) -> usize {
    let Some(name) = target.file_name().and_then(|n| n.to_str()) else { return 0 };
    let dir = super::target::parent_of(target);
    let Ok(entries) = std::fs::read_dir(&dir) else { return 0 };
    let mut removed = 0;
    for entry in entries.flatten() {
        let file = entry.file_name();
        let Some(file) = file.to_str() else { continue };
        let Some(pid) = temporary_pid(name, file) else { continue };
        let regular = entry.file_type().is_ok_and(|t| t.is_file());
        if regular
            && pid != std::process::id()
            && process_is_gone(pid)
            && std::fs::remove_file(entry.path()).is_ok()
        {
            removed += 1;
        }
    }
    removed
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_and_others_do_not_match() {
        assert_eq!(temporary_pid("a.csv", &temporary_name("a.csv", 123, 4)), Some(123));
        assert_eq!(temporary_pid("a.csv", ".a.csv.tmp77"), Some(77));
        for other in
            [".a.csv.tmp", ".a.csv.tmpx1", ".b.csv.tmp5", "a.csv.tmp5", ".a.csv.tmp5-", ".a.csv.tmp5-x"]
        {
            assert_eq!(temporary_pid("a.csv", other), None, "{other}");
        }
    }

    #[cfg(unix)]
    #[test]
    fn only_dead_processes_files_are_removed() {
        let dir = std::env::temp_dir().join(format!("ambler-io-stale-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        // a process that has exited and been reaped has no pid any more
        let mut child = std::process::Command::new("true").spawn().unwrap();
        let dead = child.id();
        child.wait().unwrap();
        let target = dir.join("out.csv");
        let stale = dir.join(temporary_name("out.csv", dead, 0));
        let live = dir.join(temporary_name("out.csv", 1, 0));
        let mine = dir.join(temporary_name("out.csv", std::process::id(), 9));
        let unrelated = dir.join(".other.csv.tmp1-0");
        for p in [&stale, &live, &mine, &unrelated] {
            std::fs::write(p, b"x").unwrap();
        }
        assert_eq!(remove_stale_temporaries(&target), 1);
        assert!(!stale.exists() && live.exists() && mine.exists() && unrelated.exists());
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
