//! The `mcgeer-table1` preset against McGeer 1991 ("Passive dynamic biped catalogue"), Table 1:
//! the straight-legged machine on a 2.5% slope (issue 11, item 3). Its mass properties were
//! fitted to the long-period column, so that column is a check of the fit and of the mode
//! names; the short-period column is not fitted, and only its structure is checked (one
//! strongly unstable totter mode).

use ambler::gait::{Gait, find_gaits};
use ambler::num::Options;
use ambler::walkers::{Walker, build};
use ambler::with_walker;

/// The eigenvalues (real parts, section eigenvalue dropped) with their names, largest first.
fn modes<W: Walker<4>>(w: &W, g: &Gait<4>) -> Vec<(f64, f64, String)> {
    let pairs: Vec<_> = g.modes.iter().map(|m| (m.value, m.vector.as_slice())).collect();
    let names = w.eigen_names(&pairs);
    g.modes
        .iter()
        .zip(names)
        .filter(|(_, n)| n != "section")
        .map(|(m, n)| (m.value.re, m.value.im, n))
        .collect()
}

#[test]
fn the_long_period_gait_has_table_1s_modes_and_names() {
    let any = build("mcgeer-table1", &[]).unwrap();
    let ambler::walkers::AnyWalker::Mech4(w) = &any else { panic!("a 4-state walker") };
    let search = find_gaits(w, Options::default());
    let long = search.gaits.iter().find(|g| g.name == "long-period").expect("long-period gait");
    // Table 1, long-period gait: speed 0.692, swing -0.050, totter -0.825 (three decimals)
    let table = [("speed", 0.692), ("swing", -0.050), ("totter", -0.825)];
    let got = modes(w, long);
    assert_eq!(got.len(), 3, "{got:?}");
    for (name, z) in table {
        let (re, im, _) =
            got.iter().find(|(_, _, n)| n == name).unwrap_or_else(|| panic!("no {name}: {got:?}"));
        assert!(im.abs() < 1e-12 && (re - z).abs() < 5e-4, "{name}: {re} {im}i against {z}");
    }
    assert!(long.modes.iter().all(|m| m.value.norm() < 1.0), "stable in all three modes");
}

#[test]
fn the_short_period_gaits_unstable_mode_is_totter() {
    // Table 1, short-period gait: "its totter mode is strongly unstable" (9.606)
    let any = build("mcgeer-table1", &[]).unwrap();
    with_walker!(&any, w => {
        let search = find_gaits(w, Options::default());
        let short = search.gaits.iter().find(|g| g.name == "short-period").expect("short-period gait");
        let pairs: Vec<_> = short.modes.iter().map(|m| (m.value, m.vector.as_slice())).collect();
        let names = w.eigen_names(&pairs);
        let worst = (0..short.modes.len())
            .max_by(|&a, &b| short.modes[a].value.norm().total_cmp(&short.modes[b].value.norm()))
            .unwrap();
        assert!(short.modes[worst].value.norm() > 2.0, "strongly unstable: {:?}", short.modes[worst].value);
        assert_eq!(names[worst], "totter", "{names:?}");
    });
}
