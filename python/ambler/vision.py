"""Coloured-marker tracking from Python: a folder of PNG/JPEG frames, an animated GIF or a
video through the tracker, as ``ambler track`` runs it, and a walker's gait set against the
tracked angles. The numbers are the command line's, bit for bit.

>>> import ambler
>>> t = ambler.track("data/vision/guilan-kneed.gif", "models/markers/guilan-kneed.toml")
>>> t.angles["near_thigh"].rad.shape == t.time_s.shape
True
"""

from __future__ import annotations

import dataclasses
import os
from typing import Any, Sequence

import numpy as np

from . import _ambler


@dataclasses.dataclass(frozen=True)
class MarkerTrack:
    """One marker through the frames: its centroid in pixels (``x_px``, ``y_px``, y down) and
    in metres from the set's origin (``x_m``, ``y_m``, y up), NaN where lost; the blob's
    ``area_px`` where found; per frame its ``flag`` (``found``, ``filled``, ``lost``); and the
    sightings dropped as ``partly_hidden``."""

    name: str
    x_px: np.ndarray
    y_px: np.ndarray
    x_m: np.ndarray
    y_m: np.ndarray
    area_px: np.ndarray
    flag: list[str]
    partly_hidden: int


@dataclasses.dataclass(frozen=True)
class AngleTrack:
    """An angle of the set through the frames: from the picture's vertical, counter-clockwise
    positive [rad], its five-point rate [rad/s] and acceleration [rad/s^2] (NaN where the
    stencil meets a gap), and per frame its ``flag``."""

    name: str
    rad: np.ndarray
    rate_rad_s: np.ndarray
    acc_rad_s2: np.ndarray
    flag: list[str]


@dataclasses.dataclass(frozen=True)
class TrackComparison:
    """A walker's gait against the tracked angles: model time = camera time + ``shift_s``,
    the RMS difference per angle over the ``frames`` where every angle is found, the model's
    angles at each camera frame, and ``step``, one whole step at the ``fractions`` 0, 1/4,
    1/2, 3/4, 1 (seed 002's Table 3 layout: ``start_s``, ``period_s``, ``tracked`` and
    ``model`` per angle), or None when no whole step lies inside the video."""

    model: str
    shift_s: float
    rms_rad: dict[str, float]
    frames: int
    model_rad: dict[str, np.ndarray]
    step: dict[str, Any] | None


class Tracking:
    """A tracking run (see :func:`track`)."""

    def __init__(self, d: dict[str, Any]):
        self.frames: int = d["frames"]
        #: (width, height) [px]
        self.size: tuple[int, int] = d["size"]
        self.fps: float = d["fps"]
        self.metres_per_pixel: float = d["metres_per_pixel"]
        self.origin_px: tuple[float, float] = d["origin_px"]
        #: the gap filling used, and the longest gap filled [frames]
        self.fill: str = d["fill"]
        self.max_gap: int = d["max_gap"]
        self.time_s: np.ndarray = d["time_s"]
        self.markers: dict[str, MarkerTrack] = {k: MarkerTrack(k, **v) for k, v in d["markers"].items()}
        self.angles: dict[str, AngleTrack] = {k: AngleTrack(k, **v) for k, v in d["angles"].items()}
        c = d["comparison"]
        self.comparison: TrackComparison | None = None if c is None else TrackComparison(**c)

    def to_pandas(self) -> Any:
        """The columns of ``ambler track --out FILE.csv`` as a pandas DataFrame indexed by time
        (needs pandas)."""
        try:
            import pandas as pd
        except ImportError as e:  # pragma: no cover - depends on the environment
            raise ImportError("Tracking.to_pandas needs pandas: pip install pandas") from e
        cols: dict[str, Any] = {}
        for n, m in self.markers.items():
            cols.update({f"{n}_x_px": m.x_px, f"{n}_y_px": m.y_px, f"{n}_x_m": m.x_m, f"{n}_y_m": m.y_m})
            cols[f"{n}_flag"] = m.flag
        for n, a in self.angles.items():
            cols.update({f"{n}_rad": a.rad, f"{n}_rate_rad_s": a.rate_rad_s, f"{n}_acc_rad_s2": a.acc_rad_s2})
            cols[f"{n}_flag"] = a.flag
        return pd.DataFrame(cols, index=pd.Index(self.time_s, name="time_s"))

    def __repr__(self) -> str:
        w, h = self.size
        return (
            f"Tracking({self.frames} frames {w}x{h} at {self.fps:g} fps, markers {list(self.markers)}, "
            f"angles {list(self.angles)})"
        )


def track(
    frames: str | os.PathLike[str],
    markers: str | os.PathLike[str],
    *,
    fps: float | None = None,
    fill: str | None = None,
    compare: str | None = None,
    set: Sequence[str] = (),
) -> Tracking:
    """Track the coloured markers of the marker set ``markers`` (TOML) through ``frames`` (a
    folder of PNG/JPEG frames, an animated GIF, or a video read with ffmpeg), as ``ambler track
    FRAMES --markers SET`` with the same options: ``fps`` (overrides the file's rate; needed
    for a folder), ``fill`` (``"linear"``, ``"cubic"``, ``"spline"``, ``"none"``), ``compare``
    (a walker whose gait is set against the tracked angles) with ``set``, its ``NAME=VALUE``
    assignments. Frames that cannot be read raise :class:`TrialFileError`, a bad marker set or
    option :class:`ParameterError`."""
    return Tracking(
        _ambler.track(
            os.fspath(frames),
            os.fspath(markers),
            None if fps is None else float(fps),
            fill,
            compare,
            list(set),
        )
    )
