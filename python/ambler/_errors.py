"""Ambler's exceptions. Messages are the library's and the command line's."""


class AmblerError(Exception):
    """Base class of every error Ambler raises."""


class ParameterError(AmblerError, ValueError):
    """A bad input: an unknown model, parameter or state variable, a value outside its
    valid range, a malformed walker file. The message names the value and the valid range."""


class WalkerFileError(ParameterError):
    """A walker file that cannot be read (missing, not a regular file, too large, not UTF-8)."""


class TrialFileError(ParameterError):
    """A motion-capture file (C3D, GaitAnalysisToolKit text, a folder of frames, a GIF or a
    video) that cannot be read or is malformed: the message names the file and what is wrong."""


class ComputationError(AmblerError, RuntimeError):
    """A computation that could not be done: no gait found, a stride that failed, Newton's
    method or a continuation that did not converge."""
