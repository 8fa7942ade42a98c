//! Failures of an integration.

/// Why an integration stopped.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(tag = "kind", rename_all = "kebab-case")]
pub enum NumError {
    /// The step size fell below what the floating-point resolution of t allows
    /// (HNW I, dopri5.f: 0.1 |h| <= |t| * uround), or too many rejections in a row.
    StepSizeTooSmall { t: f64, h: f64 },
    /// More than `max_steps` steps in one call (or one stride).
    TooManySteps { t: f64, max_steps: usize },
    /// The adaptive step fell below the smallest one allowed, `Options::h_min`.
    StepBelowMinimum { t: f64, h: f64, h_min: f64 },
    /// The state or the right-hand side became NaN or infinite.
    NonFinite { t: f64 },
}

impl std::fmt::Display for NumError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match *self {
            NumError::StepSizeTooSmall { t, h } => {
                write!(f, "step size too small at t = {t:e} (h = {h:e})")
            }
            NumError::TooManySteps { t, max_steps } => write!(
                f,
                "more than {max_steps} integrator steps needed (stopped at t = {t:e}); the cap is \
                 Options::max_steps (--max-steps on the command line)"
            ),
            NumError::StepBelowMinimum { t, h, h_min } => write!(
                f,
                "the step size fell to {h:e} at t = {t:e}, below the smallest allowed, {h_min:e} \
                 (Options::h_min): the motion is too fast for the time scale at these parameters"
            ),
            NumError::NonFinite { t } => {
                write!(f, "state or right-hand side not finite at t = {t:e}")
            }
        }
    }
}

impl std::error::Error for NumError {}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn messages_carry_values() {
        let s = NumError::StepSizeTooSmall { t: 1.5, h: 1e-20 }.to_string();
        assert!(s.contains("1.5e0") && s.contains("1e-20"), "{s}");
        let s = NumError::TooManySteps { t: 2.0, max_steps: 7 }.to_string();
        assert!(s.contains('7') && s.contains("2e0"), "{s}");
        let s = NumError::StepBelowMinimum { t: 1.0, h: 1e-14, h_min: 1e-12 }.to_string();
        assert!(s.contains("1e-14") && s.contains("1e-12") && s.contains("h_min"), "{s}");
        let s = NumError::NonFinite { t: 3.0 }.to_string();
        assert!(s.contains("3e0"), "{s}");
        let e: Box<dyn std::error::Error> = Box::new(NumError::NonFinite { t: 0.0 });
        assert!(!e.to_string().is_empty());
    }
}
