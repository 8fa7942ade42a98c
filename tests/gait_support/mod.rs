//! Shared by the gait-lab tests: the data folder, and a reader of one MATLAB 5 matrix.
#![allow(dead_code)]

use std::path::PathBuf;

/// `data/NAME` in the repository.
pub fn data(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("data").join(name)
}

/// `../shared/data/NAME` beside the repository, if it is there (CI has it; a user's clone may not).
pub fn shared(name: &str) -> Option<PathBuf> {
    let p = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../shared/data").join(name);
    p.exists().then_some(p)
}

fn u32_at(b: &[u8], at: usize) -> u32 {
    u32::from_le_bytes(b[at..at + 4].try_into().unwrap())
}

/// The first double matrix of a little-endian MATLAB 5 MAT-file (compressed or not), as
/// (rows, columns, column-major data). Level 5 MAT-File Format, The MathWorks, 2013, ch. 1.
pub fn mat5_matrix(bytes: &[u8]) -> (usize, usize, Vec<f64>) {
    assert!(bytes.len() > 128 && &bytes[126..128] == b"IM", "not a little-endian MAT 5 file");
    let mut at = 128;
    while at + 8 <= bytes.len() {
        let (kind, n) = (u32_at(bytes, at), u32_at(bytes, at + 4) as usize);
        let body = &bytes[at + 8..at + 8 + n];
        let element = if kind == 15 {
            miniz_oxide::inflate::decompress_to_vec_zlib(body).expect("zlib")
        } else {
            bytes[at..at + 8 + n].to_vec()
        };
        if u32_at(&element, 0) == 14 {
            return matrix(&element[8..8 + u32_at(&element, 4) as usize]);
        }
        at += 8 + n.div_ceil(8) * 8;
    }
    panic!("no matrix in the file");
}

fn matrix(b: &[u8]) -> (usize, usize, Vec<f64>) {
    let mut at = 0;
    let mut dims = (0, 0);
    let mut k = 0;
    while at + 8 <= b.len() {
        let tag = u32_at(b, at);
        let (kind, n, data_at, next) = if tag >> 16 != 0 {
            // small data element: type and size share the first word
            (tag & 0xffff, (tag >> 16) as usize, at + 4, at + 8)
        } else {
            let n = u32_at(b, at + 4) as usize;
            (tag, n, at + 8, at + 8 + n.div_ceil(8) * 8)
        };
        let d = &b[data_at..data_at + n];
        match k {
            1 => dims = (u32_at(d, 0) as usize, u32_at(d, 4) as usize),
            3 => {
                assert_eq!(kind, 9, "the real part is not stored as miDOUBLE");
                let v = d.chunks(8).map(|c| f64::from_le_bytes(c.try_into().unwrap())).collect();
                return (dims.0, dims.1, v);
            }
            _ => {}
        }
        k += 1;
        at = next;
    }
    panic!("matrix without a real part");
}
