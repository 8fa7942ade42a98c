//! Rust values as numpy arrays and Python dicts.

use ambler::gait::Complex;
use numpy::{PyArray1, PyArray2, PyArrayMethods};
use pyo3::prelude::*;

/// A vector as a 1-D float array.
pub fn vector<'py>(py: Python<'py>, v: &[f64]) -> Bound<'py, PyArray1<f64>> {
    PyArray1::from_slice(py, v)
}

/// Rows of equal length `n` as a 2-D float array of shape `(rows.len(), n)`.
pub fn matrix<'py, const N: usize>(py: Python<'py>, rows: &[[f64; N]]) -> Bound<'py, PyArray2<f64>> {
    let flat: Vec<f64> = rows.iter().flatten().copied().collect();
    PyArray1::from_vec(py, flat).reshape([rows.len(), N]).expect("rows of N values reshape to (rows, N)")
}

/// Complex numbers as a 1-D complex array.
pub fn complex<'py>(py: Python<'py>, v: &[Complex<f64>]) -> Bound<'py, PyArray1<Complex<f64>>> {
    PyArray1::from_slice(py, v)
}

/// Complex rows (eigenvectors, one per mode) as a 2-D complex array; rows of unequal length
/// are not expected (every mode of a gait has an `N`-vector).
pub fn complex_rows<'py>(
    py: Python<'py>,
    rows: &[Vec<Complex<f64>>],
) -> PyResult<Bound<'py, PyArray2<Complex<f64>>>> {
    let cols = rows.first().map_or(0, Vec::len);
    let flat: Vec<Complex<f64>> = rows.iter().flatten().copied().collect();
    Ok(PyArray1::from_vec(py, flat).reshape([rows.len(), cols])?)
}
