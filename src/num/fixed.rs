//! Fixed-step methods and simple interpolants: explicit Euler, the classical 4th-order
//! Runge-Kutta method (HNW I, Sec. II.1, Table 1.2), linear and cubic Hermite interpolation
//! (HNW I, Sec. II.6, (6.7)).

use super::rk::Stages;
use super::system::OdeSystem;

/// Explicit Euler: x_new = x + h k0 with k0 = f(t, x).
pub fn euler(h: f64, x: &[f64], k0: &[f64], x_new: &mut [f64]) {
    for ((xn, &xi), &f) in x_new.iter_mut().zip(x).zip(k0) {
        *xn = xi + h * f;
    }
}

/// Classical RK4 with k\[0\] = f(t, x) given: k2 = f(t + h/2, x + h/2 k1),
/// k3 = f(t + h/2, x + h/2 k2), k4 = f(t + h, x + h k3), x_new = x + h/6 (k1 + 2k2 + 2k3 + k4).
/// Uses 3 evaluations.
pub fn rk4<S: OdeSystem + ?Sized>(
    sys: &S,
    t: f64,
    h: f64,
    x: &[f64],
    k: &mut Stages,
    x_new: &mut [f64],
    ytmp: &mut [f64],
) {
    let half = 0.5 * h;
    for (j, (c, a)) in [(0.5, half), (0.5, half), (1.0, h)].into_iter().enumerate() {
        for ((y, &xi), &f) in ytmp.iter_mut().zip(x).zip(k.row(j)) {
            *y = xi + a * f;
        }
        sys.rhs(t + c * h, ytmp, k.row_mut(j + 1));
    }
    let h6 = h / 6.0;
    let (k0, k1, k2, k3) = (k.row(0), k.row(1), k.row(2), k.row(3));
    for (i, xn) in x_new.iter_mut().enumerate() {
        *xn = x[i] + h6 * (k0[i] + 2.0 * (k1[i] + k2[i]) + k3[i]);
    }
}

/// Linear interpolation (1 - theta) x0 + theta x1 of the first out.len() components.
pub fn linear(x0: &[f64], x1: &[f64], theta: f64, out: &mut [f64]) {
    for ((o, &a), &b) in out.iter_mut().zip(x0).zip(x1) {
        *o = a + theta * (b - a);
    }
}

/// Cubic Hermite interpolation on (x0, f0) and (x1, f1) over a step h (HNW I, (6.7)):
/// u(theta) = (1-theta) x0 + theta x1
///          + theta (theta-1) ((1-2 theta)(x1-x0) + (theta-1) h f0 + theta h f1).
pub fn hermite(x0: &[f64], f0: &[f64], x1: &[f64], f1: &[f64], h: f64, theta: f64, out: &mut [f64]) {
    let (a, b) = (theta * (theta - 1.0), 1.0 - 2.0 * theta);
    let n = out.len();
    let (x0, f0, x1, f1) = (&x0[..n], &f0[..n], &x1[..n], &f1[..n]);
    for (i, o) in out.iter_mut().enumerate() {
        let d = x1[i] - x0[i];
        *o = x0[i] + theta * d + a * (b * d + (theta - 1.0) * h * f0[i] + theta * h * f1[i]);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hermite_reproduces_cubics() {
        // p(t) = 1 + 2t - t^2 + 0.5 t^3 on [0.5, 2].
        let p = |t: f64| 1.0 + 2.0 * t - t * t + 0.5 * t * t * t;
        let dp = |t: f64| 2.0 - 2.0 * t + 1.5 * t * t;
        let (t0, h) = (0.5, 1.5);
        for i in 0..=10 {
            let th = i as f64 / 10.0;
            let mut out = [0.0];
            hermite(&[p(t0)], &[dp(t0)], &[p(t0 + h)], &[dp(t0 + h)], h, th, &mut out);
            assert!((out[0] - p(t0 + th * h)).abs() < 1e-14);
        }
        let mut out = [0.0; 1];
        linear(&[1.0, 9.0], &[3.0, 9.0], 0.25, &mut out);
        assert_eq!(out, [1.5]);
    }
}
