//! The pictures of `ambler track --plot DIR`: the tracks drawn over the first frame, the
//! angles and their rates against time, and the tracked angles over the model's.

use ambler::vision::compare::Comparison;
use ambler::vision::encode::png_bytes;
use ambler::vision::raster::Canvas;
use ambler::vision::{Flag, RgbImage, Tracking};
use ambler::viz::{Figure, LineStyle, Series};
use anyhow::Result;

/// The first frame, dimmed, with each marker's path: its found frames as a line in a bright
/// colour, its filled frames as white dots.
pub fn tracks_picture(first: &RgbImage, tr: &Tracking) -> Result<Vec<u8>> {
    let mut c = Canvas::from_image(first);
    for v in &mut c.data {
        *v *= 0.6;
    }
    const COLOURS: [[u8; 3]; 6] =
        [[255, 80, 80], [80, 255, 80], [80, 160, 255], [255, 200, 40], [255, 80, 255], [40, 255, 255]];
    for (k, t) in tr.tracks.iter().enumerate() {
        let rgb = COLOURS[k % COLOURS.len()];
        for i in 1..t.px.len() {
            let (a, b) = (t.px[i - 1], t.px[i]);
            if t.flags[i - 1] == Flag::Found && t.flags[i] == Flag::Found {
                c.capsule(a, b, 2.0, rgb);
            }
        }
        for i in 0..t.px.len() {
            if t.flags[i] == Flag::Filled {
                c.disc(t.px[i], 1.6, [255, 255, 255]);
            }
        }
    }
    Ok(png_bytes(&c.to_image())?)
}

fn series_over_time(tr: &Tracking, values: impl Fn(usize) -> Vec<f64>) -> Vec<Series> {
    tr.angles
        .iter()
        .enumerate()
        .map(|(k, a)| {
            let v = values(k);
            Series::new(a.name.clone(), (0..v.len()).map(|i| (tr.time(i), v[i])).collect()).color(k)
        })
        .collect()
}

/// Each angle against time (NaN where lost).
pub fn angle_figure(tr: &Tracking) -> Figure {
    let mut fig =
        Figure::new("tracked angles (from the vertical, counter-clockwise)", "time [s]", "angle [rad]");
    for s in series_over_time(tr, |k| tr.angles[k].angle.clone()) {
        fig = fig.with_series(s);
    }
    fig
}

/// Each angle's five-point rate against time.
pub fn rate_figure(tr: &Tracking) -> Figure {
    let mut fig = Figure::new("angular rates (five-point difference)", "time [s]", "rate [rad/s]");
    for s in series_over_time(tr, |k| tr.angles[k].rate.clone()) {
        fig = fig.with_series(s);
    }
    fig
}

/// The tracked angles (dots) over the model's (lines), lined up.
pub fn compare_figure(tr: &Tracking, c: &Comparison, model: &str) -> Figure {
    let mut fig = Figure::new(
        format!("tracked (dots) against {model} (lines), model time = camera time + {:.3} s", c.shift),
        "camera time [s]",
        "angle [rad]",
    );
    for (k, a) in tr.angles.iter().enumerate() {
        let tracked: Vec<(f64, f64)> = (0..a.angle.len()).map(|i| (tr.time(i), a.angle[i])).collect();
        let model_pts: Vec<(f64, f64)> = (0..c.model[k].len()).map(|i| (tr.time(i), c.model[k][i])).collect();
        fig = fig
            .with_series(Series::new(format!("{} (model)", a.name), model_pts).color(k))
            .with_series(Series::new(a.name.clone(), tracked).color(k).style(LineStyle::Markers));
    }
    fig
}
