//! Faults come back as structured values: the integrator's own error inside a failed
//! stride's outcome, and each layer's error inside `AmblerError`, with the messages a user
//! reads.

use ambler::AmblerError;
use ambler::design::{DesignError, Quantity};
use ambler::export::{ExportError, mjcf};
use ambler::gait::{FixedStride, FixedStrideError, Roughness, StrideMap, TerrainError};
use ambler::hybrid::Outcome;
use ambler::num::{NumError, Options};
use ambler::walkers::{AnyWalker, SimplestWalker, Walker, build};

#[test]
fn a_stride_keeps_the_integrators_typed_error() {
    let w = SimplestWalker::with_slope(0.009).unwrap();
    let mut map = StrideMap::new(&w, Options { max_steps: 3, ..Options::default() });
    let failure = map.stride(&w.gait_seeds()[0]).unwrap_err();
    let Outcome::IntegratorFailed { step: 0, error: NumError::TooManySteps { t, max_steps: 3 } } = failure.0
    else {
        panic!("expected the integrator's step cap, got {:?}", failure.0)
    };
    assert!(t > 0.0 && t < 10.0, "stopped at t = {t}");
    // the outcome, written as JSON, reads back as the same value
    let json = serde_json::to_string(&failure.0).unwrap();
    assert!(
        json.contains("\"kind\":\"integrator-failed\"") && json.contains("\"kind\":\"too-many-steps\""),
        "{json}"
    );
    assert_eq!(serde_json::from_str::<Outcome>(&json).unwrap(), failure.0);
    assert!(failure.0.to_string().contains("more than 3 integrator steps"), "{}", failure.0);
}

#[test]
fn terrain_faults_name_the_value_and_range() {
    let e = Roughness::Normal { sd: 2.0 }.validate().unwrap_err();
    assert_eq!(
        e,
        AmblerError::Terrain(TerrainError::OutOfRange {
            what: "standard deviation",
            value: 2.0,
            unit: " rad",
            range: "[0, 1]"
        })
    );
    assert_eq!(e.to_string(), "terrain: standard deviation 2 rad is outside its valid range [0, 1]");
    let e = Roughness::Samples(Vec::<f64>::new().into()).validate().unwrap_err();
    assert_eq!(e, AmblerError::Terrain(TerrainError::NoSamples));
}

#[test]
fn design_faults_are_variants() {
    assert_eq!(Quantity::parse("basin").unwrap_err(), AmblerError::Design(DesignError::BasinNotOffered));
    let e = Quantity::parse("mfpt:2").unwrap_err();
    assert_eq!(
        e,
        AmblerError::Design(DesignError::SpreadOutOfRange { text: "mfpt:2".into(), value: "2".into() })
    );
    assert_eq!(
        e.to_string(),
        "design search: 'mfpt:2': standard deviation 2 is outside its valid range (0, 1] rad"
    );
}

#[test]
fn fixed_stride_faults_are_variants() {
    let w = SimplestWalker::with_slope(0.009).unwrap();
    let e = FixedStride::parse(&w, "theta", "slope").unwrap_err();
    assert!(matches!(e, AmblerError::FixedStride(FixedStrideError::NotAssignment { .. })), "{e:?}");
    let e = FixedStride::parse(&w, "theta=0", "slope").unwrap_err();
    assert!(matches!(e, AmblerError::FixedStride(FixedStrideError::ZeroStride { value: 0.0, .. })), "{e:?}");
    let e = FixedStride::parse(&w, "theta=0.2", "mass").unwrap_err();
    assert!(
        e.to_string().contains("--solve: model 'simplest' has no parameter 'mass'; its parameters are: "),
        "{e}"
    );
}

#[test]
fn export_faults_are_variants() {
    let AnyWalker::Mech6(w) = build("torso", &[]).unwrap() else { panic!("torso is 6-dimensional") };
    let e = mjcf(&w, &w.gait_seeds()[0], "x").unwrap_err();
    assert_eq!(
        e,
        AmblerError::Export(ExportError::Actuated {
            model: "torso".into(),
            actuator: "a torso held by a PD torque"
        })
    );
}
