//! Colour thresholds: seed 002's RGB box filter ("to identify the yellow colour the amounts of
//! the R and G must be more than 200 and amount of B must be less than 150"), optionally
//! narrowed by a hue-saturation-value range.

use super::markerset::{HsvRange, RgbBox};

/// A pixel test: the RGB box, then the HSV range if there is one.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ColourTest {
    pub rgb: RgbBox,
    pub hsv: Option<HsvRange>,
}

impl ColourTest {
    /// Whether the pixel `p = [r, g, b]` has this colour.
    #[inline(always)]
    pub fn matches(&self, p: &[u8]) -> bool {
        let (lo, hi) = (self.rgb.lo, self.rgb.hi);
        let in_box = p[0] >= lo[0]
            && p[0] <= hi[0]
            && p[1] >= lo[1]
            && p[1] <= hi[1]
            && p[2] >= lo[2]
            && p[2] <= hi[2];
        in_box && self.hsv.is_none_or(|h| h.contains(hsv(p)))
    }
}

/// Hue [deg, 0-360), saturation and value [0, 1] of an RGB pixel (the hexcone model, Smith
/// 1978: V = max, S = (max - min) / max, H from the sector of the largest channel).
pub fn hsv(p: &[u8]) -> [f64; 3] {
    let (r, g, b) = (p[0] as f64, p[1] as f64, p[2] as f64);
    let max = r.max(g).max(b);
    let min = r.min(g).min(b);
    let d = max - min;
    let v = max / 255.0;
    let s = if max > 0.0 { d / max } else { 0.0 };
    let h = if d == 0.0 {
        0.0
    } else if max == r {
        60.0 * ((g - b) / d).rem_euclid(6.0)
    } else if max == g {
        60.0 * ((b - r) / d + 2.0)
    } else {
        60.0 * ((r - g) / d + 4.0)
    };
    [h, s, v]
}

impl HsvRange {
    /// Whether `[h, s, v]` lies in the range; a hue range with `h_min > h_max` wraps through 0.
    pub fn contains(&self, [h, s, v]: [f64; 3]) -> bool {
        let hue = if self.h[0] <= self.h[1] {
            h >= self.h[0] && h <= self.h[1]
        } else {
            h >= self.h[0] || h <= self.h[1]
        };
        hue && s >= self.s[0] && s <= self.s[1] && v >= self.v[0] && v <= self.v[1]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hsv_of_the_primaries_and_grey() {
        assert_eq!(hsv(&[255, 0, 0]), [0.0, 1.0, 1.0]);
        assert_eq!(hsv(&[0, 255, 0]), [120.0, 1.0, 1.0]);
        assert_eq!(hsv(&[0, 0, 255]), [240.0, 1.0, 1.0]);
        assert_eq!(hsv(&[255, 255, 0]), [60.0, 1.0, 1.0]);
        assert_eq!(hsv(&[255, 0, 255]), [300.0, 1.0, 1.0]);
        assert_eq!(hsv(&[128, 128, 128])[1], 0.0);
    }

    #[test]
    fn seed_002_yellow_box_and_a_wrapping_hue() {
        // seed 002: yellow is R > 200, G > 200, B < 150
        let yellow = ColourTest { rgb: RgbBox { lo: [201, 201, 0], hi: [255, 255, 149] }, hsv: None };
        assert!(yellow.matches(&[230, 220, 40]));
        assert!(!yellow.matches(&[230, 220, 150]));
        assert!(!yellow.matches(&[200, 220, 40]));
        let red = HsvRange { h: [340.0, 20.0], s: [0.5, 1.0], v: [0.3, 1.0] };
        assert!(red.contains(hsv(&[250, 10, 30])));
        assert!(red.contains(hsv(&[250, 40, 10])));
        assert!(!red.contains(hsv(&[10, 250, 30])));
    }
}
