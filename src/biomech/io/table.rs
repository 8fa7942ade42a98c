//! A table of named numeric columns, and plain CSV (a header row of names, then numbers; empty
//! fields and `NaN` are missing values).

use crate::biomech::error::{BiomechError, Result};
use std::fmt::Write as _;
use std::path::Path;

/// Named columns of equal length.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Table {
    pub names: Vec<String>,
    pub columns: Vec<Vec<f64>>,
    /// The file it came from (for messages).
    pub path: String,
}

impl Table {
    pub fn new(path: impl Into<String>) -> Table {
        Table { path: path.into(), ..Table::default() }
    }

    pub fn push(&mut self, name: impl Into<String>, column: Vec<f64>) {
        self.names.push(name.into());
        self.columns.push(column);
    }

    pub fn n_rows(&self) -> usize {
        self.columns.first().map_or(0, Vec::len)
    }

    /// The column called `name`.
    pub fn column(&self, name: &str) -> Result<&[f64]> {
        let k = self.names.iter().position(|n| n == name).ok_or_else(|| BiomechError::UnknownChannel {
            path: self.path.clone(),
            label: name.into(),
            known: self.names.join(", "),
        })?;
        Ok(&self.columns[k])
    }

    /// The column called `name`, with at least one finite value.
    pub fn finite_column(&self, name: &str) -> Result<&[f64]> {
        let c = self.column(name)?;
        if !c.iter().any(|v| v.is_finite()) {
            return Err(BiomechError::EmptyChannel { path: self.path.clone(), channel: name.into() });
        }
        Ok(c)
    }

    /// Rows of numbers as text: `sep` between fields, each value with `{}` (shortest
    /// round-trip form) and `NaN` for missing values.
    pub fn rows_text(&self, sep: &str) -> String {
        let mut s = String::new();
        for r in 0..self.n_rows() {
            for (k, c) in self.columns.iter().enumerate() {
                if k > 0 {
                    s.push_str(sep);
                }
                let v = c[r];
                if v.is_finite() {
                    let _ = write!(s, "{v}");
                } else {
                    s.push_str("NaN");
                }
            }
            s.push('\n');
        }
        s
    }

    /// The table as CSV.
    pub fn to_csv(&self) -> String {
        let mut s = self.names.join(",");
        s.push('\n');
        s.push_str(&self.rows_text(","));
        s
    }
}

/// Parse numbers from fields; an empty field or NaN is missing.
pub fn parse_number(field: &str) -> Option<f64> {
    let f = field.trim();
    if f.is_empty() || f.eq_ignore_ascii_case("nan") {
        return Some(f64::NAN);
    }
    f.parse::<f64>().ok()
}

/// Build a table from a header and rows of text fields; `first_line` is the line number of
/// the first row (for messages).
pub fn table_from_rows<'a>(
    path: &str,
    names: Vec<String>,
    rows: impl Iterator<Item = (usize, Vec<&'a str>)>,
) -> Result<Table> {
    let mut t = Table::new(path);
    t.columns = vec![Vec::new(); names.len()];
    t.names = names;
    for (line, fields) in rows {
        if fields.len() != t.names.len() {
            return Err(BiomechError::BadLine {
                path: path.into(),
                line,
                reason: format!("{} fields, the header names {}", fields.len(), t.names.len()),
            });
        }
        for (k, f) in fields.iter().enumerate() {
            let v = parse_number(f).ok_or_else(|| BiomechError::BadLine {
                path: path.into(),
                line,
                reason: format!("'{}' in column {} is not a number", f.trim(), t.names[k]),
            })?;
            t.columns[k].push(v);
        }
    }
    if t.n_rows() == 0 {
        return Err(BiomechError::BadLine { path: path.into(), line: 1, reason: "no rows of data".into() });
    }
    Ok(t)
}

/// Read a CSV file with a header row.
pub fn read_csv(path: &Path) -> Result<Table> {
    let name = path.display().to_string();
    let text = std::fs::read_to_string(path)
        .map_err(|e| BiomechError::Unreadable { path: name.clone(), reason: e.to_string() })?;
    parse_csv(&text, &name)
}

/// Parse CSV text with a header row.
pub fn parse_csv(text: &str, path: &str) -> Result<Table> {
    let mut lines = text.lines().enumerate().filter(|(_, l)| !l.trim().is_empty());
    let Some((_, header)) = lines.next() else {
        return Err(BiomechError::BadLine { path: path.into(), line: 1, reason: "empty file".into() });
    };
    let names = header.split(',').map(|s| s.trim().to_string()).collect();
    table_from_rows(path, names, lines.map(|(i, l)| (i + 1, l.split(',').collect())))
}
