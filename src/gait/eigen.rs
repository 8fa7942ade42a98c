//! Floquet multipliers: eigenvalues and eigenvectors of the stride function's Jacobian at a
//! fixed point (McGeer 1991, Sec. 1, eqs. 1-7). A gait is stable when every multiplier lies strictly
//! inside the unit circle.

use nalgebra::{Complex, DMatrix};

/// One eigenvalue with its eigenvector, normalised so its largest component is 1.
#[derive(Clone, Debug)]
pub struct Mode {
    pub value: Complex<f64>,
    pub vector: Vec<Complex<f64>>,
}

/// Multipliers within this distance of the unit circle are reported as marginal.
pub const MARGINAL: f64 = 1e-9;

/// Eigenvalues and eigenvectors of `jac`, sorted by decreasing modulus.
pub fn modes<const N: usize>(jac: &[[f64; N]; N]) -> Vec<Mode> {
    let a = DMatrix::<f64>::from_fn(N, N, |i, j| jac[i][j]);
    let mut values: Vec<Complex<f64>> = a.complex_eigenvalues().iter().copied().collect();
    values.sort_by(|p, q| q.norm().total_cmp(&p.norm()).then(q.im.total_cmp(&p.im)));
    values.into_iter().map(|value| Mode { value, vector: eigenvector(&a, value) }).collect()
}

/// The null vector of `A - lambda I`: the right singular vector of its smallest singular value.
fn eigenvector(a: &DMatrix<f64>, lambda: Complex<f64>) -> Vec<Complex<f64>> {
    let n = a.nrows();
    let m = DMatrix::<Complex<f64>>::from_fn(n, n, |i, j| {
        Complex::new(a[(i, j)], 0.0) - if i == j { lambda } else { Complex::new(0.0, 0.0) }
    });
    let svd = m.svd(false, true);
    let vt = svd.v_t.expect("asked for V^T");
    let k = (0..n).min_by(|&p, &q| svd.singular_values[p].total_cmp(&svd.singular_values[q])).unwrap_or(0);
    let mut v: Vec<Complex<f64>> = (0..n).map(|j| vt[(k, j)].conj()).collect();
    let big =
        v.iter().copied().max_by(|p, q| p.norm().total_cmp(&q.norm())).unwrap_or(Complex::new(1.0, 0.0));
    if big.norm() > 0.0 {
        for c in &mut v {
            *c /= big;
        }
    }
    v
}

/// Largest multiplier modulus.
pub fn spectral_radius(modes: &[Mode]) -> f64 {
    modes.iter().map(|m| m.value.norm()).fold(0.0, f64::max)
}

/// True when every multiplier is inside the unit circle by more than [`MARGINAL`].
pub fn is_stable(modes: &[Mode]) -> bool {
    spectral_radius(modes) < 1.0 - MARGINAL
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rotation_scaled_has_complex_pair_with_eigenvectors() {
        // 0.5 * rotation by 0.3 rad, plus a decoupled 0.1
        let (s, c) = 0.3f64.sin_cos();
        let j = [[0.5 * c, -0.5 * s, 0.0], [0.5 * s, 0.5 * c, 0.0], [0.0, 0.0, 0.1]];
        let ms = modes(&j);
        assert!((ms[0].value.norm() - 0.5).abs() < 1e-14);
        assert!((ms[0].value.im.abs() - 0.5 * s).abs() < 1e-14);
        assert!((ms[2].value.re - 0.1).abs() < 1e-14);
        for m in &ms {
            for (row, vi) in j.iter().zip(&m.vector) {
                let av: Complex<f64> = (0..3).map(|k| m.vector[k] * row[k]).sum();
                assert!((av - m.value * vi).norm() < 1e-12);
            }
        }
        assert!(is_stable(&ms));
    }
}
