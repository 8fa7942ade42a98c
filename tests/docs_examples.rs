//! Every `$ ambler ...` example in README.md and docs/*.md is run and its output compared with
//! the documented one (numbers to 1e-9 relative or the last printed digit; a line `...` stands
//! for any number of lines, `[..]` in a line for any text).
//!
//! Each block runs in its own scratch folder holding `out/` (for the files examples write) and
//! links to the repository's `models/` and `docs/`, so no example writes into the repository.
//! A command whose trailing comment starts with `not run` is skipped.
//!
//! After a deliberate change of output:
//!
//! ```sh
//! AMBLER_BLESS=1 cargo test --release --test docs_examples   # rewrites the documented output
//! git diff README.md docs/                                     # review it
//! ```

#[path = "docs_examples/markdown.rs"]
mod markdown;
#[path = "docs_examples/matching.rs"]
mod matching;

use markdown::Example;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::Instant;

fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn documented_files() -> Vec<PathBuf> {
    let mut files = vec![repo().join("README.md")];
    let mut docs: Vec<PathBuf> = std::fs::read_dir(repo().join("docs"))
        .expect("docs/ exists")
        .map(|e| e.expect("readable docs/").path())
        .filter(|p| p.extension().is_some_and(|x| x == "md"))
        .collect();
    docs.sort();
    files.extend(docs);
    files
}

/// A fresh folder for one example: `out/`, and links to `models/` and `docs/`.
fn scratch(ex: &Example) -> PathBuf {
    let name = ex.file.file_stem().unwrap().to_string_lossy().into_owned();
    let dir = std::env::temp_dir()
        .join(format!("ambler-docs-examples-{}", std::process::id()))
        .join(format!("{name}-{}", ex.line()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(dir.join("out")).expect("scratch folder");
    for shared in ["models", "docs", "data"] {
        link(&repo().join(shared), &dir.join(shared));
    }
    dir
}

#[cfg(unix)]
fn link(from: &Path, to: &Path) {
    std::os::unix::fs::symlink(from, to).expect("link into the scratch folder");
}

#[cfg(not(unix))]
fn link(from: &Path, to: &Path) {
    copy_tree(from, to);
}

#[cfg(not(unix))]
fn copy_tree(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for e in std::fs::read_dir(from).unwrap() {
        let p = e.unwrap().path();
        let target = to.join(p.file_name().unwrap());
        if p.is_dir() { copy_tree(&p, &target) } else { std::fs::copy(&p, &target).map(|_| ()).unwrap() }
    }
}

struct Run {
    lines: Vec<String>,
    success: bool,
    seconds: f64,
}

/// Runs the example with stdout and stderr into one file, as a terminal would show them.
fn run(ex: &Example, dir: &Path) -> Run {
    let log = dir.join(".output");
    let file = std::fs::File::create(&log).expect("output file");
    let started = Instant::now();
    let status = Command::new(env!("CARGO_BIN_EXE_ambler"))
        .args(&ex.args)
        .current_dir(dir)
        .stdin(Stdio::null())
        .stdout(file.try_clone().expect("output file"))
        .stderr(file)
        .status()
        .expect("the ambler binary runs");
    let seconds = started.elapsed().as_secs_f64();
    let text = std::fs::read_to_string(&log).expect("output is UTF-8");
    let mut lines: Vec<String> = text.lines().map(|l| l.trim_end().to_string()).collect();
    while lines.last().is_some_and(|l| l.is_empty()) {
        lines.pop();
    }
    Run { lines, success: status.success(), seconds }
}

/// An example documents an error exactly when its output has a line starting `error:`.
fn documents_an_error(expected: &[String]) -> bool {
    expected.iter().any(|l| l.starts_with("error:"))
}

/// Rewrites the documented output of the examples that failed, in place.
fn bless_file(file: &Path, updates: &[(usize, usize, Vec<String>)]) {
    let text = std::fs::read_to_string(file).unwrap();
    let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
    let mut updates = updates.to_vec();
    updates.sort_by_key(|u| std::cmp::Reverse(u.0));
    for (start, end, new) in updates {
        lines.splice(start..end, new);
    }
    let mut out = lines.join("\n");
    out.push('\n');
    std::fs::write(file, out).unwrap();
}

#[test]
fn documented_examples_print_what_the_docs_show() {
    let bless = std::env::var_os("AMBLER_BLESS").is_some_and(|v| v == "1");
    let mut failures = Vec::new();
    let mut slow = Vec::new();
    let (mut ran, mut skipped) = (0, 0);
    for file in documented_files() {
        let rel = file.strip_prefix(repo()).unwrap().to_path_buf();
        let text = std::fs::read_to_string(&file).unwrap();
        let examples = markdown::examples(&rel, &text).unwrap_or_else(|e| panic!("{e}"));
        let mut updates = Vec::new();
        for ex in examples {
            if !ex.run {
                skipped += 1;
                continue;
            }
            ran += 1;
            let dir = scratch(&ex);
            let got = run(&ex, &dir);
            let _ = std::fs::remove_dir_all(&dir);
            if got.seconds > 5.0 {
                slow.push(format!(
                    "{}:{} took {:.1} s: {}",
                    rel.display(),
                    ex.line(),
                    got.seconds,
                    ex.command
                ));
            }
            let wants_error = documents_an_error(&ex.expected);
            let status_ok = got.success != wants_error;
            if matching::block_matches(&ex.expected, &got.lines) && status_ok {
                continue;
            }
            if bless && status_ok {
                updates.push((
                    ex.command_line + 1,
                    ex.output_end(),
                    matching::bless(&ex.expected, &got.lines),
                ));
                continue;
            }
            let status = if status_ok {
                String::new()
            } else if wants_error {
                "  (the docs show an error, but the command succeeded)\n".to_string()
            } else {
                "  (the command failed, but the docs show no error)\n".to_string()
            };
            failures.push(format!(
                "{}:{}: $ {}\n{status}{}",
                rel.display(),
                ex.line(),
                ex.command,
                matching::diff(&ex.expected, &got.lines, ex.line() + 1)
            ));
        }
        if !updates.is_empty() {
            eprintln!("blessed {} examples in {}", updates.len(), rel.display());
            bless_file(&file, &updates);
        }
    }
    eprintln!("{ran} documented examples run, {skipped} marked `not run`");
    for s in &slow {
        eprintln!("slow example (keep them to a few seconds): {s}");
    }
    assert!(
        failures.is_empty(),
        "{} documented examples do not print what the docs show (AMBLER_BLESS=1 rewrites them):\n\n{}",
        failures.len(),
        failures.join("\n")
    );
}
