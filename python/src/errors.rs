//! Library errors as Python exceptions: the classes live in `ambler/_errors.py` (so that a
//! bad parameter is both an `AmblerError` and a `ValueError`), the messages are the library's.

use ambler::AmblerError;
use ambler::design::DesignError;
use pyo3::prelude::*;
use pyo3::types::PyType;

/// An exception of class `name` from `ambler._errors` with `message`.
fn raise(name: &'static str, message: String) -> PyErr {
    Python::attach(|py| {
        let class = py
            .import("ambler._errors")
            .and_then(|m| m.getattr(name))
            .and_then(|c| c.cast_into::<PyType>().map_err(PyErr::from));
        match class {
            Ok(c) => PyErr::from_type(c, message),
            Err(e) => e,
        }
    })
}

/// A bad input: a parameter, a range, a state variable, a walker file.
pub fn parameter(message: String) -> PyErr {
    raise("ParameterError", message)
}

/// A walker file that cannot be read.
pub fn walker_file(message: String) -> PyErr {
    raise("WalkerFileError", message)
}

/// A motion-capture file that cannot be read, or is not what it should be.
pub fn trial_file(message: String) -> PyErr {
    raise("TrialFileError", message)
}

/// A computation that could not be done (no gait, a failed stride, no convergence).
pub fn computation(message: String) -> PyErr {
    raise("ComputationError", message)
}

/// The exception for a library error: inputs are [`parameter`] errors, the rest
/// [`computation`] errors.
pub fn from_ambler(e: AmblerError) -> PyErr {
    use AmblerError::*;
    let message = e.to_string();
    match e {
        UnknownModel { .. }
        | UnknownParameter { .. }
        | BadAssignment { .. }
        | BadNumber { .. }
        | OutOfRange { .. }
        | NotAnAngle { .. }
        | NotAnInteger { .. }
        | Subnormal { .. }
        | Ballistic(_)
        | FixedStride(_)
        | Tree(_)
        | Massless { .. }
        | PassiveStepOutOfRange { .. }
        | LegLengthMismatch { .. }
        | ExclusiveParameters { .. }
        | ActuatorNotTaken { .. }
        | EmptyRange { .. }
        | LogRangeNotPositive { .. }
        | StateSizeMismatch { .. }
        | MatrixShape { .. }
        | SingularMatrix { .. }
        | NoControlInput
        | RepeatedControlInput { .. }
        | UnknownStateVariable { .. }
        | MissingStateVariables { .. }
        | BadFoothold { .. }
        | Terrain(_)
        | Export(_)
        | UnsupportedStateSize { .. }
        | AssignmentInvalidates { .. }
        | BadGrid { .. }
        | BadAxis { .. }
        | WalkerFile { .. } => parameter(message),
        Design(DesignError::NoTangent | DesignError::Gradient { .. } | DesignError::NelderMead { .. }) => {
            computation(message)
        }
        Design(_) => parameter(message),
        WalkerFileUnreadable { .. } => walker_file(message),
        _ => computation(message),
    }
}
