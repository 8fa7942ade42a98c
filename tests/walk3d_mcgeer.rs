//! McGeer (1991), "Passive dynamic biped catalogue", Sec. 3: the roll mode's estimate (eqs.
//! 8-11) and the yaw amplitude (eq. 14) against the computed gaits of `mcgeer-3d`.

use ambler::gait::find_gaits;
use ambler::num::Options;
use ambler::walkers::McGeer3d;

/// Eq. 9 with the catalogue's m_leg = 0.4, m_T = 0.2, c = 0.6, r_gyr_y = 0.3: "so sigma is 1.10".
#[test]
fn eq9_sigma() {
    let w = McGeer3d::with(&[]).unwrap();
    let sigma = ((2.0 * 0.4 * 0.6 + 0.2) / (2.0 * 0.4 * (0.6 * 0.6 + 0.3 * 0.3) + 0.2f64)).sqrt();
    assert!((w.roll_sigma() - sigma).abs() < 1e-15);
    assert_eq!((w.roll_sigma() * 100.0).round() / 100.0, 1.10);
}

/// Eq. 11, `z ~ exp(sigma tau0)` at zero hip width, against the computed spiral multiplier.
/// McGeer finds the full model's spiral larger than the estimate (16 against 9.96, 24 against
/// 20.1) and blames an "anti-rolling-coin" effect of the swing leg's angular momentum; here
/// the estimate is 25.0 and the computed multiplier -23.5 (the sign from the mirror).
#[test]
fn eq11_spiral_at_zero_hip_width() {
    let w = McGeer3d::with(&[("w_hip", 0.0)]).unwrap();
    let found = find_gaits(&w, Options::default());
    let g = &found.gaits[0];
    let estimate = (w.roll_sigma() * g.period).exp();
    let spiral = g.modes[0].value;
    assert!(spiral.im == 0.0 && spiral.re < 0.0, "{spiral}");
    assert!(
        (spiral.re.abs() / estimate - 1.0).abs() < 0.1,
        "spiral {spiral} against exp(sigma tau0) = {estimate}"
    );
}

/// Eq. 14 against the computed start-of-step yaw at w_hip = 0.05: "this formula suggests
/// 0.58, which agrees fairly well with the amplitude of 0.64 actually calculated" (Fig. 5).
#[test]
fn eq14_yaw_amplitude() {
    let w = McGeer3d::with(&[("w_hip", 0.05)]).unwrap();
    let found = find_gaits(&w, Options::default());
    assert!(!found.gaits.is_empty(), "{:?}", found.failures);
    let g = &found.gaits[0];
    let x = g.fixed_point.state;
    let estimate = w.yaw_amplitude(g.period, -x[0]);
    assert!((x[2] / estimate - 1.0).abs() < 0.15, "yaw {} against eq. 14's {estimate}", x[2]);
}
