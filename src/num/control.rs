//! Step-size control of the embedded pairs: Hairer's controller (HNW I, (4.12)-(4.13)) with
//! the optional PI "Lund stabilization" (HNW II, Sec. IV.2; dopri5.f BETA), and the initial
//! step guess HINIT of dopri5.f / dop853.f (HNW I, Sec. II.4, "Starting step size").

use super::system::OdeSystem;

/// h_new = h / clamp(err^expo1 / errold^beta / safe, 1/fac_max, 1/fac_min).
#[derive(Clone, Copy, Debug)]
pub struct Controller {
    pub safe: f64,
    /// Smallest allowed ratio h_new / h (dopri5.f FAC1).
    pub fac_min: f64,
    /// Largest allowed ratio h_new / h (dopri5.f FAC2).
    pub fac_max: f64,
    pub beta: f64,
    /// 1/q - 0.75 beta for dopri5 (q = 5), 1/q - 0.2 beta for dop853 (q = 8).
    pub expo1: f64,
    facold: f64,
    last_rejected: bool,
}

impl Controller {
    /// dopri5.f defaults: SAFE 0.9, FAC1 0.2, FAC2 10, BETA 0.04.
    pub fn dopri5() -> Self {
        Self::new(0.9, 0.2, 10.0, 0.04, 0.2 - 0.04 * 0.75)
    }

    /// dop853.f defaults: SAFE 0.9, FAC1 0.333, FAC2 6, BETA 0.
    pub fn dop853() -> Self {
        Self::new(0.9, 0.333, 6.0, 0.0, 1.0 / 8.0)
    }

    /// ROS34PW2 ([`super::rosenbrock`]): the error estimate is of order 2, so `expo1 = 1/3`;
    /// SAFE 0.9, FAC1 0.2, FAC2 6.
    pub fn ros34pw2() -> Self {
        Self::new(0.9, 0.2, 6.0, 0.0, 1.0 / 3.0)
    }

    fn new(safe: f64, fac_min: f64, fac_max: f64, beta: f64, expo1: f64) -> Self {
        Controller { safe, fac_min, fac_max, beta, expo1, facold: 1e-4, last_rejected: false }
    }

    /// Forget the error history (after a restart).
    pub fn reset(&mut self) {
        self.facold = 1e-4;
        self.last_rejected = false;
    }

    /// |h_new| after accepting a step of size |h| with scaled error `err <= 1`.
    pub fn accepted(&mut self, err: f64, h: f64) -> f64 {
        let fac11 = err.powf(self.expo1);
        // dop853.f has no PI term (BETA = 0): errold^0 = 1 is not computed.
        let lund = if self.beta == 0.0 { fac11 } else { fac11 / self.facold.powf(self.beta) };
        let fac = (lund / self.safe).clamp(1.0 / self.fac_max, 1.0 / self.fac_min);
        let mut h_new = h / fac;
        self.facold = err.max(1e-4);
        if self.last_rejected {
            h_new = h_new.min(h);
        }
        self.last_rejected = false;
        h_new
    }

    /// |h_new| after rejecting a step of size |h| with scaled error `err > 1`.
    pub fn rejected(&mut self, err: f64, h: f64) -> f64 {
        self.last_rejected = true;
        let fac11 = err.powf(self.expo1);
        h / (1.0 / self.fac_min).min(fac11 / self.safe)
    }
}

/// Tolerances and limits that [`initial_step`] needs.
#[derive(Clone, Copy, Debug)]
pub struct StepLimits {
    pub atol: f64,
    pub rtol: f64,
    pub h_max: f64,
    /// Order of the propagated solution (dopri5.f IORD = 5, dop853.f IORD = 8).
    pub order: usize,
}

/// Hairer's HINIT: with d0 = ||x0||, d1 = ||f0||, h0 = 0.01 d0/d1, an explicit Euler step of
/// h0 gives d2 = ||f(t+h0, x0+h0 f0) - f0|| / h0, and h = min(100 h0, (0.01/max(d1,d2))^(1/q)).
/// Norms are over the first `n_err` components with sk = atol + rtol |x0|. Returns |h|;
/// `dir` is the integration direction (+1 or -1). Uses one evaluation of `sys`.
#[allow(clippy::too_many_arguments)]
pub fn initial_step<S: OdeSystem + ?Sized>(
    sys: &S,
    lim: StepLimits,
    n_err: usize,
    t: f64,
    x0: &[f64],
    f0: &[f64],
    dir: f64,
    scratch_x: &mut [f64],
    scratch_f: &mut [f64],
) -> f64 {
    let (mut dnf, mut dny) = (0.0, 0.0);
    for (&x, &f) in x0[..n_err].iter().zip(&f0[..n_err]) {
        let sk = lim.atol + lim.rtol * x.abs();
        dnf += (f / sk) * (f / sk);
        dny += (x / sk) * (x / sk);
    }
    let mut h = if dnf <= 1e-10 || dny <= 1e-10 { 1e-6 } else { (dny / dnf).sqrt() * 0.01 };
    h = h.min(lim.h_max);
    for ((y1, &x), &f) in scratch_x.iter_mut().zip(x0).zip(f0) {
        *y1 = x + dir * h * f;
    }
    sys.rhs(t + dir * h, scratch_x, scratch_f);
    let mut der2 = 0.0;
    for ((&f1, &f), &x) in scratch_f[..n_err].iter().zip(&f0[..n_err]).zip(&x0[..n_err]) {
        let sk = lim.atol + lim.rtol * x.abs();
        der2 += ((f1 - f) / sk) * ((f1 - f) / sk);
    }
    let der2 = der2.sqrt() / h;
    let der12 = der2.abs().max(dnf.sqrt());
    let h1 = if der12 <= 1e-15 || !der12.is_finite() {
        (h * 1e-3).max(1e-6)
    } else {
        (0.01 / der12).powf(1.0 / lim.order as f64)
    };
    (100.0 * h).min(h1).min(lim.h_max)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn controller_limits() {
        let mut c = Controller::dop853();
        assert_eq!(c.accepted(0.0, 1.0), 6.0);
        assert!((c.accepted(1e-30, 1.0) - 6.0).abs() < 1e-12);
        // err = 1 -> h * safe; rejection never shrinks by more than fac_min.
        let h = c.accepted(1.0, 1.0);
        assert!((h - 0.9).abs() < 1e-15);
        assert!((c.rejected(1e30, 1.0) - 0.333).abs() < 1e-15);
        // Right after a rejection the step may not grow.
        assert_eq!(c.accepted(1e-8, 1.0), 1.0);
        let mut d = Controller::dopri5();
        assert_eq!(d.accepted(0.0, 2.0), 20.0);
        assert!((d.rejected(1e30, 1.0) - 0.2).abs() < 1e-15);
    }

    struct Exp;
    impl OdeSystem for Exp {
        fn dim(&self) -> usize {
            1
        }
        fn rhs(&self, _t: f64, x: &[f64], dx: &mut [f64]) {
            dx[0] = -50.0 * x[0];
        }
    }

    #[test]
    fn hinit_scales_with_dynamics() {
        let lim = StepLimits { atol: 1e-8, rtol: 1e-8, h_max: f64::INFINITY, order: 5 };
        let (mut a, mut b) = ([0.0], [0.0]);
        let h = initial_step(&Exp, lim, 1, 0.0, &[1.0], &[-50.0], 1.0, &mut a, &mut b);
        // (0.01 / 50)^(1/5) = 0.18; bounded by 100 * 0.01/50.
        assert!(h > 1e-3 && h <= 0.02 + 1e-15, "{h}");
        let h2 = initial_step(
            &Exp,
            StepLimits { h_max: 1e-4, ..lim },
            1,
            0.0,
            &[1.0],
            &[-50.0],
            1.0,
            &mut a,
            &mut b,
        );
        assert_eq!(h2, 1e-4);
    }
}
