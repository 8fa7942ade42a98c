//! Frames in: a folder of PNG or JPEG frames (in natural name order: `f2` before `f10`), an
//! animated GIF, or a video file read through the `ffmpeg` program as raw RGB frames over a
//! pipe. Frames are decoded and handed to the caller's function in parallel (rayon), so only
//! what the caller keeps of each frame stays in memory.

use super::error::{Result, VisionError};
use super::ffmpeg;
use super::image::RgbImage;
use rayon::prelude::*;
use std::path::{Path, PathBuf};

/// Frames decoded at a time from a GIF or a video.
const BATCH: usize = 64;

/// Where the frames come from.
#[derive(Clone, Debug)]
pub enum FrameSource {
    Folder { dir: PathBuf, files: Vec<PathBuf> },
    Gif(PathBuf),
    Video(PathBuf),
}

/// What the frames were.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FrameInfo {
    pub count: usize,
    pub width: u32,
    pub height: u32,
    /// Frame rate given by the file (a GIF's frame delay, a video's stream rate).
    pub fps: Option<f64>,
}

fn is_frame_file(p: &Path) -> bool {
    matches!(
        p.extension().and_then(|e| e.to_str()).map(str::to_ascii_lowercase).as_deref(),
        Some("png" | "jpg" | "jpeg")
    )
}

/// Natural order key: digit runs compare as numbers.
fn natural_key(s: &str) -> Vec<(u8, u128, String)> {
    let mut key = Vec::new();
    let mut chars = s.chars().peekable();
    while let Some(&c) = chars.peek() {
        let mut run = String::new();
        let digit = c.is_ascii_digit();
        while let Some(&d) = chars.peek() {
            if d.is_ascii_digit() != digit {
                break;
            }
            run.push(d);
            chars.next();
        }
        key.push(if digit { (0, run.parse().unwrap_or(u128::MAX), run) } else { (1, 0, run) });
    }
    key
}

impl FrameSource {
    /// A folder of frames, a `.gif`, or any other file as a video for ffmpeg.
    pub fn open(path: &Path) -> Result<FrameSource> {
        if !path.exists() {
            return Err(VisionError::NotFound { path: path.into() });
        }
        if path.is_dir() {
            let entries = std::fs::read_dir(path)
                .map_err(|e| VisionError::Read { path: path.into(), reason: e.to_string() })?;
            let mut files: Vec<PathBuf> = entries
                .filter_map(|e| e.ok().map(|e| e.path()))
                .filter(|p| p.is_file() && is_frame_file(p))
                .collect();
            if files.is_empty() {
                return Err(VisionError::NoFrames { path: path.into() });
            }
            files.sort_by_cached_key(|p| natural_key(&p.file_name().unwrap_or_default().to_string_lossy()));
            return Ok(FrameSource::Folder { dir: path.into(), files });
        }
        let ext = path.extension().and_then(|e| e.to_str()).map(str::to_ascii_lowercase).unwrap_or_default();
        match ext.as_str() {
            "gif" => Ok(FrameSource::Gif(path.into())),
            "png" | "jpg" | "jpeg" => Err(VisionError::Invalid {
                what: path.display().to_string(),
                reason: "a single picture: give the folder that holds the frames".into(),
            }),
            _ => Ok(FrameSource::Video(path.into())),
        }
    }

    pub fn path(&self) -> &Path {
        match self {
            FrameSource::Folder { dir, .. } => dir,
            FrameSource::Gif(p) | FrameSource::Video(p) => p,
        }
    }

    /// Apply `f(index, frame)` to every frame, in parallel, and return the results in frame
    /// order. Every frame must have the first frame's size.
    pub fn map<T: Send>(&self, f: impl Fn(usize, &RgbImage) -> T + Sync) -> Result<(Vec<T>, FrameInfo)> {
        match self {
            FrameSource::Folder { dir, files } => {
                let first = read_frame(&files[0])?;
                let (w, h) = (first.width, first.height);
                let out: Result<Vec<T>> = files
                    .par_iter()
                    .enumerate()
                    .map(|(i, p)| {
                        let img = if i == 0 { first.clone() } else { read_frame(p)? };
                        check_size(dir, i, &img, w, h)?;
                        Ok(f(i, &img))
                    })
                    .collect();
                let out = out?;
                Ok((
                    out.into_iter().collect(),
                    FrameInfo { count: files.len(), width: w, height: h, fps: None },
                ))
            }
            FrameSource::Gif(path) => {
                let mut gif = GifFrames::open(path)?;
                let fps = gif.fps;
                batched(path, || gif.next_frame(), &f, fps)
            }
            FrameSource::Video(path) => {
                let mut video = ffmpeg::VideoReader::open(path)?;
                let fps = video.fps;
                batched(path, || video.next_frame(), &f, fps)
            }
        }
    }

    /// The first frame.
    pub fn first(&self) -> Result<RgbImage> {
        match self {
            FrameSource::Folder { files, .. } => read_frame(&files[0]),
            FrameSource::Gif(path) => GifFrames::open(path)?
                .next_frame()?
                .ok_or_else(|| VisionError::NoFrames { path: path.clone() }),
            FrameSource::Video(path) => ffmpeg::VideoReader::open(path)?
                .next_frame()?
                .ok_or_else(|| VisionError::NoFrames { path: path.clone() }),
        }
    }
}

fn check_size(path: &Path, i: usize, img: &RgbImage, w: u32, h: u32) -> Result<()> {
    if img.width != w || img.height != h {
        return Err(VisionError::MixedSizes {
            path: path.into(),
            frame: i,
            expected_w: w,
            expected_h: h,
            found_w: img.width,
            found_h: img.height,
        });
    }
    Ok(())
}

/// Pull frames in batches from a sequential decoder and map each batch in parallel.
fn batched<T: Send>(
    path: &Path,
    mut next: impl FnMut() -> Result<Option<RgbImage>>,
    f: &(impl Fn(usize, &RgbImage) -> T + Sync),
    fps: Option<f64>,
) -> Result<(Vec<T>, FrameInfo)> {
    let mut out = Vec::new();
    let mut size = None;
    loop {
        let mut batch = Vec::with_capacity(BATCH);
        while batch.len() < BATCH {
            match next()? {
                Some(img) => {
                    let (w, h) = *size.get_or_insert((img.width, img.height));
                    check_size(path, out.len() + batch.len(), &img, w, h)?;
                    batch.push(img);
                }
                None => break,
            }
        }
        if batch.is_empty() {
            break;
        }
        let base = out.len();
        let done = batch.len() < BATCH;
        out.par_extend(batch.par_iter().enumerate().map(|(k, img)| f(base + k, img)).collect::<Vec<_>>());
        if done {
            break;
        }
    }
    let Some((width, height)) = size else {
        return Err(VisionError::NoFrames { path: path.into() });
    };
    let count = out.len();
    Ok((out, FrameInfo { count, width, height, fps }))
}

/// Decode one PNG or JPEG frame.
pub fn read_frame(path: &Path) -> Result<RgbImage> {
    let bytes =
        std::fs::read(path).map_err(|e| VisionError::Read { path: path.into(), reason: e.to_string() })?;
    let ext = path.extension().and_then(|e| e.to_str()).map(str::to_ascii_lowercase).unwrap_or_default();
    let decoded = if ext == "png" { decode_png(&bytes) } else { decode_jpeg(&bytes) };
    decoded.map_err(|reason| VisionError::Decode { path: path.into(), reason })
}

/// PNG bytes to RGB (palette, grey and 16-bit frames converted; alpha dropped).
pub fn decode_png(bytes: &[u8]) -> std::result::Result<RgbImage, String> {
    let mut dec = png::Decoder::new(std::io::Cursor::new(bytes));
    dec.set_transformations(png::Transformations::EXPAND | png::Transformations::STRIP_16);
    let mut reader = dec.read_info().map_err(|e| e.to_string())?;
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut buf).map_err(|e| e.to_string())?;
    let (w, h) = (info.width, info.height);
    let px = &buf[..info.buffer_size()];
    Ok(match info.color_type {
        png::ColorType::Rgb => RgbImage { width: w, height: h, data: px.to_vec() },
        png::ColorType::Rgba => RgbImage::from_rgba(w, h, px),
        png::ColorType::Grayscale => RgbImage::from_grey(w, h, px),
        png::ColorType::GrayscaleAlpha => {
            RgbImage::from_grey(w, h, &px.chunks_exact(2).map(|p| p[0]).collect::<Vec<_>>())
        }
        png::ColorType::Indexed => return Err("palette PNG was not expanded".into()),
    })
}

/// JPEG bytes to RGB (grey frames converted).
pub fn decode_jpeg(bytes: &[u8]) -> std::result::Result<RgbImage, String> {
    let mut dec = jpeg_decoder::Decoder::new(std::io::Cursor::new(bytes));
    let px = dec.decode().map_err(|e| e.to_string())?;
    let info = dec.info().ok_or("no image header")?;
    let (w, h) = (info.width as u32, info.height as u32);
    match info.pixel_format {
        jpeg_decoder::PixelFormat::RGB24 => Ok(RgbImage { width: w, height: h, data: px }),
        jpeg_decoder::PixelFormat::L8 => Ok(RgbImage::from_grey(w, h, &px)),
        other => Err(format!("unsupported JPEG pixel format {other:?}; convert the frames to RGB")),
    }
}

/// The frames of an animated GIF, composed on its logical screen.
struct GifFrames {
    path: PathBuf,
    decoder: gif::Decoder<std::io::BufReader<std::fs::File>>,
    canvas: Vec<u8>,
    width: u32,
    height: u32,
    fps: Option<f64>,
    first: Option<RgbImage>,
}

impl GifFrames {
    fn open(path: &Path) -> Result<GifFrames> {
        let err =
            |e: &dyn std::fmt::Display| VisionError::Decode { path: path.into(), reason: e.to_string() };
        let file = std::fs::File::open(path)
            .map_err(|e| VisionError::Read { path: path.into(), reason: e.to_string() })?;
        let mut opts = gif::DecodeOptions::new();
        opts.set_color_output(gif::ColorOutput::RGBA);
        let decoder = opts.read_info(std::io::BufReader::new(file)).map_err(|e| err(&e))?;
        let (width, height) = (decoder.width() as u32, decoder.height() as u32);
        let mut g = GifFrames {
            path: path.into(),
            decoder,
            canvas: vec![0; 4 * width as usize * height as usize],
            width,
            height,
            fps: None,
            first: None,
        };
        // the first frame's delay gives the rate
        let first = g.read()?;
        g.first = first;
        Ok(g)
    }

    fn next_frame(&mut self) -> Result<Option<RgbImage>> {
        match self.first.take() {
            Some(f) => Ok(Some(f)),
            None => self.read(),
        }
    }

    fn read(&mut self) -> Result<Option<RgbImage>> {
        let path = self.path.clone();
        let frame = self
            .decoder
            .read_next_frame()
            .map_err(|e| VisionError::Decode { path: path.clone(), reason: e.to_string() })?;
        let Some(frame) = frame else { return Ok(None) };
        if self.fps.is_none() && frame.delay > 0 {
            self.fps = Some(100.0 / frame.delay as f64);
        }
        let saved = (frame.dispose == gif::DisposalMethod::Previous).then(|| self.canvas.clone());
        let (fw, fh, left, top) =
            (frame.width as u32, frame.height as u32, frame.left as u32, frame.top as u32);
        for y in 0..fh {
            for x in 0..fw {
                let (cx, cy) = (left + x, top + y);
                if cx >= self.width || cy >= self.height {
                    continue;
                }
                let s = 4 * (y * fw + x) as usize;
                if frame.buffer[s + 3] == 0 {
                    continue; // transparent: the canvas shows through
                }
                let d = 4 * (cy * self.width + cx) as usize;
                self.canvas[d..d + 4].copy_from_slice(&frame.buffer[s..s + 4]);
            }
        }
        let img = RgbImage::from_rgba(self.width, self.height, &self.canvas);
        match frame.dispose {
            gif::DisposalMethod::Background => {
                for y in top..(top + fh).min(self.height) {
                    for x in left..(left + fw).min(self.width) {
                        let d = 4 * (y * self.width + x) as usize;
                        self.canvas[d..d + 4].fill(0);
                    }
                }
            }
            gif::DisposalMethod::Previous => {
                if let Some(s) = saved {
                    self.canvas = s;
                }
            }
            _ => {}
        }
        Ok(Some(img))
    }
}

#[cfg(test)]
mod tests {
    use super::natural_key;

    #[test]
    fn natural_order_puts_frame_2_before_frame_10() {
        let mut v = vec!["f10.png", "f2.png", "f1.png", "g.png"];
        v.sort_by_key(|s| natural_key(s));
        assert_eq!(v, ["f1.png", "f2.png", "f10.png", "g.png"]);
    }
}
