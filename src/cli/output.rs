//! What a run writes: files whole or not at all (through [`ambler::io`]), standard output
//! checked for write errors, and numbers in a form that reads back exactly.

use anyhow::{Result, bail};
use std::io::Write;
use std::path::Path;
use std::sync::Mutex;

/// Write `contents` to `path` whole or not at all, in the run's transaction.
pub fn write_atomic(path: &Path, contents: &[u8]) -> Result<()> {
    Ok(ambler::io::write_atomic(path, contents)?)
}

/// Check before any work that every file target in `paths` can be written (a regular file
/// in an existing folder), so that a bad one fails the run before anything is computed.
pub fn check_targets<'a>(paths: impl IntoIterator<Item = Option<&'a Path>>) -> Result<()> {
    for p in paths.into_iter().flatten() {
        ambler::io::check_target(p)?;
    }
    Ok(())
}

/// The first error writing standard output (a full disk, a closed pipe); once set, nothing
/// more is written and the run ends with it.
static STDOUT_ERROR: Mutex<Option<String>> = Mutex::new(None);

/// Write one line to standard output, keeping the first error for [`finish_stdout`]
/// (`println!` would panic on a full disk).
pub fn print_line(args: std::fmt::Arguments) {
    let mut failed = STDOUT_ERROR.lock().unwrap_or_else(|p| p.into_inner());
    if failed.is_some() {
        return;
    }
    let mut out = std::io::stdout().lock();
    if let Err(e) = out.write_fmt(args).and_then(|()| out.write_all(b"\n")) {
        *failed = Some(e.to_string());
    }
}

/// Flush standard output and report the first write error, if any.
pub fn finish_stdout() -> Result<()> {
    let flushed = std::io::stdout().lock().flush();
    let failed = STDOUT_ERROR.lock().unwrap_or_else(|p| p.into_inner()).take();
    match (failed, flushed) {
        (Some(e), _) => bail!("cannot write to standard output: {e}"),
        (None, Err(e)) => bail!("cannot write to standard output: {e}"),
        (None, Ok(())) => Ok(()),
    }
}

/// Refuse to run with standard output closed (`ambler ... >&-`): the output would be lost.
/// Rust's runtime reopens a closed descriptor 1 on `/dev/null` before `main`, which then
/// looks like any `/dev/null` (a shell's `> /dev/null`, Python's `subprocess.DEVNULL`,
/// systemd's `StandardOutput=null`, all of which are meant and accepted). So the state of
/// descriptor 1 is read before the runtime starts, by `STDOUT_AT_START`.
pub fn require_stdout() -> Result<()> {
    if STDOUT_CLOSED_AT_START.load(std::sync::atomic::Ordering::Relaxed) {
        bail!(
            "standard output is closed, so the output would be lost; redirect it to a file or to /dev/null"
        );
    }
    Ok(())
}

/// Whether descriptor 1 was closed when the process started.
static STDOUT_CLOSED_AT_START: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);

/// Runs from the ELF `.init_array`, that is before Rust's runtime reopens closed standard
/// descriptors: `fcntl(1, F_GETFD)` fails with `EBADF` exactly when descriptor 1 is closed.
#[cfg(target_os = "linux")]
extern "C" fn record_stdout_at_start() {
    // SAFETY: F_GETFD only reads the descriptor's flags.
    let closed = unsafe { libc::fcntl(1, libc::F_GETFD) } == -1;
    STDOUT_CLOSED_AT_START.store(closed, std::sync::atomic::Ordering::Relaxed);
}

/// The constructor entry of `record_stdout_at_start`.
#[cfg(target_os = "linux")]
#[used]
#[unsafe(link_section = ".init_array")]
static STDOUT_AT_START: extern "C" fn() = record_stdout_at_start;

/// `println!` through [`print_line`]: write errors end the run with a message, not a panic.
macro_rules! outln {
    () => {
        $crate::cli::output::print_line(format_args!(""))
    };
    ($($arg:tt)*) => {
        $crate::cli::output::print_line(format_args!($($arg)*))
    };
}

/// A number for tables: fixed for moderate magnitudes, scientific otherwise.
pub fn num(v: f64) -> String {
    if !v.is_finite() {
        return ambler::io::shortest(v);
    }
    if v == 0.0 || (1e-4..1e5).contains(&v.abs()) { format!("{v:.10}") } else { format!("{v:.6e}") }
}

/// JSON text for a run's output with every `null` member left out: `serde_json` writes a
/// non-finite number as `null`, and a quantity without a value (no finite number, a check
/// that does not apply) is omitted rather than given as one. Nulls inside arrays keep their
/// place (there are none among the arrays Ambler writes, which hold finite numbers).
pub fn json_text<T: serde::Serialize + ?Sized>(value: &T) -> Result<String> {
    fn prune(v: &mut serde_json::Value) {
        match v {
            serde_json::Value::Object(m) => {
                m.retain(|_, x| !x.is_null());
                m.values_mut().for_each(prune);
            }
            serde_json::Value::Array(a) => a.iter_mut().for_each(prune),
            _ => {}
        }
    }
    let mut v = serde_json::to_value(value)?;
    prune(&mut v);
    Ok(serde_json::to_string_pretty(&v)?)
}
