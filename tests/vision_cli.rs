//! `ambler render` and `ambler track` from the outside: frames in as a folder, a GIF and a
//! video (ffmpeg), the CSV, the comparison with the model, and bad input (issue 15, items 1,
//! 6 and 7): a clear message, a non-zero exit, nothing written.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

const MARKERS: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/models/markers/guilan-kneed.toml");

fn ambler(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_ambler")).args(args).output().expect("runs")
}

fn text(o: &Output) -> (String, String) {
    (String::from_utf8_lossy(&o.stdout).into_owned(), String::from_utf8_lossy(&o.stderr).into_owned())
}

fn scratch(name: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("vision-{name}"));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).expect("scratch folder");
    d
}

/// Steps of the kneed walker as PNG frames.
fn frames(dir: &Path, steps: &str) -> PathBuf {
    let out = dir.join("walk");
    let o = ambler(&[
        "render",
        "guilan-kneed",
        "--markers",
        MARKERS,
        "--out",
        out.to_str().unwrap(),
        "--steps",
        steps,
        "--noise",
        "2",
    ]);
    let (so, se) = text(&o);
    assert!(o.status.success(), "{so}{se}");
    assert!(so.contains("frames 640x480 at 60 fps"), "{so}");
    out
}

fn fails_with(args: &[&str], needle: &str) {
    let o = ambler(args);
    let (so, se) = text(&o);
    assert!(!o.status.success(), "should fail: {args:?}\n{so}");
    assert!(se.contains(needle), "expected '{needle}' in:\n{se}");
    assert!(!se.contains("panicked"), "{se}");
}

#[test]
fn render_then_track_a_folder_writes_the_csv_and_compares_with_the_model() {
    let dir = scratch("folder");
    let walk = frames(&dir, "3");
    let n = std::fs::read_dir(&walk).unwrap().count();
    assert!(n > 40, "{n} frames");
    let csv = dir.join("track.csv");
    let plots = dir.join("plots");
    let o = ambler(&[
        "track",
        walk.to_str().unwrap(),
        "--markers",
        MARKERS,
        "--fps",
        "60",
        "--out",
        csv.to_str().unwrap(),
        "--plot",
        plots.to_str().unwrap(),
        "--compare",
        "guilan-kneed",
    ]);
    let (so, se) = text(&o);
    assert!(o.status.success(), "{so}{se}");
    assert!(so.contains("against guilan-kneed: model time = camera time +"), "{so}");
    assert!(so.contains("Table 3"), "{so}");
    let body = std::fs::read_to_string(&csv).unwrap();
    let mut lines = body.lines();
    let head = lines.next().unwrap();
    for col in [
        "time_s",
        "hip_x_px",
        "hip_y_m",
        "far_knee_flag",
        "near_thigh_rad",
        "near_thigh_rate_rad_s",
        "near_thigh_acc_rad_s2",
    ] {
        assert!(head.split(',').any(|c| c == col), "{col} missing from {head}");
    }
    assert_eq!(lines.count(), n);
    // the model against the camera that filmed it: the RMS differences are small
    let rms: Vec<f64> = so
        .lines()
        .filter(|l| l.contains(" rad (") && l.contains("deg)"))
        .map(|l| l.split_whitespace().nth(1).unwrap().parse().unwrap())
        .collect();
    assert_eq!(rms.len(), 4, "{so}");
    assert!(rms.iter().all(|r| *r < 0.01), "{rms:?}");
    for f in ["tracks.png", "angles.svg", "rates.png", "compare.svg"] {
        assert!(plots.join(f).is_file(), "{f} not drawn");
    }
}

#[test]
fn a_gif_and_a_video_give_their_own_frame_rate() {
    let dir = scratch("gif");
    let gif = dir.join("walk.gif");
    let o = ambler(&[
        "render",
        "guilan-kneed",
        "--markers",
        MARKERS,
        "--out",
        gif.to_str().unwrap(),
        "--steps",
        "1",
        "--fps",
        "50",
    ]);
    assert!(o.status.success(), "{:?}", text(&o));
    let o = ambler(&["track", gif.to_str().unwrap(), "--markers", MARKERS]);
    let (so, se) = text(&o);
    assert!(o.status.success(), "{so}{se}");
    assert!(so.contains("at 50 fps (the file's rate)"), "{so}");
    if !ambler::vision::ffmpeg::available() {
        // CI installs ffmpeg (.ci/run); without it the message says how
        fails_with(&["track", dir.join("none.mp4").to_str().unwrap(), "--markers", MARKERS], "no such file");
        let mp4 = dir.join("walk.mp4");
        std::fs::write(&mp4, b"not a video").unwrap();
        fails_with(&["track", mp4.to_str().unwrap(), "--markers", MARKERS], "apt-get install ffmpeg");
        return;
    }
    let mp4 = dir.join("walk.mp4");
    let truth = dir.join("truth.csv");
    let o = ambler(&[
        "render",
        "guilan-kneed",
        "--markers",
        MARKERS,
        "--out",
        mp4.to_str().unwrap(),
        "--truth",
        truth.to_str().unwrap(),
        "--steps",
        "1",
        "--fps",
        "30",
    ]);
    assert!(o.status.success(), "{:?}", text(&o));
    let csv = dir.join("mp4.csv");
    let o = ambler(&[
        "track",
        mp4.to_str().unwrap(),
        "--markers",
        MARKERS,
        "--out",
        csv.to_str().unwrap(),
        "--compare",
        "guilan-kneed",
    ]);
    let (so, se) = text(&o);
    assert!(o.status.success(), "{so}{se}");
    assert!(so.contains("at 30 fps (the file's rate)"), "{so}");
    // the decoded video holds the rendered markers: every marker found where it was drawn
    let (truth, tracked) = (columns(&truth), columns(&csv));
    assert_eq!(truth["frame"].len(), tracked["frame"].len(), "frames in and out");
    for m in ["hip", "near_knee", "near_ankle", "far_knee", "far_ankle"] {
        let mut errors = Vec::new();
        for (i, flag) in tracked[&format!("{m}_flag")].iter().enumerate() {
            if flag == "found" {
                let d = |c: &str| {
                    let key = format!("{m}_{c}_px");
                    tracked[&key][i].parse::<f64>().unwrap() - truth[&key][i].parse::<f64>().unwrap()
                };
                errors.push(d("x").hypot(d("y")));
            }
        }
        let rms = (errors.iter().map(|e| e * e).sum::<f64>() / errors.len() as f64).sqrt();
        println!("{m}: found in {} frames, RMS distance from the drawn centre {rms:.3} px", errors.len());
        assert!(errors.len() * 4 >= truth["frame"].len() * 3, "{m}: found in only {} frames", errors.len());
        assert!(rms < 0.3, "{m}: RMS {rms} px from the drawn centres");
    }
}

/// A CSV file's columns by name.
fn columns(path: &Path) -> std::collections::HashMap<String, Vec<String>> {
    let body = std::fs::read_to_string(path).unwrap();
    let mut lines = body.lines();
    let head: Vec<String> = lines.next().unwrap().split(',').map(String::from).collect();
    let mut cols: std::collections::HashMap<String, Vec<String>> =
        head.iter().map(|h| (h.clone(), Vec::new())).collect();
    for l in lines {
        for (h, v) in head.iter().zip(l.split(',')) {
            cols.get_mut(h).unwrap().push(v.to_string());
        }
    }
    cols
}

#[test]
fn bad_input_is_a_clear_error_and_writes_nothing() {
    let dir = scratch("bad");
    let walk = frames(&dir, "1");
    let csv = dir.join("out.csv");
    let out = csv.to_str().unwrap();
    fails_with(
        &["track", dir.join("missing").to_str().unwrap(), "--markers", MARKERS, "--fps", "60", "--out", out],
        "no such file or folder",
    );
    fails_with(&["track", walk.to_str().unwrap(), "--markers", MARKERS, "--out", out], "give --fps");
    fails_with(
        &["track", walk.to_str().unwrap(), "--markers", MARKERS, "--fps=-3", "--out", out],
        "--fps -3 is outside",
    );
    // an empty folder
    let empty = dir.join("empty");
    std::fs::create_dir(&empty).unwrap();
    fails_with(&["track", empty.to_str().unwrap(), "--markers", MARKERS, "--fps", "60"], "holds no .png");
    // mixed frame sizes and an unreadable frame
    let mixed = dir.join("mixed");
    std::fs::create_dir(&mixed).unwrap();
    for f in ["frame_00000.png", "frame_00001.png"] {
        std::fs::copy(walk.join(f), mixed.join(f)).unwrap();
    }
    let small = ambler::vision::RgbImage::filled(320, 240, [0, 0, 0]);
    std::fs::write(mixed.join("frame_00002.png"), ambler::vision::encode::png_bytes(&small).unwrap())
        .unwrap();
    fails_with(
        &["track", mixed.to_str().unwrap(), "--markers", MARKERS, "--fps", "60", "--out", out],
        "frame 2 is 320x240 but the first frame is 640x480",
    );
    std::fs::write(mixed.join("frame_00002.png"), b"not a png").unwrap();
    fails_with(
        &["track", mixed.to_str().unwrap(), "--markers", MARKERS, "--fps", "60", "--out", out],
        "frame_00002.png: cannot decode frame",
    );
    // a colour box that finds nothing, an angle naming an unknown marker, a box out of range
    let set = std::fs::read_to_string(MARKERS).unwrap();
    let write_set = |name: &str, body: String| {
        let p = dir.join(name);
        std::fs::write(&p, body).unwrap();
        p
    };
    let nothing = write_set("nothing.toml", set.replacen("hsv = [285, 335,", "hsv = [90, 100,", 1));
    fails_with(
        &[
            "track",
            walk.to_str().unwrap(),
            "--markers",
            nothing.to_str().unwrap(),
            "--fps",
            "60",
            "--out",
            out,
        ],
        "marker 'hip': its colour box finds nothing in any of the",
    );
    let unknown = write_set("unknown.toml", set.replacen("from = \"near_knee\"", "from = \"near_toe\"", 1));
    fails_with(
        &["track", walk.to_str().unwrap(), "--markers", unknown.to_str().unwrap(), "--fps", "60"],
        "angle 'near_thigh' names the unknown marker 'near_toe'",
    );
    let range = write_set("range.toml", set.replacen("rgb = [150, 255,", "rgb = [150, 256,", 1));
    fails_with(
        &["track", walk.to_str().unwrap(), "--markers", range.to_str().unwrap(), "--fps", "60"],
        "marker 'hip': rgb r_max = 256 is outside its valid range [0, 255]",
    );
    fails_with(
        &["track", walk.to_str().unwrap(), "--markers", MARKERS, "--fps", "60", "--compare", "nosuchwalker"],
        "unknown model",
    );
    fails_with(
        &["render", "guilan-kneed", "--markers", MARKERS, "--out", dir.join("x.bmp").to_str().unwrap()],
        "is not a frame format",
    );
    fails_with(
        &[
            "render",
            "guilan-kneed",
            "--markers",
            MARKERS,
            "--out",
            dir.join("f").to_str().unwrap(),
            "--blur",
            "2",
        ],
        "blur = 2 (valid [0, 1])",
    );
    assert!(!csv.exists(), "a failed run wrote {out}");
    assert!(!dir.join("f").exists());
}
