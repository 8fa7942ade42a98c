//! DOPRI5 step, error estimate and dense output (HNW I, Sec. II.5 and II.6; dopri5.f).

use super::dopri5_coeffs::{A, C, D, E, STAGES};
use super::rk::{Stages, Tol, cut, first, inv_scale, rows, stage_value};
use super::system::OdeSystem;

/// Index of the FSAL stage f(t + h, x_new) in `k`.
pub const END: usize = STAGES - 1;
/// Right-hand side evaluations of one trial step (k\[0\] given).
pub const EVALS_PER_STEP: usize = STAGES - 1;
/// Number of dense-output coefficient vectors.
pub const CONT: usize = 5;

/// One trial step of size h from (t, x) with k\[0\] = f(t, x): fills k[1..=6] and `x_new`
/// (k\[6\] = f(t + h, x_new)). Returns the scaled error
/// sqrt(1/n sum_i (h sum_j E_j k_ji / sk_i)^2) over the first `tol.n_err` components.
#[allow(clippy::too_many_arguments)]
pub fn attempt<S: OdeSystem + ?Sized>(
    sys: &S,
    t: f64,
    h: f64,
    x: &[f64],
    k: &mut Stages,
    x_new: &mut [f64],
    ytmp: &mut [f64],
    tol: Tol,
) -> f64 {
    let mut k = k.rows_mut::<STAGES>();
    macro_rules! stages {
        ($($i:literal)+) => {$({
            let (done, rest) = k.split_at_mut($i);
            stage_value::<$i, _>(ytmp, x, h, first::<$i, STAGES>(&A[$i]), done);
            sys.rhs(t + C[$i] * h, ytmp, rest[0]);
        })+};
    }
    stages!(1 2 3 4 5);
    let (done, rest) = k.split_at_mut(END);
    stage_value::<END, _>(x_new, x, h, first::<END, STAGES>(&A[END]), done);
    sys.rhs(t + h, x_new, rest[0]);
    let k = cut::<STAGES, _>(&k, x.len());
    let mut sum = 0.0;
    for i in 0..tol.n_err {
        let mut e = 0.0;
        for (j, &ej) in E.iter().enumerate() {
            if ej != 0.0 {
                e += ej * k[j][i];
            }
        }
        let r = h * e * inv_scale(tol.atol, tol.rtol, x[i], x_new[i]);
        sum += r * r;
    }
    (sum / tol.n_err.max(1) as f64).sqrt()
}

/// Coefficients of the continuous extension (dopri5.f, "PREPARE DENSE OUTPUT"):
/// r0 = x0, r1 = x1 - x0, r2 = h k1 - r1, r3 = r1 - h k7 - r2, r4 = h sum_j D_j k_j.
pub fn dense_coeffs(x0: &[f64], x1: &[f64], h: f64, k: &Stages, cont: &mut Stages) {
    let [r0, r1, r2, r3, r4] = cont.rows_mut::<CONT>();
    let k = rows::<STAGES>(k.all(), x0.len());
    for i in 0..x0.len() {
        let ydiff = x1[i] - x0[i];
        let bspl = h * k[0][i] - ydiff;
        r0[i] = x0[i];
        r1[i] = ydiff;
        r2[i] = bspl;
        r3[i] = ydiff - h * k[END][i] - bspl;
        let mut d = 0.0;
        for (j, &dj) in D.iter().enumerate() {
            if dj != 0.0 {
                d += dj * k[j][i];
            }
        }
        r4[i] = h * d;
    }
}

/// dopri5.f CONTD5: x(t0 + theta h) = r0 + theta (r1 + (1-theta) (r2 + theta (r3 + (1-theta) r4))).
pub fn dense_eval(cont: &Stages, theta: f64, out: &mut [f64]) {
    let th1 = 1.0 - theta;
    let [r0, r1, r2, r3, r4] = rows::<CONT>(cont.all(), cont.dim());
    for (i, o) in out.iter_mut().enumerate() {
        *o = r0[i] + theta * (r1[i] + th1 * (r2[i] + theta * (r3[i] + th1 * r4[i])));
    }
}

/// Dense weights b_j(theta) with x(t0 + theta h) = x0 + h sum_j b_j(theta) k_j (for tests).
#[cfg(test)]
pub fn dense_weights(theta: f64) -> [f64; STAGES] {
    use super::dopri5_coeffs::B;
    let th1 = 1.0 - theta;
    let mut w = [0.0; STAGES];
    for j in 0..STAGES {
        let e0 = if j == 0 { 1.0 } else { 0.0 };
        let e6 = if j == END { 1.0 } else { 0.0 };
        let r1 = B[j];
        let r2 = e0 - r1;
        let r3 = r1 - e6 - r2;
        w[j] = theta * (r1 + th1 * (r2 + theta * (r3 + th1 * D[j])));
    }
    w
}

#[cfg(test)]
mod tests {
    use super::super::dopri5_coeffs::B;
    use super::super::testutil::order_defect;
    use super::*;

    fn rows() -> Vec<&'static [f64]> {
        A.iter().map(|r| &r[..]).collect()
    }

    #[test]
    fn row_sums_equal_c() {
        for i in 0..STAGES {
            let s: f64 = A[i].iter().sum();
            assert!((s - C[i]).abs() < 1e-15, "row {i}");
        }
    }

    #[test]
    fn order_conditions() {
        let a = rows();
        assert!(order_defect(&a, &B, 5, 1.0) < 1e-13);
        assert!(order_defect(&a, &B, 6, 1.0) > 1e-4, "DOPRI5 must not be order 6");
        let bhat: Vec<f64> = B.iter().zip(&E).map(|(b, e)| b - e).collect();
        assert!(order_defect(&a, &bhat, 4, 1.0) < 1e-13);
        assert!(order_defect(&a, &bhat, 5, 1.0) > 1e-4);
    }

    #[test]
    fn dense_output_is_order_4() {
        let a = rows();
        for &th in &[0.1, 0.3, 0.5, 0.77, 1.0] {
            let w = dense_weights(th);
            assert!(order_defect(&a, &w, 4, th) < 1e-13, "theta {th}");
        }
        assert!(order_defect(&a, &dense_weights(0.5), 5, 0.5) > 1e-6);
    }
}
