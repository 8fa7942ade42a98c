//! One frame's candidates for each marker: the blobs of its colour, of an admissible area,
//! whose centroid lies in its zone (seed 002's "geometric zones" and "colour zones": markers of
//! one colour told apart by where they may be). Markers that share a colour share one pass.

use super::components::{Blob, blobs};
use super::image::RgbImage;
use super::markerset::{MarkerSet, Zone};
use super::threshold::ColourTest;

struct Group {
    test: ColourTest,
    rect: Zone,
    members: Vec<usize>,
}

/// The colour passes that find every marker's candidates in a frame of a given size.
pub struct Detector {
    groups: Vec<Group>,
    zones: Vec<Option<Zone>>,
    areas: Vec<[f64; 2]>,
}

impl Detector {
    pub fn new(set: &MarkerSet, width: u32, height: u32) -> Detector {
        let full = Zone { x0: 0, y0: 0, x1: width, y1: height };
        let mut groups: Vec<Group> = Vec::new();
        for (i, m) in set.markers.iter().enumerate() {
            let test = ColourTest { rgb: m.rgb, hsv: m.hsv };
            let rect = m.zone.unwrap_or(full);
            match groups.iter_mut().find(|g| g.test == test) {
                Some(g) => {
                    g.members.push(i);
                    g.rect = Zone {
                        x0: g.rect.x0.min(rect.x0),
                        y0: g.rect.y0.min(rect.y0),
                        x1: g.rect.x1.max(rect.x1),
                        y1: g.rect.y1.max(rect.y1),
                    };
                }
                None => groups.push(Group { test, rect, members: vec![i] }),
            }
        }
        Detector {
            groups,
            zones: set.markers.iter().map(|m| m.zone).collect(),
            areas: set.markers.iter().map(|m| m.area).collect(),
        }
    }

    /// For each marker, its candidate blobs in `img`.
    pub fn detect(&self, img: &RgbImage) -> Vec<Vec<Blob>> {
        let mut out = vec![Vec::new(); self.zones.len()];
        for g in &self.groups {
            let found = blobs(img, g.rect, &g.test);
            for &m in &g.members {
                let [lo, hi] = self.areas[m];
                out[m] = found
                    .iter()
                    .filter(|b| (lo..=hi).contains(&(b.area as f64)))
                    .filter(|b| self.zones[m].is_none_or(|z| z.contains(b.x, b.y)))
                    .copied()
                    .collect();
            }
        }
        out
    }

    /// All blobs of each marker's colour in its zone, whatever their area (to say why a
    /// marker was never found).
    pub fn raw_counts(&self, img: &RgbImage) -> Vec<usize> {
        let mut out = vec![0; self.zones.len()];
        for g in &self.groups {
            let found = blobs(img, g.rect, &g.test);
            for &m in &g.members {
                out[m] = found.iter().filter(|b| self.zones[m].is_none_or(|z| z.contains(b.x, b.y))).count();
            }
        }
        out
    }
}
