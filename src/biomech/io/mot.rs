//! OpenSim's MOT and STO files (storage format, version 1): a header of `key=value` lines ending
//! with `endheader`, a line of tab-separated column names starting with `time`, then rows.

use super::table::{Table, table_from_rows};
use crate::biomech::error::{BiomechError, Result};
use std::path::Path;

/// The table as MOT/STO text; `name` is the first header line, `in_degrees` says whether
/// angles are in degrees.
pub fn to_mot(table: &Table, name: &str, in_degrees: bool) -> String {
    let mut s = format!(
        "{name}\nversion=1\nnRows={}\nnColumns={}\ninDegrees={}\nendheader\n",
        table.n_rows(),
        table.names.len(),
        if in_degrees { "yes" } else { "no" }
    );
    s.push_str(&table.names.join("\t"));
    s.push('\n');
    s.push_str(&table.rows_text("\t"));
    s
}

/// Read a MOT or STO file.
pub fn read_mot(path: &Path) -> Result<Table> {
    let name = path.display().to_string();
    let text = std::fs::read_to_string(path)
        .map_err(|e| BiomechError::Unreadable { path: name.clone(), reason: e.to_string() })?;
    parse_mot(&text, &name)
}

/// Parse MOT/STO text.
pub fn parse_mot(text: &str, path: &str) -> Result<Table> {
    let mut lines = text.lines().enumerate();
    loop {
        match lines.next() {
            Some((_, l)) if l.trim().eq_ignore_ascii_case("endheader") => break,
            Some(_) => continue,
            None => {
                return Err(BiomechError::BadLine {
                    path: path.into(),
                    line: text.lines().count().max(1),
                    reason: "no 'endheader' line: not an OpenSim MOT/STO file".into(),
                });
            }
        }
    }
    let Some((_, header)) = lines.by_ref().find(|(_, l)| !l.trim().is_empty()) else {
        return Err(BiomechError::BadLine {
            path: path.into(),
            line: 1,
            reason: "no column names after endheader".into(),
        });
    };
    let names = fields(header).into_iter().map(str::to_string).collect();
    let rows = lines.filter(|(_, l)| !l.trim().is_empty()).map(|(i, l)| (i + 1, fields(l)));
    table_from_rows(path, names, rows)
}

/// Tab-separated fields, or whitespace-separated ones in a file written without tabs.
fn fields(line: &str) -> Vec<&str> {
    if line.contains('\t') {
        line.trim_end().split('\t').map(str::trim).collect()
    } else {
        line.split_whitespace().collect()
    }
}
