//! Video files through the `ffmpeg` program (Debian's `ffmpeg` package): `ffprobe` for the
//! size and rate, `ffmpeg` decoding to raw RGB frames on its standard output, and encoding raw
//! RGB frames from its standard input. No library is linked.

use super::error::{Result, VisionError};
use super::image::RgbImage;
use std::io::{Read, Write};
use std::path::{Path, PathBuf};
use std::process::{Child, ChildStdout, Command, Stdio};

fn missing(path: &Path) -> VisionError {
    VisionError::FfmpegMissing {
        path: path.into(),
        ext: path.extension().and_then(|e| e.to_str()).unwrap_or("").to_string(),
    }
}

/// Start `program` with `args`; a program that is not installed is [`VisionError::FfmpegMissing`].
fn spawn(program: &str, args: &[&str], path: &Path, stdin: Stdio) -> Result<Child> {
    Command::new(program)
        .args(args)
        .stdin(stdin)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .map_err(|e| match e.kind() {
            std::io::ErrorKind::NotFound => missing(path),
            _ => VisionError::Ffmpeg { path: path.into(), reason: format!("cannot start {program}: {e}") },
        })
}

/// Whether the `ffmpeg` and `ffprobe` programs can be run.
pub fn available() -> bool {
    ["ffmpeg", "ffprobe"].iter().all(|p| {
        Command::new(p)
            .arg("-version")
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .status()
            .is_ok_and(|s| s.success())
    })
}

/// Width, height and frame rate of the first video stream.
fn probe(path: &Path) -> Result<(u32, u32, Option<f64>)> {
    let p = path.to_string_lossy();
    let args = [
        "-v",
        "error",
        "-select_streams",
        "v:0",
        "-show_entries",
        "stream=width,height,r_frame_rate",
        "-of",
        "csv=p=0",
        &p,
    ];
    let out = spawn("ffprobe", &args, path, Stdio::null())?
        .wait_with_output()
        .map_err(|e| VisionError::Ffmpeg { path: path.into(), reason: e.to_string() })?;
    let text = String::from_utf8_lossy(&out.stdout);
    let bad = || VisionError::Ffmpeg {
        path: path.into(),
        reason: format!(
            "not a video ffprobe can read{}",
            String::from_utf8_lossy(&out.stderr).lines().next().map(|l| format!(": {l}")).unwrap_or_default()
        ),
    };
    if !out.status.success() {
        return Err(bad());
    }
    let line = text.lines().next().ok_or_else(bad)?;
    let f: Vec<&str> = line.trim().split(',').collect();
    if f.len() < 3 {
        return Err(bad());
    }
    let w: u32 = f[0].parse().map_err(|_| bad())?;
    let h: u32 = f[1].parse().map_err(|_| bad())?;
    let fps = match f[2].split_once('/') {
        Some((n, d)) => match (n.parse::<f64>(), d.parse::<f64>()) {
            (Ok(n), Ok(d)) if d > 0.0 && n > 0.0 => Some(n / d),
            _ => None,
        },
        None => f[2].parse().ok().filter(|v: &f64| *v > 0.0),
    };
    Ok((w, h, fps))
}

/// Frames of a video, decoded by `ffmpeg` one at a time.
pub struct VideoReader {
    path: PathBuf,
    child: Child,
    stdout: ChildStdout,
    width: u32,
    height: u32,
    pub fps: Option<f64>,
}

impl VideoReader {
    pub fn open(path: &Path) -> Result<VideoReader> {
        let (width, height, fps) = probe(path)?;
        let p = path.to_string_lossy();
        let args = ["-v", "error", "-nostdin", "-i", &p, "-f", "rawvideo", "-pix_fmt", "rgb24", "-"];
        let mut child = spawn("ffmpeg", &args, path, Stdio::null())?;
        let stdout = child.stdout.take().expect("stdout is piped");
        Ok(VideoReader { path: path.into(), child, stdout, width, height, fps })
    }

    /// The next frame, or `None` at the end of the stream.
    pub fn next_frame(&mut self) -> Result<Option<RgbImage>> {
        let mut data = vec![0u8; 3 * self.width as usize * self.height as usize];
        let mut got = 0;
        while got < data.len() {
            match self.stdout.read(&mut data[got..]) {
                Ok(0) => break,
                Ok(n) => got += n,
                Err(e) => return Err(VisionError::Ffmpeg { path: self.path.clone(), reason: e.to_string() }),
            }
        }
        if got == 0 {
            let status = self
                .child
                .wait()
                .map_err(|e| VisionError::Ffmpeg { path: self.path.clone(), reason: e.to_string() })?;
            if !status.success() {
                let mut err = String::new();
                if let Some(mut s) = self.child.stderr.take() {
                    let _ = s.read_to_string(&mut err);
                }
                return Err(VisionError::Ffmpeg { path: self.path.clone(), reason: err.trim().to_string() });
            }
            return Ok(None);
        }
        if got < data.len() {
            return Err(VisionError::Ffmpeg {
                path: self.path.clone(),
                reason: "the stream ended inside a frame".into(),
            });
        }
        Ok(Some(RgbImage { width: self.width, height: self.height, data }))
    }
}

impl Drop for VideoReader {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

/// Encode `frames` at `fps` into the video file `path` (H.264 in the container its extension
/// names, near-lossless: CRF 12, 4:4:4 chroma so that colours at marker edges survive).
pub fn write_video(path: &Path, frames: &[RgbImage], fps: f64) -> Result<()> {
    let Some(first) = frames.first() else {
        return Err(VisionError::Invalid {
            what: path.display().to_string(),
            reason: "no frames to write".into(),
        });
    };
    let size = format!("{}x{}", first.width, first.height);
    let rate = format!("{fps}");
    let p = path.to_string_lossy();
    let args = [
        "-v", "error", "-y", "-f", "rawvideo", "-pix_fmt", "rgb24", "-s", &size, "-r", &rate, "-i", "-",
        "-c:v", "libx264", "-preset", "veryfast", "-crf", "12", "-pix_fmt", "yuv444p", &p,
    ];
    let mut child = spawn("ffmpeg", &args, path, Stdio::piped())?;
    let mut stdin = child.stdin.take().expect("stdin is piped");
    let fail = |reason: String| VisionError::Ffmpeg { path: path.into(), reason };
    let mut write_err = None;
    for f in frames {
        if let Err(e) = stdin.write_all(&f.data) {
            write_err = Some(e.to_string());
            break;
        }
    }
    drop(stdin);
    let out = child.wait_with_output().map_err(|e| fail(e.to_string()))?;
    if !out.status.success() || write_err.is_some() {
        let msg = String::from_utf8_lossy(&out.stderr).trim().to_string();
        return Err(fail(if msg.is_empty() { write_err.unwrap_or_default() } else { msg }));
    }
    Ok(())
}
