"""The gait lab from Python: a motion-capture trial (C3D, or GaitAnalysisToolKit text) through
the sagittal segment model and inverse dynamics, as ``ambler gait inverse`` and ``ambler gait
cycle`` run it. The numbers are the command line's, bit for bit.

>>> import ambler
>>> trial = ambler.gait_trial("data/gaitalytics_treadmill_c3d/treadmill_events.c3d")
>>> sorted(trial.sides)
['left', 'right']
>>> trial.sides["left"].columns["knee_moment_Nm_per_kg"].shape == trial.sides["left"].time_s.shape
True
"""

from __future__ import annotations

import dataclasses
import os
from typing import Any

import numpy as np

from . import _ambler


@dataclasses.dataclass(frozen=True)
class Band:
    """A quantity over the normalised gait cycle (0, 1, ..., 100 %): mean and standard
    deviation across the side's strides."""

    unit: str
    mean: np.ndarray
    sd: np.ndarray


class GaitSide:
    """One leg of a trial: per-sample results (angles in rad, moments in N m/kg, forces in
    N/kg, powers in W/kg; hip flexion, knee flexion and ankle plantarflexion positive), its
    events and its mean cycle."""

    def __init__(self, side: str, d: dict[str, Any]):
        self.side = side
        self.time_s: np.ndarray = d["time_s"]
        #: the columns of ``ambler gait inverse --out FILE.csv`` for this leg, without the side prefix
        self.columns: dict[str, np.ndarray] = dict(d["columns"])
        self.vertical_grf_bw: np.ndarray = d["vertical_grf_bw"]
        self.foot_strikes_s: np.ndarray = d["foot_strikes_s"]
        self.foot_offs_s: np.ndarray = d["foot_offs_s"]
        self.events_from: str = d["events_from"]
        self.strides: int = d["strides"]
        #: (mean, sd) [s], or None without two foot strikes
        self.stride_time_s: tuple[float, float] | None = d["stride_time_s"]
        #: (mean, sd) [% of the stride], or None
        self.stance_percent: tuple[float, float] | None = d["stance_percent"]
        #: every report quantity (angles in deg here, as the gait report draws them) over the cycle
        self.cycle: dict[str, Band] = {k: Band(v["unit"], v["mean"], v["sd"]) for k, v in d["cycle"].items()}

    def to_pandas(self) -> Any:
        """The per-sample columns as a pandas DataFrame indexed by time (needs pandas)."""
        try:
            import pandas as pd
        except ImportError as e:  # pragma: no cover - depends on the environment
            raise ImportError("GaitSide.to_pandas needs pandas: pip install pandas") from e
        return pd.DataFrame(self.columns, index=pd.Index(self.time_s, name="time_s"))

    def __repr__(self) -> str:
        return f"GaitSide({self.side!r}, {len(self.time_s)} samples, {self.strides} strides)"


class GaitTrial:
    """A trial run through the model (see :func:`gait_trial`)."""

    def __init__(self, d: dict[str, Any]):
        self.file: str = d["file"]
        self.description: str = d["description"]
        self.mass_kg: float = d["mass_kg"]
        self.mass_source: str = d["mass_source"]
        self.model: str = d["model"]
        self.segments: str = d["segments"]
        self.filter: str = d["filter"]
        self.cutoff_hz: float = d["cutoff_hz"]
        #: mean vertical force of all plates over whole strides [body weights] (C3D trials)
        self.whole_stride_vertical_bw: float | None = d["whole_stride_vertical_bw"]
        self.sides: dict[str, GaitSide] = {k: GaitSide(k, v) for k, v in d["sides"].items()}
        self.cycle_percent: np.ndarray = np.arange(d["cycle_points"], dtype=float)

    def __repr__(self) -> str:
        return f"GaitTrial({self.file!r}, sides {sorted(self.sides)}, {self.mass_kg:.2f} kg)"


def gait_trial(
    file: str | os.PathLike[str],
    *,
    mass: float | None = None,
    cutoff: float | None = None,
    filter: str | None = None,
    segments: str | None = None,
    preset: str | None = None,
    side: str = "both",
    joint_centres: str | None = None,
    moments: str | None = None,
) -> GaitTrial:
    """Inverse dynamics of a trial's legs, as ``ambler gait inverse FILE`` with the same
    options: ``mass`` [kg] (from the C3D file's PROCESSING:Bodymass by default), ``cutoff``
    [Hz] (6, or 4 with ``preset="leg2d"``), ``filter`` (``"butterworth"`` or ``"leg2d"``),
    ``segments`` (``"winter"``, ``"leg2d"`` or a TOML file), ``side`` (``"left"``,
    ``"right"``, ``"both"``), ``joint_centres`` (``"markers"`` or ``"model"``; ``"markers"`` by
    default, ``"model"`` with 3-D moments), ``moments`` (``"sagittal"``, the default, or
    ``"distal-3d"``: 3-D Newton-Euler on a C3D file's Plug-in Gait segments). Bad options
    raise :class:`ParameterError`, an unreadable or malformed file :class:`TrialFileError`."""
    return GaitTrial(
        _ambler.gait_trial(
            os.fspath(file),
            None if mass is None else float(mass),
            None if cutoff is None else float(cutoff),
            filter,
            segments,
            preset,
            side,
            joint_centres,
            moments,
        )
    )
