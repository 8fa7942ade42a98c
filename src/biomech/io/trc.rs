//! OpenSim's TRC marker files (`PathFileType 4 (X/Y/Z)`): two header lines of rates and units,
//! a line of marker names (each over three columns), a line of `X1 Y1 Z1 ...`, then rows of
//! `Frame#`, `Time` and the coordinates; an empty field is a missing marker.

use crate::biomech::error::{BiomechError, Result};
use std::fmt::Write as _;
use std::path::Path;

/// Marker trajectories at a fixed rate.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct MarkerSet {
    pub rate_hz: f64,
    /// Length unit, e.g. "mm".
    pub units: String,
    pub time: Vec<f64>,
    pub labels: Vec<String>,
    /// `xyz[marker][frame]`, NaN where missing.
    pub xyz: Vec<Vec<[f64; 3]>>,
}

impl MarkerSet {
    /// The trajectory of `label`.
    pub fn marker(&self, label: &str, path: &str) -> Result<&[[f64; 3]]> {
        let k = self.labels.iter().position(|l| l == label).ok_or_else(|| BiomechError::UnknownMarker {
            path: path.into(),
            label: label.into(),
            known: self.labels.join(", "),
        })?;
        Ok(&self.xyz[k])
    }
}

/// The marker set as TRC text; `file_name` goes in the first line.
pub fn to_trc(m: &MarkerSet, file_name: &str) -> String {
    let n = m.time.len();
    let mut s = format!("PathFileType\t4\t(X/Y/Z)\t{file_name}\n");
    s.push_str("DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\tOrigNumFrames\n");
    let _ = writeln!(
        s,
        "{}\t{}\t{n}\t{}\t{}\t{}\t1\t{n}",
        m.rate_hz,
        m.rate_hz,
        m.labels.len(),
        m.units,
        m.rate_hz
    );
    s.push_str("Frame#\tTime");
    for l in &m.labels {
        let _ = write!(s, "\t{l}\t\t");
    }
    s.push_str("\n\t");
    for k in 1..=m.labels.len() {
        let _ = write!(s, "\tX{k}\tY{k}\tZ{k}");
    }
    s.push_str("\n\n");
    for f in 0..n {
        let _ = write!(s, "{}\t{}", f + 1, m.time[f]);
        for traj in &m.xyz {
            for c in traj[f] {
                if c.is_finite() {
                    let _ = write!(s, "\t{c}");
                } else {
                    s.push('\t');
                }
            }
        }
        s.push('\n');
    }
    s
}

/// Read a TRC file.
pub fn read_trc(path: &Path) -> Result<MarkerSet> {
    let name = path.display().to_string();
    let text = std::fs::read_to_string(path)
        .map_err(|e| BiomechError::Unreadable { path: name.clone(), reason: e.to_string() })?;
    parse_trc(&text, &name)
}

/// Parse TRC text.
pub fn parse_trc(text: &str, path: &str) -> Result<MarkerSet> {
    let bad = |line: usize, reason: String| BiomechError::BadLine { path: path.into(), line, reason };
    let lines: Vec<&str> = text.lines().map(|l| l.trim_end_matches('\r')).collect();
    if lines.len() < 5 || !lines[0].starts_with("PathFileType") {
        return Err(bad(1, "not a TRC file: it starts with 'PathFileType'".into()));
    }
    let keys: Vec<&str> = lines[1].split('\t').map(str::trim).collect();
    let vals: Vec<&str> = lines[2].split('\t').map(str::trim).collect();
    let get = |key: &str| keys.iter().position(|k| *k == key).and_then(|i| vals.get(i).copied());
    let rate_hz: f64 = get("DataRate")
        .and_then(|v| v.parse().ok())
        .filter(|r: &f64| r.is_finite() && *r > 0.0)
        .ok_or_else(|| bad(3, "DataRate is not a positive number".into()))?;
    let units = get("Units").unwrap_or("mm").to_string();
    let labels: Vec<String> =
        lines[3].split('\t').skip(2).map(str::trim).filter(|s| !s.is_empty()).map(str::to_string).collect();
    let mut m = MarkerSet { rate_hz, units, labels, ..MarkerSet::default() };
    m.xyz = vec![Vec::new(); m.labels.len()];
    for (i, line) in lines.iter().enumerate().skip(5) {
        if line.trim().is_empty() {
            continue;
        }
        let f: Vec<&str> = line.split('\t').collect();
        let num = |k: usize| -> Result<f64> {
            match f.get(k).map(|s| s.trim()) {
                None | Some("") => Ok(f64::NAN),
                Some(s) => {
                    s.parse().map_err(|_| bad(i + 1, format!("'{s}' in field {} is not a number", k + 1)))
                }
            }
        };
        let t = num(1)?;
        if !t.is_finite() {
            return Err(bad(i + 1, "no time in the second field".into()));
        }
        m.time.push(t);
        for (k, traj) in m.xyz.iter_mut().enumerate() {
            traj.push([num(2 + 3 * k)?, num(3 + 3 * k)?, num(4 + 3 * k)?]);
        }
    }
    if m.time.is_empty() {
        return Err(bad(lines.len(), "no frames".into()));
    }
    Ok(m)
}
