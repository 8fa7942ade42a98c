//! How gaits are named in text. A walker with two gaits names them after their periods
//! (McGeer's and Garcia's short- and long-period gaits); a walker with one calls it
//! [`ONLY_GAIT`], which reads as "the gait", never "the gait gait".

/// The name of a walker's only gait.
pub const ONLY_GAIT: &str = "gait";

/// A gait as a label: "long-period gait", or "gait" for a walker's only gait; a branch that
/// came from one ("long-period period-2") reads "long-period period-2 gait", "period-2 gait".
pub fn gait_label(name: &str) -> String {
    match name.strip_prefix(ONLY_GAIT) {
        Some("") => ONLY_GAIT.to_string(),
        Some(rest) if rest.starts_with(' ') => format!("{} gait", rest.trim_start()),
        _ => format!("{name} gait"),
    }
}

/// A gait in running text: "the long-period gait", or "the gait".
pub fn the_gait(name: &str) -> String {
    format!("the {}", gait_label(name))
}

/// The same, starting a sentence: "The long-period gait".
pub fn the_gait_capitalised(name: &str) -> String {
    format!("The {}", gait_label(name))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_single_gait_is_not_the_gait_gait() {
        assert_eq!(gait_label("gait"), "gait");
        assert_eq!(the_gait("gait"), "the gait");
        assert_eq!(the_gait_capitalised("gait"), "The gait");
        assert_eq!(gait_label("gait period-2"), "period-2 gait");
        assert_eq!(the_gait("long-period"), "the long-period gait");
        assert_eq!(gait_label("gait-1"), "gait-1 gait");
    }
}
