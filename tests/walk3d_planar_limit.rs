//! Issue 16: McGeer's 3-D biped with no hip width and no lateral offsets walks the planar
//! gait. Its sagittal part equals the compass gait's (Goswami et al. 1998) with the same
//! masses (legs of point masses: `r_gyr_z = 0`, `dy = 0`), its lateral part is zero, its
//! multipliers contain the planar ones, and the lateral ones include McGeer's spiral mode
//! (Sec. 3: "in the lateral plane the model behaves more or less as inverted pendulum").

use ambler::gait::{NewtonOptions, StrideMap, find_gaits, fixed_point, gait_from_fixed_point};
use ambler::num::Options;
use ambler::walkers::{AnyWalker, McGeer3d, build};

const SLOPE: f64 = 0.031_989_084_039_315_11;

#[test]
fn slope_is_fig5s() {
    assert_eq!(SLOPE, 0.032f64.atan());
}

#[test]
fn zero_hip_width_gives_the_compass_gait() {
    let opts = Options { rtol: 1e-13, atol: 1e-13, ..Options::default() };
    let w3 = McGeer3d::with(&[("w_hip", 0.0), ("dy", 0.0), ("dz", 0.0), ("r_gyr_z", 0.0), ("slope", SLOPE)])
        .unwrap();
    let args: Vec<String> = ["m=0.4", "mh=0.2", "a=0.6", "b=0.4", "g=1", &format!("slope={SLOPE}")]
        .iter()
        .map(|s| s.to_string())
        .collect();
    let AnyWalker::Compass(planar) = build("compass", &args).unwrap() else { unreachable!() };
    let g3 = find_gaits(&w3, opts);
    let g2 = find_gaits(&planar, opts);
    assert!(!g2.gaits.is_empty(), "{:?}", g2.failures);
    assert!(!g3.gaits.is_empty(), "{:?}", g3.failures);
    let mut map = StrideMap::new(&w3, opts);
    for p in &g2.gaits {
        // Newton's method on the 3-D stride function from the planar gait
        let x = p.fixed_point.state;
        let start = [x[0] - SLOPE, 0.0, 0.0, x[1] - SLOPE, 0.0, 0.0, x[2], x[3]];
        let fp = fixed_point(&mut map, &start, &NewtonOptions::default()).unwrap();
        let q = &gait_from_fixed_point(&w3, p.name.clone(), fp).unwrap();
        let (x2, x3) = (p.fixed_point.state, q.fixed_point.state);
        // compass angles are from the vertical, the 3-D walker's from the slope normal
        let sagittal = [x3[0] + SLOPE, x3[3] + SLOPE, x3[6], x3[7]];
        for k in 0..4 {
            assert!((sagittal[k] - x2[k]).abs() < 1e-10, "{}: {sagittal:?} vs {x2:?}", p.name);
        }
        for k in [1, 2, 4, 5] {
            assert!(x3[k].abs() < 1e-12, "lateral {k}: {}", x3[k]);
        }
        assert!((q.period - p.period).abs() < 1e-10);
        for m in &p.modes {
            let near = q.modes.iter().map(|n| (n.value - m.value).norm()).fold(f64::INFINITY, f64::min);
            assert!(near < 1e-7, "planar multiplier {} not among the 3-D ones", m.value);
        }
        // the spiral: a real lateral multiplier far outside the unit circle; negative because
        // the stride function reflects the state, so a turn that keeps its sense alternates
        let spiral = q
            .modes
            .iter()
            .map(|n| n.value)
            .filter(|z| z.im == 0.0)
            .fold(0.0f64, |a, z| if z.re.abs() > a.abs() { z.re } else { a });
        assert!(spiral < -5.0, "largest real multiplier {spiral}");
        assert!(p.modes.iter().all(|m| (m.value.re - spiral).abs() > 1.0), "the spiral is not a planar mode");
    }
}
