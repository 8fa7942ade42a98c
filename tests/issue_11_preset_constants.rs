//! Every preset walker file's numbers against its source, each written as the source gives it
//! (issue 11, item 1): a constant typed as a decimal that drifted from its source's expression
//! (`0.050364161374736` for `asin(7.25/144)`) fails here.

use ambler::walkers::{FILE_MODELS, Walker, build};
use ambler::with_walker;

/// The preset's default parameters, by name.
fn defaults(model: &str) -> Vec<(String, f64)> {
    let w = build(model, &[]).unwrap_or_else(|e| panic!("{model}: {e}"));
    with_walker!(&w, w => w.params().pairs().into_iter().map(|(n, v)| (n.to_string(), v)).collect())
}

/// Checks that `model` has exactly the parameters `expected` (name, value from the source),
/// equal to the last bit: the file must write the source's number or expression.
fn assert_source(model: &str, expected: &[(&str, f64)]) {
    let got = defaults(model);
    for (name, want) in expected {
        let (_, v) = got.iter().find(|(n, _)| n == name).unwrap_or_else(|| panic!("{model} has no {name}"));
        assert_eq!(*v, *want, "{model}: {name} = {v}, its source gives {want}");
    }
    for (name, _) in &got {
        assert!(
            expected.iter().any(|(n, _)| n == name),
            "{model}: parameter {name} is not checked against a source"
        );
    }
}

#[test]
fn chen_kneed_has_the_thesis_table_3_1() {
    // Hsu Chen 2007, MIT M.Eng. thesis, Table 3.1: masses [kg], lengths [m], slope asin(7.25/144)
    // (a ramp rising 7.25 in over 144 in). The thesis gives no g; 9.8 m/s^2.
    assert_source(
        "chen-kneed",
        &[
            ("mh", 0.5),
            ("mt", 0.5),
            ("ms", 0.05),
            ("a1", 0.375),
            ("b1", 0.125),
            ("a2", 0.175),
            ("b2", 0.325),
            ("g", 9.8),
            ("slope", (7.25f64 / 144.0).asin()),
            ("pushoff", 0.0),
            ("pushoff_angle", 0.0),
        ],
    );
}

#[test]
fn compass_file_has_goswami_1998() {
    // Goswami, Thuilot & Espiau 1998, Sec. 3: m = 5 kg, mh = 10 kg, a = b = 0.5 m, slope 3 deg.
    assert_source(
        "compass-file",
        &[
            ("m", 5.0),
            ("mh", 10.0),
            ("a", 0.5),
            ("b", 0.5),
            ("g", 9.81),
            ("slope", 3f64.to_radians()),
            ("pushoff", 0.0),
            ("pushoff_angle", 0.0),
        ],
    );
}

#[test]
fn guilan_kneed_has_seed_002_table_2() {
    // Seed 002, Table 2: l_t 0.35, w_t 0, m_t 2.4443, r_t 0.0995, c_t 0.091; l_s 0.45,
    // m_s 1.015, r_s 0.197, c_s 0.17, w_s 0.03 (taken aft: -0.03, docs/walker-files.md);
    // R 0.2, slope 0.036 rad, g 9.81. No hip mass in the table (0).
    assert_source(
        "guilan-kneed",
        &[
            ("mh", 0.0),
            ("mt", 2.4443),
            ("rt", 0.0995),
            ("lt", 0.35),
            ("ct", 0.091),
            ("wt", 0.0),
            ("ms", 1.015),
            ("rs", 0.197),
            ("ls", 0.45),
            ("cs", 0.17),
            ("ws", -0.03),
            ("R", 0.2),
            ("g", 9.81),
            ("slope", 0.036),
        ],
    );
}

#[test]
fn mcgeer_kneed_has_mcgeer_1990_knees() {
    // McGeer 1990, "Passive walking with knees": thigh m 0.1, r_gyr 0.135, l 0.46, c 0.20,
    // w 0; shank m 0.062, r_gyr 0.186, l 0.54, c 0.24, w 0.01; R 0.2; slope 0.0456. The feet's
    // forward offset d is not printed (McGeer 1991 Sec. 2: "displaced forward"); 0.04 here.
    assert_source(
        "mcgeer-kneed",
        &[
            ("mt", 0.1),
            ("rt", 0.135),
            ("lt", 0.46),
            ("ct", 0.20),
            ("wt", 0.0),
            ("ms", 0.062),
            ("rs", 0.186),
            ("ls", 0.54),
            ("cs", 0.24),
            ("ws", 0.01),
            ("R", 0.2),
            ("d", 0.04),
            ("ek", 0.0),
            ("slope", 0.0456),
            ("pushoff", 0.0),
            ("pushoff_angle", 0.0),
        ],
    );
}

#[test]
fn torso_has_mcgeer_1991_anthropomorphic_torso() {
    // McGeer 1991, "Passive dynamic biped catalogue", Sec. 4 after eq. 19: "anthropomorphic
    // values of m_T = 0.7 and c_T = 0.3". The legs, feet and gains are chosen (Fig. 4 gives none).
    assert_source(
        "torso",
        &[
            ("mT", 0.7),
            ("cT", 0.3),
            ("rT", 0.2),
            ("m", 0.15),
            ("c", 0.4),
            ("r", 0.3),
            ("R", 0.3),
            ("kp", 5.0),
            ("kd", 1.0),
            ("beta", 0.0),
            ("slope", 0.02),
        ],
    );
}

#[test]
fn roundfoot_has_the_cornell_round_foot_walker() {
    // Garcia et al. (round feet), Bhounsule 2014: M = 1, m = 0.5, I = 0.02, l = 1, c = 0.5,
    // w = 0, R = 0.2, g = 1, slope 0.01 (scaled units).
    let walker =
        [("M", 1.0), ("m", 0.5), ("I", 0.02), ("l", 1.0), ("c", 0.5), ("w", 0.0), ("R", 0.2), ("g", 1.0)];
    let mut passive = walker.to_vec();
    passive.extend([("slope", 0.01), ("pushoff", 0.0), ("pushoff_angle", 0.0)]);
    assert_source("roundfoot", &passive);
    // the same walker on level ground under Asano's energy constraint (seed 000 Sec. II.B)
    let mut level = walker.to_vec();
    level.extend([("slope", 0.0), ("virtual_slope", 0.01), ("u_max", 0.5)]);
    assert_source("roundfoot-level", &level);
}

#[test]
fn mcgeer_arc_states_its_values_are_representative() {
    // McGeer's machine's mass properties are not printed (McGeer 1991, Table 1 gives only the
    // modes): the file's values are representative ones, and its header says so.
    assert_source(
        "mcgeer-arc",
        &[
            ("M", 0.0),
            ("m", 0.5),
            ("r", 0.3),
            ("l", 1.0),
            ("c", 0.4),
            ("w", 0.0),
            ("R", 0.3),
            ("g", 1.0),
            ("slope", 0.025),
            ("pushoff", 0.0),
            ("pushoff_angle", 0.0),
        ],
    );
    let text = FILE_MODELS.iter().find(|(n, _)| *n == "mcgeer-arc").unwrap().1;
    assert!(text.contains("representative"), "mcgeer-arc.toml must say its values are representative");
}

#[test]
fn mcgeer_table1_is_on_a_two_and_a_half_percent_slope_with_fitted_mass_properties() {
    // McGeer 1991, Table 1: a 2.5% slope (rise over run: atan(0.025)); c, r and R are fitted
    // to the table's long-period eigenvalues (tests/issue_11_mcgeer_table1.rs checks the fit)
    assert_source(
        "mcgeer-table1",
        &[
            ("M", 0.0),
            ("m", 0.5),
            ("r", 0.35477),
            ("l", 1.0),
            ("c", 0.45437),
            ("w", 0.0),
            ("R", 0.52047),
            ("g", 1.0),
            ("slope", 0.025f64.atan()),
            ("pushoff", 0.0),
            ("pushoff_angle", 0.0),
        ],
    );
}

#[test]
fn simplest_file_is_garcia_1998_with_a_small_foot_mass() {
    // Garcia, Chatterjee, Ruina & Coleman 1998: slope 0.009, foot mass beta -> 0 (1e-6 here)
    assert_source("simplest-file", &[("beta", 1e-6), ("slope", 0.009)]);
}

#[test]
fn every_preset_is_checked_here() {
    let checked = [
        "chen-kneed",
        "compass-file",
        "guilan-kneed",
        "mcgeer-kneed",
        "torso",
        "roundfoot",
        "roundfoot-level",
        "mcgeer-arc",
        "mcgeer-table1",
        "simplest-file",
    ];
    for (name, _) in FILE_MODELS {
        assert!(checked.contains(name), "preset {name} has no test against its source");
    }
}
