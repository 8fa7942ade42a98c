//! GaitAnalysisToolKit's tab-separated text (D-Flow export, as `leg2d`'s `rawdata.txt`): one
//! header line starting with `%` naming the columns (`TimeStamp`, `RSHO.PosX`, ...,
//! `FP2.ForY`, `FP2.MomZ`), then one row per sample; `NaN` marks a missing marker.

use super::table::{Table, table_from_rows};
use crate::biomech::error::{BiomechError, Result};
use std::path::Path;

/// Read a GaitAnalysisToolKit text file.
pub fn read_gatk(path: &Path) -> Result<Table> {
    let name = path.display().to_string();
    let text = std::fs::read_to_string(path)
        .map_err(|e| BiomechError::Unreadable { path: name.clone(), reason: e.to_string() })?;
    parse_gatk(&text, &name)
}

/// Parse the text of a GaitAnalysisToolKit file.
pub fn parse_gatk(text: &str, path: &str) -> Result<Table> {
    let mut lines = text.lines().enumerate();
    let header = loop {
        match lines.next() {
            Some((_, l)) if l.trim().is_empty() => continue,
            Some((_, l)) if l.trim_start().starts_with('%') => break l.trim_start().trim_start_matches('%'),
            Some((i, _)) => {
                return Err(BiomechError::BadLine {
                    path: path.into(),
                    line: i + 1,
                    reason: "a GaitAnalysisToolKit file starts with a header line '% TimeStamp ...'".into(),
                });
            }
            None => {
                return Err(BiomechError::BadLine {
                    path: path.into(),
                    line: 1,
                    reason: "empty file".into(),
                });
            }
        }
    };
    let names: Vec<String> =
        header.split('\t').map(|s| s.trim().to_string()).filter(|s| !s.is_empty()).collect();
    if names.first().map(String::as_str) != Some("TimeStamp") {
        return Err(BiomechError::BadLine {
            path: path.into(),
            line: 1,
            reason: "the first column is not TimeStamp".into(),
        });
    }
    let rows = lines
        .filter(|(_, l)| !l.trim().is_empty())
        .map(|(i, l)| (i + 1, l.trim_end_matches('\r').split('\t').collect()));
    table_from_rows(path, names, rows)
}
