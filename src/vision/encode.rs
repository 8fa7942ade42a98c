//! Frames out: PNG bytes per frame, or one animated GIF (each frame quantised to 256
//! colours by NeuQuant, so colours shift a little: track PNG frames where accuracy matters).

use super::error::{Result, VisionError};
use super::image::RgbImage;
use rayon::prelude::*;

/// One frame as PNG bytes.
pub fn png_bytes(img: &RgbImage) -> Result<Vec<u8>> {
    let mut buf = Vec::new();
    let err = |e: png::EncodingError| VisionError::Invalid { what: "PNG".into(), reason: e.to_string() };
    {
        let mut enc = png::Encoder::new(&mut buf, img.width, img.height);
        enc.set_color(png::ColorType::Rgb);
        enc.set_depth(png::BitDepth::Eight);
        enc.set_compression(png::Compression::Fast);
        let mut w = enc.write_header().map_err(err)?;
        w.write_image_data(&img.data).map_err(err)?;
    }
    Ok(buf)
}

/// All frames as PNG bytes, encoded in parallel.
pub fn png_frames(frames: &[RgbImage]) -> Result<Vec<Vec<u8>>> {
    frames.par_iter().map(png_bytes).collect()
}

/// An animated GIF at `fps` (its delay is whole hundredths of a second, so the rate read
/// back is `100 / round(100 / fps)`).
pub fn gif_bytes(frames: &[RgbImage], fps: f64) -> Result<Vec<u8>> {
    let Some(first) = frames.first() else {
        return Err(VisionError::Invalid { what: "GIF".into(), reason: "no frames".into() });
    };
    let err = |e: gif::EncodingError| VisionError::Invalid { what: "GIF".into(), reason: e.to_string() };
    let delay = (100.0 / fps).round().clamp(1.0, 65535.0) as u16;
    let quantised: Vec<gif::Frame<'static>> = frames
        .par_iter()
        .map(|f| {
            let mut g = gif::Frame::from_rgb_speed(f.width as u16, f.height as u16, &f.data, 10);
            g.delay = delay;
            g
        })
        .collect();
    let mut bytes = Vec::new();
    {
        let mut enc =
            gif::Encoder::new(&mut bytes, first.width as u16, first.height as u16, &[]).map_err(err)?;
        enc.set_repeat(gif::Repeat::Infinite).map_err(err)?;
        for g in &quantised {
            enc.write_frame(g).map_err(err)?;
        }
    }
    Ok(bytes)
}
