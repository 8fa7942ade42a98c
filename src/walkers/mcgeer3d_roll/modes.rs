//! Names for the roll-spring biped's multipliers, by the part of the state its eigenvector
//! lies in: `sagittal` (theta_C, theta_F and their rates), `lateral` (roll, yaw, and the
//! stance leg's rates about its axis and fore/aft) and `roll-spring` (the hip roll angles and
//! rates).

use nalgebra::Complex;

/// The state's parts, by index, with their names.
const PARTS: [(&str, [usize; 4]); 3] =
    [("sagittal", [0, 3, 6, 7]), ("lateral", [1, 2, 4, 5]), ("roll-spring", [8, 9, 10, 11])];

/// A part whose share of the eigenvector's squared norm is below this is left out of its name.
const SHARE: f64 = 0.1;

/// `section` for the zero multiplier; otherwise the parts that carry at least a tenth of the
/// eigenvector's squared norm, largest first, joined by `+` (`lateral+roll-spring`).
pub fn mode_name(z: Complex<f64>, v: &[Complex<f64>]) -> String {
    if z.norm() < 1e-9 {
        return "section".into();
    }
    let mut shares: Vec<(&str, f64)> =
        PARTS.iter().map(|(name, idx)| (*name, idx.iter().map(|&i| v[i].norm_sqr()).sum::<f64>())).collect();
    let total: f64 = shares.iter().map(|s| s.1).sum();
    shares.sort_by(|a, b| b.1.total_cmp(&a.1));
    let names: Vec<&str> = shares.iter().filter(|s| s.1 >= SHARE * total).map(|s| s.0).collect();
    names.join("+")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_follow_the_eigenvector() {
        let one = Complex::new(1.0, 0.0);
        let zero = Complex::new(0.0, 0.0);
        let mut v = [zero; 12];
        v[0] = one;
        assert_eq!(mode_name(Complex::new(0.5, 0.0), &v), "sagittal");
        v[9] = Complex::new(0.0, 2.0);
        assert_eq!(mode_name(Complex::new(0.5, 0.1), &v), "roll-spring+sagittal");
        assert_eq!(mode_name(Complex::new(0.0, 0.0), &v), "section");
    }
}
