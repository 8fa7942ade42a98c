//! Built-in walkers by name, as their own types, for the tests of walker files.

use ambler::walkers::{AnyWalker, CompassGait, MechWalker, build};

pub fn sets(set: &[&str]) -> Vec<String> {
    set.iter().map(|s| s.to_string()).collect()
}

pub fn walker4(name: &str, set: &[&str]) -> MechWalker<4> {
    match build(name, &sets(set)).unwrap() {
        AnyWalker::Mech4(w) => w,
        _ => panic!("{name} is 4-dimensional"),
    }
}

pub fn walker6(name: &str, set: &[&str]) -> MechWalker<6> {
    match build(name, &sets(set)).unwrap() {
        AnyWalker::Mech6(w) => w,
        _ => panic!("{name} is 6-dimensional"),
    }
}

pub fn compass(set: &[&str]) -> CompassGait {
    match build("compass", &sets(set)).unwrap() {
        AnyWalker::Compass(w) => w,
        _ => panic!("compass is the closed form"),
    }
}
