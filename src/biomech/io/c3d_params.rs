//! The parameter section of a C3D file: groups (POINT, ANALOG, FORCE_PLATFORM, EVENT, ...)
//! holding typed, dimensioned parameters (C3D.org user guide, ch. 3, "The parameter section").
//!
//! A record is: name length (i8, negative if locked), group id (i8, negative for a group, the
//! owning group's id for a parameter), the name, a 16-bit offset to the next record (0 on the
//! last), then for a parameter its type (-1 char, 1 byte, 2 int16, 4 float), the number of
//! dimensions, the dimensions and the data, and for both a description.

use super::c3d_bytes::Bytes;
use crate::biomech::error::{BiomechError, Result};

/// The data of one parameter, in the file's own type.
#[derive(Debug, Clone, PartialEq)]
pub enum ParamValue {
    /// Character arrays, one string per column of the first dimension, trailing blanks removed.
    Chars(Vec<String>),
    Bytes(Vec<i8>),
    Ints(Vec<i16>),
    Floats(Vec<f32>),
}

/// One parameter: `GROUP:NAME`, its dimensions and its values (first dimension fastest).
#[derive(Debug, Clone, PartialEq)]
pub struct Parameter {
    pub group: String,
    pub name: String,
    pub dims: Vec<usize>,
    pub value: ParamValue,
}

/// Every parameter of a file.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Parameters {
    pub list: Vec<Parameter>,
}

impl Parameters {
    /// `GROUP:NAME`, names compared without case as the standard asks.
    pub fn get(&self, group: &str, name: &str) -> Option<&Parameter> {
        self.list.iter().find(|p| p.group.eq_ignore_ascii_case(group) && p.name.eq_ignore_ascii_case(name))
    }

    /// Numbers of a numeric parameter as f64 (integers and bytes converted).
    pub fn numbers(&self, group: &str, name: &str) -> Option<Vec<f64>> {
        match &self.get(group, name)?.value {
            ParamValue::Bytes(v) => Some(v.iter().map(|&x| x as f64).collect()),
            ParamValue::Ints(v) => Some(v.iter().map(|&x| x as f64).collect()),
            ParamValue::Floats(v) => Some(v.iter().map(|&x| x as f64).collect()),
            ParamValue::Chars(_) => None,
        }
    }

    /// A whole number that the standard stores as a 16-bit word read unsigned (frame counts,
    /// block numbers), or a float.
    pub fn unsigned(&self, group: &str, name: &str) -> Option<u32> {
        match &self.get(group, name)?.value {
            ParamValue::Ints(v) => v.first().map(|&x| x as u16 as u32),
            ParamValue::Bytes(v) => v.first().map(|&x| x as u8 as u32),
            ParamValue::Floats(v) => v.first().filter(|x| **x >= 0.0).map(|&x| x as u32),
            ParamValue::Chars(_) => None,
        }
    }

    /// Strings of a character parameter.
    pub fn strings(&self, group: &str, name: &str) -> Option<Vec<String>> {
        match &self.get(group, name)?.value {
            ParamValue::Chars(v) => Some(v.clone()),
            _ => None,
        }
    }

    /// Strings of a character parameter continued in NAME2, NAME3, ... (used when more than
    /// 255 labels are needed, as in POINT:LABELS2).
    pub fn strings_continued(&self, group: &str, name: &str) -> Vec<String> {
        let mut out = self.strings(group, name).unwrap_or_default();
        for k in 2.. {
            match self.strings(group, &format!("{name}{k}")) {
                Some(more) => out.extend(more),
                None => break,
            }
        }
        out
    }
}

/// Parse the parameter section starting at byte `start`.
pub fn parse(bytes: &Bytes, start: usize, path: &str) -> Result<Parameters> {
    let truncated = |what: &str, needed: usize| BiomechError::Truncated {
        path: path.into(),
        what: what.into(),
        needed,
        len: bytes.data.len(),
    };
    let mut groups: Vec<(i8, String)> = Vec::new();
    let mut raw: Vec<(i8, Parameter)> = Vec::new();
    let mut at = start + 4;
    loop {
        let Some([len, id]) = bytes.get::<2>(at) else {
            return Err(truncated("the parameter section", at + 2));
        };
        let (len, id) = ((len as i8).unsigned_abs() as usize, id as i8);
        if len == 0 || id == 0 {
            break;
        }
        let name_at = at + 2;
        let name = bytes
            .data
            .get(name_at..name_at + len)
            .ok_or_else(|| truncated("a parameter name", name_at + len))?;
        let name = String::from_utf8_lossy(name).trim().to_string();
        let offset_at = name_at + len;
        let offset =
            bytes.u16(offset_at).ok_or_else(|| truncated("a parameter record", offset_at + 2))? as usize;
        let body = offset_at + 2;
        if id < 0 {
            groups.push((-id, name.clone()));
        } else {
            let p = parse_parameter(bytes, body, &name, path)?;
            raw.push((id, p));
        }
        if offset == 0 {
            break;
        }
        let next = offset_at + offset;
        if next <= at {
            return Err(BiomechError::NotC3d {
                path: path.into(),
                reason: format!("parameter record '{name}' points backwards (offset {offset})"),
            });
        }
        at = next;
    }
    let list = raw
        .into_iter()
        .map(|(gid, mut p)| {
            p.group = groups.iter().find(|g| g.0 == gid).map_or_else(|| format!("#{gid}"), |g| g.1.clone());
            p
        })
        .collect();
    Ok(Parameters { list })
}

fn parse_parameter(bytes: &Bytes, at: usize, name: &str, path: &str) -> Result<Parameter> {
    let truncated = |needed: usize| BiomechError::Truncated {
        path: path.into(),
        what: format!("parameter {name}"),
        needed,
        len: bytes.data.len(),
    };
    let [kind, ndims] = bytes.get::<2>(at).ok_or_else(|| truncated(at + 2))?;
    let kind = kind as i8;
    let ndims = ndims as usize;
    let dims: Vec<usize> = bytes
        .data
        .get(at + 2..at + 2 + ndims)
        .ok_or_else(|| truncated(at + 2 + ndims))?
        .iter()
        .map(|&d| d as usize)
        .collect();
    let count: usize = dims.iter().product();
    let data_at = at + 2 + ndims;
    let size = kind.unsigned_abs() as usize;
    let raw =
        bytes.data.get(data_at..data_at + count * size).ok_or_else(|| truncated(data_at + count * size))?;
    let value = match kind {
        -1 => {
            let width = dims.first().copied().unwrap_or(1).max(1);
            let text: Vec<String> = if dims.is_empty() {
                vec![String::from_utf8_lossy(raw).trim_end().to_string()]
            } else {
                raw.chunks(width)
                    .map(|c| String::from_utf8_lossy(c).trim_end_matches([' ', '\0']).trim().to_string())
                    .collect()
            };
            ParamValue::Chars(text)
        }
        1 => ParamValue::Bytes(raw.iter().map(|&b| b as i8).collect()),
        2 => ParamValue::Ints(raw.chunks(2).map(|c| bytes.proc.i16([c[0], c[1]])).collect()),
        4 => ParamValue::Floats(raw.chunks(4).map(|c| bytes.proc.f32([c[0], c[1], c[2], c[3]])).collect()),
        other => {
            return Err(BiomechError::BadParameter {
                path: path.into(),
                group: "?".into(),
                name: name.into(),
                reason: format!("data type {other} is not one of -1 (char), 1 (byte), 2 (int16), 4 (float)"),
            });
        }
    };
    Ok(Parameter { group: String::new(), name: name.to_string(), dims, value })
}
