//! The `ambler` command under hostile input (issue 12): every model with every parameter at
//! extreme values, mutated and special walker files, hostile output targets, a full or
//! closed standard output. Each run has a time limit and a memory limit; the suite counts
//! runs, panics, hangs, aborts, non-finite outputs, partial files and overlong numbers, and
//! fails if any but the first is non-zero.
//!
//! `cargo test --release --test fuzz_cli` runs a bounded sample (`AMBLER_FUZZ_RUNS`, default
//! 160, picked by `AMBLER_FUZZ_SEED`); `AMBLER_FUZZ_RUNS=all` runs every case. Each case runs
//! in its own scratch folder under the target directory.

use ambler::walkers::{FILE_MODELS, MODELS, model_info};
use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::Mutex;
use std::time::{Duration, Instant};

/// Wall-clock limit of one run: every run must end with a message or an outcome well before.
const TIME_LIMIT: Duration = Duration::from_secs(30);
/// Address-space limit of one run (`setrlimit(RLIMIT_AS)`).
const MEMORY_LIMIT: u64 = 2 << 30;
/// A number in any output longer than this many digits counts as overlong.
const LONG_NUMBER: usize = 25;

const EXTREMES: &[&str] =
    &["0", "5e-324", "-0", "1e-300", "1e300", "inf", "nan", "-1", "-1e308", "1e308", "1e-12", "1e12"];

/// What a case does to standard output.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Stdout {
    Piped,
    Full,
    Closed,
}

#[derive(Clone, Debug)]
struct Case {
    args: Vec<String>,
    /// Files to create in the scratch folder first (name, contents); a name ending in `/`
    /// is a folder, `@fifo` a FIFO, `@link:TARGET` a symlink.
    setup: Vec<(String, String)>,
    /// Output files the run is asked to write (relative to the scratch folder).
    outputs: Vec<String>,
    stdout: Stdout,
}

impl Case {
    fn new(args: &[&str]) -> Case {
        Case {
            args: args.iter().map(|s| s.to_string()).collect(),
            setup: vec![],
            outputs: vec![],
            stdout: Stdout::Piped,
        }
    }
}

#[derive(Debug, Default)]
struct Tally {
    runs: usize,
    panics: usize,
    hangs: usize,
    aborts: usize,
    non_finite: usize,
    partial: usize,
    long_numbers: usize,
    problems: Vec<String>,
}

/// Every case, in a fixed order.
fn cases() -> Vec<Case> {
    let mut out = Vec::new();
    let models: Vec<&str> =
        MODELS.iter().map(|m| m.name).chain(FILE_MODELS.iter().map(|(n, _)| *n)).collect();
    for model in &models {
        let info = model_info(model).expect("a built-in model");
        for spec in info.specs {
            for v in EXTREMES {
                let set = format!("{}={v}", spec.name);
                out.push(Case::new(&["cycle", model, "--set", &set, "--json"]));
                let mut c = Case::new(&["simulate", model, "--steps", "3", "--set", &set, "--out", "s.csv"]);
                c.outputs = vec!["s.csv".into()];
                out.push(c);
            }
        }
        for extra in [
            &["--integrator", "euler", "--dt", "1e-9"][..],
            &["--integrator", "rk4", "--dt", "1e-300"],
            &["--dt", "-1"],
            &["--tol", "1e-300"],
            &["--max-steps", "10"],
        ] {
            let mut args = vec!["cycle", model];
            args.extend_from_slice(extra);
            out.push(Case::new(&args));
        }
        let mut c = Case::new(&[
            "simulate",
            model,
            "--steps",
            "2",
            "--out",
            "a.csv",
            "--samples",
            "b.csv",
            "--sample-dt",
            "1e-9",
        ]);
        c.outputs = vec!["a.csv".into(), "b.csv".into()];
        out.push(c);
    }
    out.extend(walker_file_cases());
    out.extend(output_cases());
    out.extend(vision_cases());
    out
}

/// The sample marker set of `ambler render` and `ambler track`.
const MARKERS: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/models/markers/guilan-kneed.toml");

/// `ambler render` with extreme options and hostile targets; `ambler track` with frames that
/// are not frames and with mutated marker sets.
fn vision_cases() -> Vec<Case> {
    let mut out = Vec::new();
    let render = |extra: &[&str]| {
        let mut args = vec!["render", "guilan-kneed", "--markers", MARKERS, "--steps", "1", "--fps", "15"];
        args.extend_from_slice(extra);
        Case::new(&args)
    };
    for flag in ["--fps", "--noise", "--blur", "--light", "--steps", "--jpeg", "--seed"] {
        for v in EXTREMES {
            let mut c = render(&["--out", "f.gif", flag, v]);
            c.outputs = vec!["f.gif".into()];
            out.push(c);
        }
    }
    for target in
        [".", "/", "sub/", "missing/x.gif", "missing/frames", "/dev/null", "/dev/full", "x.bmp", "loop.gif"]
    {
        let mut c = render(&["--out", target, "--truth", "t.csv"]);
        c.setup = vec![("sub/".into(), String::new()), ("loop.gif".into(), "@link:loop.gif".into())];
        c.outputs = vec!["t.csv".into()];
        out.push(c);
    }
    // the truth cannot be written: the frames are not written either
    let mut c = render(&["--out", "f.gif", "--truth", "missing/t.csv"]);
    c.outputs = vec!["f.gif".into()];
    out.push(c);
    let frames = |setup: Vec<(&str, &str)>, extra: &[&str]| {
        let mut args = vec!["track", "frames", "--markers", MARKERS, "--fps", "60", "--out", "t.csv"];
        args.extend_from_slice(extra);
        let mut c = Case::new(&args);
        c.setup = setup.into_iter().map(|(a, b)| (a.to_string(), b.to_string())).collect();
        c.outputs = vec!["t.csv".into()];
        c
    };
    out.push(frames(vec![], &[]));
    out.push(frames(vec![("frames/", "")], &[]));
    out.push(frames(vec![("frames/", ""), ("frames/frame_0.png", "not a png")], &[]));
    out.push(frames(vec![("frames", "@fifo")], &[]));
    out.push(frames(vec![("frames", "@link:/dev/zero")], &[]));
    out.push(frames(vec![("frames", "GIF89a")], &[]));
    out.push(frames(vec![("frames", "not a video")], &["--fill", "cubic"]));
    for v in EXTREMES {
        out.push(frames(vec![("frames/", "")], &["--fps", v]));
    }
    // mutated marker sets
    let text = std::fs::read_to_string(MARKERS).expect("the sample marker set");
    let lines: Vec<&str> = text.lines().filter(|l| !l.trim_start().starts_with('#')).collect();
    let mut rng = Rng(0x15);
    for _ in 0..40 {
        let mut l: Vec<String> = lines.iter().map(|s| s.to_string()).collect();
        let k = rng.below(l.len());
        match rng.below(4) {
            0 => {
                l.remove(k);
            }
            1 => {
                if let Some((key, _)) = l[k].clone().split_once('=') {
                    l[k] = format!("{key}= {}", EXTREMES[rng.below(EXTREMES.len())]);
                }
            }
            2 => {
                if let Some((key, _)) = l[k].clone().split_once('=') {
                    let v = EXTREMES[rng.below(EXTREMES.len())];
                    l[k] = format!("{key}= [{v}, {v}, {v}, {v}, {v}, {v}]");
                }
            }
            _ => l.truncate(k),
        }
        let mut c = Case::new(&["track", "frames", "--markers", "m.toml", "--fps", "60", "--out", "t.csv"]);
        c.setup = vec![("m.toml".into(), l.join("\n")), ("frames/".into(), String::new())];
        c.outputs = vec!["t.csv".into()];
        out.push(c);
    }
    out
}

/// A small deterministic generator (SplitMix64).
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
}

/// Mutations of the presets, and files that are not walker files at all.
fn walker_file_cases() -> Vec<Case> {
    let mut rng = Rng(0x12);
    let mut out = Vec::new();
    let file_case = |text: String| {
        let mut c = Case::new(&["cycle", "m.toml"]);
        c.setup = vec![("m.toml".into(), text)];
        c
    };
    for (_, text) in FILE_MODELS {
        let lines: Vec<&str> = text.lines().collect();
        for _ in 0..12 {
            let mut l: Vec<String> = lines.iter().map(|s| s.to_string()).collect();
            let k = rng.below(l.len());
            match rng.below(7) {
                0 => {
                    l.remove(k);
                }
                1 => l.insert(k, lines[k].to_string()),
                2 => {
                    let j = rng.below(l.len());
                    l.swap(k, j);
                }
                3 => {
                    // a number on the line replaced by an extreme value
                    let v = EXTREMES[rng.below(EXTREMES.len())];
                    let line = &l[k];
                    if let Some((key, _)) = line.split_once('=') {
                        l[k] = format!("{key}= \"{v}\"");
                    }
                }
                4 => l.truncate(k),
                5 => {
                    if let Some((key, _)) = l[k].clone().split_once('=') {
                        let n = 5_000 + rng.below(50_000);
                        l[k] = format!("{key}= \"{}1{}\"", "(".repeat(n), ")".repeat(n));
                    }
                }
                _ => {
                    if let Some((key, _)) = l[k].clone().split_once('=') {
                        l[k] = format!("{key}= \"{}1\"", "-".repeat(100_000));
                    }
                }
            }
            out.push(file_case(l.join("\n")));
        }
        // cut at a random byte (on a character boundary)
        let mut cut = rng.below(text.len());
        while !text.is_char_boundary(cut) {
            cut -= 1;
        }
        out.push(file_case(text[..cut].to_string()));
    }
    let many: String = (0..100_000)
        .map(|i| format!("[[parameter]]\nname = \"p{i}\"\nvalue = 1.0\nunit = \"1\"\ndescription = \"\"\n"))
        .collect();
    out.push(file_case(many));
    out.push(file_case(String::new()));
    out.push(file_case("\u{0}\u{1}binary".into()));
    for special in ["@fifo", "folder/"] {
        let mut c = Case::new(&["cycle", "m.toml"]);
        c.setup =
            vec![(if special == "folder/" { "m.toml/".into() } else { "m.toml".into() }, special.into())];
        out.push(c);
    }
    for dev in ["/dev/zero", "/dev/urandom", "/dev/null"] {
        let mut c = Case::new(&["cycle", "m.toml"]);
        c.setup = vec![("m.toml".into(), format!("@link:{dev}"))];
        out.push(c);
    }
    out
}

/// Hostile places to write: folders, missing folders, devices, links, several outputs one
/// of which fails, a full and a closed standard output.
fn output_cases() -> Vec<Case> {
    let mut out = Vec::new();
    for target in [".", "/", "sub", "sub/", "missing/x.csv", "/dev/null", "/dev/full", "loop.csv"] {
        let mut c = Case::new(&["simulate", "simplest", "--steps", "2", "--out", target]);
        c.setup = vec![("sub/".into(), String::new()), ("loop.csv".into(), "@link:loop.csv".into())];
        out.push(c);
        let mut c =
            Case::new(&["basin", "simplest", "--x", "theta:0.19:0.21", "--y", "theta_dot:-0.21:-0.19"]);
        c.args.extend(["--grid", "3x3", "--steps", "5", "--out", target].map(String::from));
        c.setup = vec![("sub/".into(), String::new())];
        out.push(c);
    }
    let mut c =
        Case::new(&["simulate", "simplest", "--steps", "2", "--out", "a.csv", "--samples", "missing/b.csv"]);
    c.outputs = vec!["a.csv".into()];
    out.push(c);
    let mut c = Case::new(&["simulate", "simplest", "--steps", "2", "--out", "link.csv"]);
    c.setup = vec![("real.csv".into(), "old".into()), ("link.csv".into(), "@link:real.csv".into())];
    c.outputs = vec!["link.csv".into()];
    out.push(c);
    for args in [&["cycle", "simplest"][..], &["models"], &["show", "torso"], &["cycle", "compass", "--json"]]
    {
        for stdout in [Stdout::Full, Stdout::Closed] {
            let mut c = Case::new(args);
            c.stdout = stdout;
            out.push(c);
        }
    }
    out
}

fn set_up(dir: &Path, setup: &[(String, String)]) {
    for (name, contents) in setup {
        let p = dir.join(name);
        if name.ends_with('/') {
            std::fs::create_dir_all(&p).unwrap();
        } else if contents == "@fifo" {
            let c = std::ffi::CString::new(p.as_os_str().as_encoded_bytes()).unwrap();
            // SAFETY: a valid NUL-terminated path.
            assert_eq!(unsafe { libc::mkfifo(c.as_ptr(), 0o600) }, 0);
        } else if let Some(target) = contents.strip_prefix("@link:") {
            std::os::unix::fs::symlink(target, &p).unwrap();
        } else {
            std::fs::write(&p, contents).unwrap();
        }
    }
}

/// Tokens that are a non-finite number.
fn has_non_finite(text: &str) -> bool {
    text.split(|c: char| !(c.is_ascii_alphanumeric() || c == '-' || c == '.'))
        .any(|t| matches!(t.trim_start_matches('-'), "inf" | "NaN" | "nan" | "Infinity" | "infinity"))
}

fn has_long_number(text: &str) -> bool {
    let mut run = 0;
    for c in text.chars() {
        run = if c.is_ascii_digit() { run + 1 } else { 0 };
        if run > LONG_NUMBER {
            return true;
        }
    }
    false
}

/// A JSON `null` anywhere (what a non-finite number becomes).
fn has_null(v: &serde_json::Value) -> bool {
    match v {
        serde_json::Value::Null => true,
        serde_json::Value::Array(a) => a.iter().any(has_null),
        serde_json::Value::Object(m) => m.values().any(has_null),
        _ => false,
    }
}

fn run_case(case: &Case, dir: &Path, tally: &Mutex<Tally>) {
    use std::os::unix::process::{CommandExt, ExitStatusExt};
    let _ = std::fs::remove_dir_all(dir);
    std::fs::create_dir_all(dir).unwrap();
    set_up(dir, &case.setup);
    let before: Vec<PathBuf> = case.outputs.iter().map(|o| dir.join(o)).filter(|p| p.exists()).collect();
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_ambler"));
    cmd.args(&case.args).current_dir(dir).stdin(Stdio::null()).stderr(Stdio::piped());
    match case.stdout {
        Stdout::Piped | Stdout::Closed => cmd.stdout(Stdio::piped()),
        Stdout::Full => cmd.stdout(std::fs::File::options().write(true).open("/dev/full").unwrap()),
    };
    let closed = case.stdout == Stdout::Closed;
    // SAFETY: only async-signal-safe calls between fork and exec.
    unsafe {
        cmd.pre_exec(move || {
            let lim = libc::rlimit { rlim_cur: MEMORY_LIMIT, rlim_max: MEMORY_LIMIT };
            libc::setrlimit(libc::RLIMIT_AS, &lim);
            if closed {
                libc::close(1);
            }
            Ok(())
        });
    }
    let started = Instant::now();
    let mut child = cmd.spawn().expect("spawn ambler");
    let mut out_pipe = child.stdout.take();
    let mut err_pipe = child.stderr.take();
    let reader = std::thread::spawn(move || {
        let mut s = Vec::new();
        if let Some(p) = out_pipe.as_mut() {
            let _ = p.read_to_end(&mut s);
        }
        s
    });
    let err_reader = std::thread::spawn(move || {
        let mut s = Vec::new();
        if let Some(p) = err_pipe.as_mut() {
            let _ = p.read_to_end(&mut s);
        }
        s
    });
    let status = loop {
        if let Some(s) = child.try_wait().unwrap() {
            break Some(s);
        }
        if started.elapsed() > TIME_LIMIT {
            let _ = child.kill();
            let _ = child.wait();
            break None;
        }
        std::thread::sleep(Duration::from_millis(5));
    };
    let stdout = String::from_utf8_lossy(&reader.join().unwrap()).into_owned();
    let stderr = String::from_utf8_lossy(&err_reader.join().unwrap()).into_owned();
    let mut t = tally.lock().unwrap();
    t.runs += 1;
    let what = format!(
        "ambler {}",
        case.args.iter().map(|a| a.chars().take(60).collect::<String>()).collect::<Vec<_>>().join(" ")
    );
    let problem = |t: &mut Tally, kind: &str| {
        t.problems.push(format!("{kind}: {what} ({case_stdout:?})\n{stderr}", case_stdout = case.stdout))
    };
    let Some(status) = status else {
        t.hangs += 1;
        problem(&mut t, "hang");
        return;
    };
    if status.code() == Some(101) || stderr.contains("panicked") {
        t.panics += 1;
        problem(&mut t, "panic");
    }
    if status.signal().is_some() && status.signal() != Some(libc::SIGPIPE) {
        t.aborts += 1;
        problem(&mut t, "abort");
    }
    if case.stdout != Stdout::Piped && status.success() {
        // the output was lost: that must be an error
        t.partial += 1;
        problem(&mut t, "lost output with exit 0");
    }
    if has_long_number(&stdout) || has_long_number(&stderr) {
        t.long_numbers += 1;
        problem(&mut t, "overlong number");
    }
    if status.success() {
        let json = case.args.iter().any(|a| a == "--json");
        let bad = if json {
            serde_json::from_str::<serde_json::Value>(&stdout).map_or(true, |v| has_null(&v))
        } else {
            has_non_finite(&stdout)
        };
        let files_bad = case
            .outputs
            .iter()
            .filter_map(|o| std::fs::read_to_string(dir.join(o)).ok())
            .any(|text| text.lines().skip(1).any(has_non_finite));
        if bad || files_bad {
            t.non_finite += 1;
            problem(&mut t, "non-finite output");
        }
    } else {
        // a failed run leaves none of its outputs (unless they were there before)
        let left = case.outputs.iter().map(|o| dir.join(o)).any(|p| p.exists() && !before.contains(&p));
        if left {
            t.partial += 1;
            problem(&mut t, "partial output of a failed run");
        }
    }
    let stray =
        std::fs::read_dir(dir).unwrap().flatten().any(|e| e.file_name().to_string_lossy().contains(".tmp"));
    if stray {
        t.partial += 1;
        problem(&mut t, "temporary file left");
    }
}

#[test]
fn issue_12_fuzz_the_command_line() {
    let all = cases();
    let count = std::env::var("AMBLER_FUZZ_RUNS").unwrap_or_else(|_| "160".into());
    let seed: u64 = std::env::var("AMBLER_FUZZ_SEED").ok().and_then(|s| s.parse().ok()).unwrap_or(12);
    let mut picked: Vec<Case> = if count == "all" {
        all.clone()
    } else {
        let n: usize = count.parse().expect("AMBLER_FUZZ_RUNS is a number or 'all'");
        // the hostile-output cases always, then a sample of the others
        let mut rng = Rng(seed);
        let mut rest: Vec<Case> =
            all.iter().filter(|c| c.args[0] == "cycle" || c.args[0] == "simulate").cloned().collect();
        let mut picked: Vec<Case> = output_cases();
        // the vision verbs: every hostile target, and a sample of the rest
        let vision = vision_cases();
        let sample = vision.len() / 4;
        picked.extend(vision.iter().filter(|c| c.args.iter().any(|a| a == "--truth")).cloned());
        let mut others: Vec<Case> =
            vision.into_iter().filter(|c| !c.args.iter().any(|a| a == "--truth")).collect();
        for _ in 0..sample {
            let k = rng.below(others.len());
            picked.push(others.swap_remove(k));
        }
        while picked.len() < n && !rest.is_empty() {
            let k = rng.below(rest.len());
            picked.push(rest.swap_remove(k));
        }
        picked
    };
    picked.dedup_by(|a, b| a.args == b.args && a.stdout == b.stdout && a.setup == b.setup);
    let root = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("fuzz_cli-{}", std::process::id()));
    let tally = Mutex::new(Tally::default());
    let next = Mutex::new(0usize);
    let workers = std::thread::available_parallelism().map_or(2, |n| n.get()).min(4);
    let started = Instant::now();
    std::thread::scope(|s| {
        for w in 0..workers {
            let (picked, tally, next, root) = (&picked, &tally, &next, &root);
            s.spawn(move || {
                loop {
                    let i = {
                        let mut n = next.lock().unwrap();
                        *n += 1;
                        *n - 1
                    };
                    let Some(case) = picked.get(i) else { break };
                    run_case(case, &root.join(format!("w{w}")), tally);
                }
            });
        }
    });
    let t = tally.into_inner().unwrap();
    eprintln!(
        "fuzz_cli: {} runs in {:.1} s ({} cases in all): panics {}, hangs {}, aborts {}, non-finite outputs {}, partial files {}, overlong numbers {}",
        t.runs,
        started.elapsed().as_secs_f64(),
        all.len(),
        t.panics,
        t.hangs,
        t.aborts,
        t.non_finite,
        t.partial,
        t.long_numbers
    );
    for p in t.problems.iter().take(20) {
        eprintln!("{p}");
    }
    assert_eq!(
        (t.panics, t.hangs, t.aborts, t.non_finite, t.partial, t.long_numbers),
        (0, 0, 0, 0, 0, 0),
        "{} problems",
        t.problems.len()
    );
    let _ = std::fs::remove_dir_all(&root);
}
