//! Animated GIF output of an [`Animation`].
//!
//! Every frame is rendered as SVG ([`frame_to_svg`](super::scene::frame_to_svg)),
//! rasterised with the embedded font, and mapped to one fixed global
//! 256-colour table (the shared palette, its light tints, greys and a colour
//! cube), so colours are identical in every frame and no per-frame
//! quantisation is needed. GIF delays are in 1/100 s and browsers clamp
//! delays below 2/100 s, so above 50 fps frames are dropped evenly to keep
//! real-time playback; at or below 50 fps every frame is written.

use std::sync::OnceLock;

use super::error::VizError;
use super::palette::PALETTE;
use super::raster::svg_to_rgba;
use super::scene::{Animation, Camera, dims, frame_svg_with_view, frame_views, panel_cameras};

fn color_table() -> &'static [(u8, u8, u8)] {
    static TABLE: OnceLock<Vec<(u8, u8, u8)>> = OnceLock::new();
    TABLE.get_or_init(|| {
        let mut t: Vec<(u8, u8, u8)> = Vec::with_capacity(256);
        t.push((255, 255, 255));
        t.push((0, 0, 0));
        for &c in PALETTE.iter() {
            t.push(c);
        }
        // tints towards white (anti-aliased edges on white)
        for &(r, g, b) in PALETTE.iter() {
            for a in [0.35, 0.7] {
                let m = |c: u8| (c as f64 + (255.0 - c as f64) * a).round() as u8;
                t.push((m(r), m(g), m(b)));
            }
        }
        for i in 1..12u32 {
            let v = (i * 255 / 12) as u8;
            t.push((v, v, v));
        }
        // ground colours
        t.push((0xeb, 0xe6, 0xdc));
        t.push((0x6b, 0x5f, 0x4f));
        let steps = [0u8, 51, 102, 153, 204, 255];
        'cube: for &r in &steps {
            for &g in &steps {
                for &b in &steps {
                    if t.len() >= 256 {
                        break 'cube;
                    }
                    if !t.contains(&(r, g, b)) {
                        t.push((r, g, b));
                    }
                }
            }
        }
        while t.len() < 256 {
            t.push((255, 255, 255));
        }
        t
    })
}

/// Nearest table entry for every 5-bit-per-channel colour.
fn lookup() -> &'static [u8] {
    static LUT: OnceLock<Vec<u8>> = OnceLock::new();
    LUT.get_or_init(|| {
        let table = color_table();
        let mut lut = vec![0u8; 32 * 32 * 32];
        for (key, slot) in lut.iter_mut().enumerate() {
            let r = (((key >> 10) & 31) * 255 / 31) as i32;
            let g = (((key >> 5) & 31) * 255 / 31) as i32;
            let b = ((key & 31) * 255 / 31) as i32;
            let mut best = 0usize;
            let mut best_d = i32::MAX;
            for (i, &(tr, tg, tb)) in table.iter().enumerate() {
                let (dr, dg, db) = (r - tr as i32, g - tg as i32, b - tb as i32);
                let d = 3 * dr * dr + 4 * dg * dg + 2 * db * db;
                if d < best_d {
                    best_d = d;
                    best = i;
                }
            }
            *slot = best as u8;
        }
        lut
    })
}

fn index_pixels(rgba: &[u8]) -> Vec<u8> {
    let lut = lookup();
    rgba.chunks_exact(4)
        .map(|p| {
            let key = ((p[0] as usize >> 3) << 10) | ((p[1] as usize >> 3) << 5) | (p[2] as usize >> 3);
            lut[key]
        })
        .collect()
}

/// Indices of the frames that are written and the delay (1/100 s) of each.
pub(crate) fn gif_schedule(anim: &Animation) -> (Vec<usize>, u16) {
    let fps = if anim.fps.is_finite() && anim.fps > 0.0 { anim.fps } else { 30.0 };
    let stride = (fps / 50.0).ceil().max(1.0) as usize;
    let delay = (100.0 * stride as f64 / fps).round().clamp(2.0, 65535.0) as u16;
    ((0..anim.frames.len()).step_by(stride).collect(), delay)
}

/// Encodes the animation as a looping animated GIF.
///
/// An animation without frames gives a one-frame GIF of the empty scene.
pub fn to_gif(anim: &Animation) -> Result<Vec<u8>, VizError> {
    let (w, h) = dims(anim);
    let views = frame_views(anim);
    let (mut indices, delay) = gif_schedule(anim);
    if indices.is_empty() {
        indices.push(0);
    }
    let panels = panel_cameras(anim);
    let view_of = |i: usize| views.get(i).copied().unwrap_or((-1.0, 1.0, -1.0, 1.0));
    let panels_of = |i: usize| -> Vec<Camera> { panels.iter().filter_map(|c| c.get(i).copied()).collect() };
    // render + quantise in parallel, encode in order
    let threads =
        std::thread::available_parallelism().map(|p| p.get()).unwrap_or(1).clamp(1, 4).min(indices.len());
    let chunk = indices.len().div_ceil(threads);
    let rendered: Vec<Result<Vec<u8>, VizError>> = std::thread::scope(|scope| {
        let handles: Vec<_> = indices
            .chunks(chunk)
            .map(|part| {
                scope.spawn(move || {
                    part.iter()
                        .map(|&i| {
                            let svg = frame_svg_with_view(anim, i, view_of(i), &panels_of(i));
                            svg_to_rgba(&svg, w, h).map(|rgba| index_pixels(&rgba))
                        })
                        .collect::<Vec<_>>()
                })
            })
            .collect();
        handles
            .into_iter()
            .flat_map(|h| {
                h.join().unwrap_or_else(|_| vec![Err(VizError::Render("render thread panicked".into()))])
            })
            .collect()
    });

    let enc_err = |e: ::gif::EncodingError| VizError::Encode(format!("GIF: {e}"));
    let table: Vec<u8> = color_table().iter().flat_map(|&(r, g, b)| [r, g, b]).collect();
    let mut bytes = Vec::new();
    {
        let mut enc = ::gif::Encoder::new(&mut bytes, w as u16, h as u16, &table).map_err(enc_err)?;
        enc.set_repeat(::gif::Repeat::Infinite).map_err(enc_err)?;
        for px in rendered {
            let mut frame = ::gif::Frame::from_indexed_pixels(w as u16, h as u16, px?, None);
            frame.delay = delay;
            enc.write_frame(&frame).map_err(enc_err)?;
        }
    }
    Ok(bytes)
}

#[cfg(test)]
mod tests {
    use super::*;
    use ::gif as g;

    fn anim(n: usize, fps: f64) -> Animation {
        let mut a = Animation::new("swing");
        a.fps = fps;
        a.width = 160;
        a.height = 100;
        for k in 0..n {
            let th = (k as f64 * 0.3).sin() * 0.5;
            a.push(
                k as f64 / fps,
                k / 10,
                vec![super::super::scene::Shape::Line {
                    a: (0.0, 1.0),
                    b: (th.sin(), 1.0 - th.cos()),
                    width: 3.0,
                    color: 0,
                }],
            );
        }
        a.ground = vec![(-2.0, 0.0), (2.0, 0.0)];
        a
    }

    fn decode(bytes: &[u8]) -> (u16, u16, Vec<u16>) {
        let mut opts = g::DecodeOptions::new();
        opts.set_color_output(g::ColorOutput::Indexed);
        let mut dec = opts.read_info(bytes).unwrap();
        let (w, h) = (dec.width(), dec.height());
        let mut delays = Vec::new();
        while let Some(f) = dec.read_next_frame().unwrap() {
            delays.push(f.delay);
        }
        (w, h, delays)
    }

    #[test]
    fn gif_has_one_frame_per_frame_and_loops() {
        let bytes = to_gif(&anim(12, 25.0)).unwrap();
        assert_eq!(&bytes[..6], b"GIF89a");
        let (w, h, delays) = decode(&bytes);
        assert_eq!((w, h), (160, 100));
        assert_eq!(delays.len(), 12);
        assert!(delays.iter().all(|&d| d == 4));
        assert!(bytes.windows(11).any(|w| w == b"NETSCAPE2.0"), "loop extension");
    }

    #[test]
    fn high_fps_drops_frames_evenly() {
        let (_, _, delays) = decode(&to_gif(&anim(20, 100.0)).unwrap());
        assert_eq!(delays.len(), 10);
        assert!(delays.iter().all(|&d| d == 2));
        let (_, _, delays) = decode(&to_gif(&Animation::new("empty")).unwrap());
        assert_eq!(delays.len(), 1);
    }

    #[test]
    fn palette_colours_map_to_themselves() {
        let table = color_table();
        assert_eq!(table.len(), 256);
        for (i, &(r, g, b)) in PALETTE.iter().enumerate() {
            let idx = index_pixels(&[r, g, b, 255])[0] as usize;
            let c = table[idx];
            let close = |a: u8, b: u8| (a as i32 - b as i32).abs() <= 8;
            assert!(close(c.0, r) && close(c.1, g) && close(c.2, b), "palette {i}: {c:?}");
        }
        assert_eq!(index_pixels(&[255, 255, 255, 255])[0], 0);
    }
}
