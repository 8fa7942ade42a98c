//! DOP853 step, combined 5th/3rd-order error estimate and 7th-order dense output
//! (HNW I, Sec. II.5 and II.6; dop853.f, with CONTD8).

use super::dop853_coeffs::{A, B, BHH1, BHH2, BHH3, C, D, ER, STAGES, STEP_STAGES};
use super::rk::{Stages, Tol, column_sum, cut, first, inv_scale, linear_combination, rows, stage_value};
use super::system::OdeSystem;

/// Index of f(t + h, x_new) in `k`.
pub const END: usize = STEP_STAGES;
/// Right-hand side evaluations of one trial step (k\[0\] given).
pub const EVALS_PER_STEP: usize = STEP_STAGES - 1;
/// Extra evaluations for the dense output of one step.
pub const EVALS_DENSE: usize = STAGES - STEP_STAGES - 1;
/// Number of dense-output coefficient vectors.
pub const CONT: usize = 8;

/// Stage `i` of the tableau: `k_i = f(t + c_i h, x + h sum_{j<i} a_ij k_j)`, its sum over a
/// constant number of terms (`ytmp` receives the stage value); `k` holds every row.
macro_rules! stages {
    ($sys:expr, $t:expr, $h:expr, $x:expr, $k:expr, $ytmp:expr; $($i:literal)+) => {$({
        let (done, rest) = $k.split_at_mut($i);
        stage_value::<$i, _>($ytmp, $x, $h, first::<$i, STAGES>(&A[$i]), done);
        $sys.rhs($t + C[$i] * $h, $ytmp, rest[0]);
    })+};
}

/// One trial step of size h from (t, x) with k\[0\] = f(t, x): fills k[1..=11] and `x_new`,
/// using `inc` as scratch (it holds sum_j B_j k_j on return). Returns dop853.f's error
/// err = |h| E5^2 / sqrt(n (E5^2 + 0.01 E3^2)), E5^2 = sum_i (sum_j ER_j k_ji / sk_i)^2,
/// E3^2 = sum_i ((sum_j B_j k_ji - BHH1 k1i - BHH2 k9i - BHH3 k12i) / sk_i)^2,
/// over the first `tol.n_err` components.
#[allow(clippy::too_many_arguments)]
pub fn attempt<S: OdeSystem + ?Sized>(
    sys: &S,
    t: f64,
    h: f64,
    x: &[f64],
    k: &mut Stages,
    x_new: &mut [f64],
    inc: &mut [f64],
    tol: Tol,
) -> f64 {
    let mut k = k.rows_mut::<STAGES>();
    stages!(sys, t, h, x, k, inc; 1 2 3 4 5 6 7 8 9 10 11);
    let n = x.len();
    linear_combination::<STEP_STAGES, _>(inc, first(&B), &k);
    for ((xn, &xi), &d) in x_new.iter_mut().zip(x).zip(inc.iter()) {
        *xn = xi + h * d;
    }
    let kr = cut::<STEP_STAGES, _>(&k, n);
    let (mut err5, mut err3) = (0.0, 0.0);
    for i in 0..tol.n_err {
        let sk = inv_scale(tol.atol, tol.rtol, x[i], x_new[i]);
        let e3 = inc[i] - BHH1 * kr[0][i] - BHH2 * kr[8][i] - BHH3 * kr[11][i];
        // (dop853.f adds the terms to 0: the same value, up to the sign of a zero, squared)
        let e5 = column_sum(&ER, &kr, i);
        err3 += (e3 * sk) * (e3 * sk);
        err5 += (e5 * sk) * (e5 * sk);
    }
    let mut deno = err5 + 0.01 * err3;
    if deno <= 0.0 {
        deno = 1.0;
    }
    h.abs() * err5 * (1.0 / (tol.n_err.max(1) as f64 * deno)).sqrt()
}

/// After acceptance: k\[12\] = f(t_new, x_new) (first stage of the next step, used by the
/// dense output).
pub fn finish<S: OdeSystem + ?Sized>(sys: &S, t_new: f64, x_new: &[f64], k: &mut Stages) {
    sys.rhs(t_new, x_new, k.row_mut(END));
}

/// The three extra stages k[13..=15] (dop853.f) and the coefficients of CONTD8:
/// r0 = x0, r1 = x1 - x0, r2 = h k1 - r1, r3 = r1 - h k13 - r2, r_{4+m} = h sum_j D\[m\]\[j\] k_j.
/// `ytmp` is scratch. Uses [`EVALS_DENSE`] evaluations of `sys`.
#[allow(clippy::too_many_arguments)]
pub fn dense_coeffs<S: OdeSystem + ?Sized>(
    sys: &S,
    t0: f64,
    h: f64,
    x0: &[f64],
    x1: &[f64],
    k: &mut Stages,
    ytmp: &mut [f64],
    cont: &mut Stages,
) {
    let mut k = k.rows_mut::<STAGES>();
    stages!(sys, t0, h, x0, k, ytmp; 13 14 15);
    let n = x0.len();
    let (k0, kend) = (&k[0][..n], &k[END][..n]);
    let [r0, r1, r2, r3, rest @ ..] = cont.rows_mut::<CONT>();
    for i in 0..n {
        let ydiff = x1[i] - x0[i];
        let bspl = h * k0[i] - ydiff;
        r0[i] = x0[i];
        r1[i] = ydiff;
        r2[i] = bspl;
        r3[i] = ydiff - h * kend[i] - bspl;
    }
    // written out a row of D at a time, so that each row is a constant in its sums
    macro_rules! dense_rows {
        ($($m:literal)+) => {$({
            let r = &mut *rest[$m];
            linear_combination::<STAGES, _>(r, &D[$m], &k);
            for v in r.iter_mut() {
                *v *= h;
            }
        })+};
    }
    dense_rows!(0 1 2 3);
}

/// dop853.f CONTD8: with s = theta, s1 = 1 - theta,
/// x = r0 + s (r1 + s1 (r2 + s (r3 + s1 (r4 + s (r5 + s1 (r6 + s r7)))))).
pub fn dense_eval(cont: &Stages, theta: f64, out: &mut [f64]) {
    let s = theta;
    let s1 = 1.0 - theta;
    let n = out.len();
    let [r0, r1, r2, r3, r4, r5, r6, r7] = rows::<CONT>(cont.all(), cont.dim());
    let (r0, r1, r2, r3) = (&r0[..n], &r1[..n], &r2[..n], &r3[..n]);
    let (r4, r5, r6, r7) = (&r4[..n], &r5[..n], &r6[..n], &r7[..n]);
    for (i, o) in out.iter_mut().enumerate() {
        *o = r0[i]
            + s * (r1[i]
                + s1 * (r2[i] + s * (r3[i] + s1 * (r4[i] + s * (r5[i] + s1 * (r6[i] + s * r7[i]))))));
    }
}

/// Dense weights b_j(theta) with x(t0 + theta h) = x0 + h sum_j b_j(theta) k_j (for tests).
#[cfg(test)]
pub fn dense_weights(theta: f64) -> [f64; STAGES] {
    let s = theta;
    let s1 = 1.0 - theta;
    let mut w = [0.0; STAGES];
    for j in 0..STAGES {
        let e0 = if j == 0 { 1.0 } else { 0.0 };
        let e12 = if j == END { 1.0 } else { 0.0 };
        let r1 = B[j];
        let r2 = e0 - r1;
        let r3 = r1 - e12 - r2;
        let r = [D[0][j], D[1][j], D[2][j], D[3][j]];
        w[j] = s * (r1 + s1 * (r2 + s * (r3 + s1 * (r[0] + s * (r[1] + s1 * (r[2] + s * r[3]))))));
    }
    w
}

#[cfg(test)]
mod tests {
    use super::super::testutil::order_defect;
    use super::*;

    fn rows() -> Vec<&'static [f64]> {
        A.iter().map(|r| &r[..]).collect()
    }

    #[test]
    fn row_sums_equal_c() {
        for i in 0..STAGES {
            let s: f64 = A[i].iter().sum();
            assert!((s - C[i]).abs() < 1e-14, "row {i}: {s} vs {}", C[i]);
        }
    }

    #[test]
    fn order_8_conditions_all_200_trees() {
        let a = rows();
        let d = order_defect(&a, &B, 8, 1.0);
        assert!(d < 1e-12, "defect {d:e}");
        assert!(order_defect(&a, &B, 9, 1.0) > 1e-6, "DOP853 is not order 9");
    }

    #[test]
    fn embedded_orders_5_and_3() {
        let a = rows();
        let mut b5 = B;
        for (b, e) in b5.iter_mut().zip(&ER) {
            *b -= e;
        }
        assert!(order_defect(&a, &b5, 5, 1.0) < 1e-12);
        assert!(order_defect(&a, &b5, 6, 1.0) > 1e-6);
        let mut b3 = [0.0; STAGES];
        b3[0] = BHH1;
        b3[8] = BHH2;
        b3[11] = BHH3;
        let d3 = order_defect(&a, &b3, 3, 1.0);
        assert!(d3 < 1e-13, "{d3:e}");
        assert!(order_defect(&a, &b3, 4, 1.0) > 1e-6);
    }

    #[test]
    fn dense_output_is_order_7() {
        let a = rows();
        for &th in &[0.0, 0.13, 0.5, 0.71, 0.95, 1.0] {
            let w = dense_weights(th);
            let d = order_defect(&a, &w, 7, th);
            assert!(d < 1e-11, "theta {th}: {d:e}");
        }
        assert!(order_defect(&a, &dense_weights(0.4), 8, 0.4) > 1e-8);
    }

    #[test]
    fn swapped_parity_fails_order_conditions() {
        // The parity theta <-> 1 - theta inside the CONTD8 Horner scheme matters: swapping
        // it must break the conditions (a wrong interpolant of this kind gives ~1e-6 errors).
        let a = rows();
        let th = 0.3;
        let (s, s1) = (1.0 - th, th);
        let mut w = [0.0; STAGES];
        for (j, wj) in w.iter_mut().enumerate() {
            let e0 = if j == 0 { 1.0 } else { 0.0 };
            let e12 = if j == END { 1.0 } else { 0.0 };
            let (r1, r2) = (B[j], e0 - B[j]);
            let r3 = r1 - e12 - r2;
            let r = [D[0][j], D[1][j], D[2][j], D[3][j]];
            *wj = th * (r1 + s1 * (r2 + s * (r3 + s1 * (r[0] + s * (r[1] + s1 * (r[2] + s * r[3]))))));
        }
        assert!(order_defect(&a, &w, 7, th) > 1e-6);
    }
}
