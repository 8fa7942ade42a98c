"""The human models from Python: whole-body inverse dynamics of a C3D trial through single
and double support (``ambler human inverse``), the nine-segment model driven forward by those
moments (``ambler human simulate``), and the seven-link model on spring-damper feet
(``ambler human seven-link``). The numbers are the command line's, bit for bit.

>>> import ambler
>>> h = ambler.human_inverse("data/gaitalytics_treadmill_c3d/treadmill_events.c3d")
>>> h.sides["left"]["knee_moment_plates_Nm_per_kg"].shape == h.time_s.shape
True
"""

from __future__ import annotations

import os
from typing import Any

import numpy as np

from . import _ambler


def _frame(columns: dict[str, np.ndarray], index: str, extra: dict[str, Any] | None = None) -> Any:
    """``columns`` as a pandas DataFrame indexed by the column ``index`` (needs pandas)."""
    try:
        import pandas as pd
    except ImportError as e:  # pragma: no cover - depends on the environment
        raise ImportError("to_pandas needs pandas: pip install pandas") from e
    data = {k: v for k, v in columns.items() if k != index}
    if extra:
        data = {**extra, **data}
    return pd.DataFrame(data, index=pd.Index(columns[index], name=index))


class HumanInverse:
    """Per frame: ``phase`` (each foot's contact, ``heel``/``flat``/``toe``/``off``, left then
    right), ``model_grf`` (the ground wrench the motion needs: F_x, F_y [N] and the moment about
    the origin [N m]) against ``plates_grf`` (the plates' sum), and per side the hip, knee and
    ankle moments [N m/kg] (flexion and plantarflexion positive) with the plates
    (``*_moment_plates_Nm_per_kg``) and with kinematics alone (``*_moment_kinematic_Nm_per_kg``),
    and ``kinematic_grf``, the foot's wrench by kinematics alone."""

    def __init__(self, d: dict[str, Any]):
        self.body: str = d["body"]
        self.body_file: str = d["body_file"]
        self.mass_kg: float = d["mass_kg"]
        self.belt_speed_m_s: float = d["belt_speed_m_s"]
        #: RMS of (model ground force - sum of plates) in body weights: (F_x, F_y)
        self.newton_rms_bw: tuple[float, float] = d["newton_rms_bw"]
        self.time_s: np.ndarray = d["time_s"]
        self.phase: list[str] = d["phase"]
        self.double_support: np.ndarray = np.asarray(d["double_support"], dtype=bool)
        #: the trailing foot's share of the horizontal force in double support (NaN elsewhere)
        self.trailing_share: np.ndarray = d["trailing_share"]
        self.model_grf: np.ndarray = d["model_grf"]
        self.plates_grf: np.ndarray = d["plates_grf"]
        self.sides: dict[str, dict[str, np.ndarray]] = {k: dict(v) for k, v in d["sides"].items()}

    def __repr__(self) -> str:
        return (
            f"HumanInverse({len(self.time_s)} frames, {int(self.double_support.sum())} in double support, "
            f"{self.mass_kg:.2f} kg)"
        )


def human_inverse(file: str | os.PathLike[str], *, body: str | os.PathLike[str] | None = None) -> HumanInverse:
    """Whole-body inverse dynamics of the nine-segment model on a C3D trial (``ambler human
    inverse FILE [--body BODY]``); ``body`` is a human body file (default: the built-in
    ``models/human/nine-segment.toml``, scaled to the trial's subject)."""
    return HumanInverse(_ambler.human_inverse(os.fspath(file), None if body is None else os.fspath(body)))


class HumanSimulation:
    """One gait cycle of the nine-segment model driven forward (see :func:`human_simulate`):
    the fields of ``ambler human simulate --json`` and, per frame, ``phase`` and the
    ``columns`` of ``--out FILE.csv`` (``time_s``, ``percent``, the 11 coordinates simulated
    ``*_sim`` and measured ``*_measured`` [m, rad], the six driven moments applied
    ``*_moment_Nm`` and their inverse-dynamics part ``*_moment_inverse_Nm``, and each foot's
    ``*_Fx_N``, ``*_Fy_N``, ``*_cop_m``)."""

    def __init__(self, d: dict[str, Any]):
        self.trial: str = d["trial"]
        self.body: str = d["body"]
        self.body_file: str = d["body_file"]
        self.mass_kg: float = d["mass_kg"]
        self.gravity: float = d["gravity"]
        self.stride: int = d["stride"]
        self.start_s: float = d["start_s"]
        self.end_s: float = d["end_s"]
        self.tracking: str = d["tracking"]
        self.moments: str = d["moments"]
        self.tolerance: float = d["tolerance"]
        #: the integrator, ``"dop853"`` (``"ros34pw2"`` from the library's ``Stepper``)
        self.integrator: str = d["integrator"]
        #: why the run ended before the cycle did, or None
        self.stopped: str | None = d["stopped"]
        #: when a joint first left the measured angle by ``threshold_deg``: joint, time_s, percent
        self.departure: dict[str, Any] | None = d["departure"]
        #: RMS of simulated - measured per driven joint [deg]
        self.rms_error_deg: dict[str, float] = dict(d["rms_error_deg"])
        self.rms_hat_error_deg: float = d["rms_hat_error_deg"]
        #: RMS feedback over RMS total of the driven moments (0 open loop)
        self.feedback_share: float = d["feedback_share"]
        self.unphysical_contact_frames: int = d["unphysical_contact_frames"]
        self.first_unphysical_contact_s: float | None = d["first_unphysical_contact_s"]
        self.phase_changes: int = d["phase_changes"]
        #: the integrator's work: steps, rejected, rhs_evals
        self.stats: dict[str, int] = dict(d["stats"])
        self.phase: list[str] = d["phase"]
        self.columns: dict[str, np.ndarray] = dict(d["columns"])
        self.time_s: np.ndarray = self.columns["time_s"]

    def to_pandas(self) -> Any:
        """The columns and the phase as a pandas DataFrame indexed by time (needs pandas)."""
        return _frame(self.columns, "time_s", {"phase": self.phase})

    def __repr__(self) -> str:
        how = "walked the whole cycle" if self.stopped is None else f"stopped: {self.stopped}"
        return f"HumanSimulation({len(self.time_s)} frames, tracking {self.tracking!r}, {how})"


def human_simulate(
    file: str | os.PathLike[str],
    *,
    body: str | os.PathLike[str] | None = None,
    track: str = "none",
    kp: float | None = None,
    kd: float | None = None,
    moments: str = "plates",
    gravity: float | None = None,
    stride: int = 1,
    tol: float = 1e-8,
    integrator: str = "dop853",
) -> HumanSimulation:
    """The nine-segment model driven by its inverse-dynamics moments through one gait cycle of
    a C3D trial, as ``ambler human simulate FILE`` with the same options: ``track`` (``"none"``,
    open loop, or ``"pd"`` with gains ``kp`` [N m/rad], default 3000, and ``kd`` [N m s/rad],
    default 100), ``moments`` (``"plates"`` or ``"kinematic"``), ``gravity`` [m/s^2] (default
    the body file's), ``stride`` (the gait cycle, 0 the first), ``tol`` (the integrator's
    tolerance, in [1e-14, 1e-2]), ``integrator`` (``"dop853"`` or ``"ros34pw2"``). Bad options
    raise :class:`ParameterError`, an unreadable trial :class:`TrialFileError`."""
    return HumanSimulation(
        _ambler.human_simulate(
            os.fspath(file),
            None if body is None else os.fspath(body),
            track,
            None if kp is None else float(kp),
            None if kd is None else float(kd),
            moments,
            None if gravity is None else float(gravity),
            int(stride),
            float(tol),
            integrator,
        )
    )


class SevenLinkRun:
    """One run of the seven-link model: the ``columns`` of ``ambler human seven-link --out
    FILE.csv``, one row every 2.5 ms (``t_s``, ``percent``, the eight coordinates ``x_m``,
    ``y_m``, ``hip_l_rad``, ..., the mass centre ``com_x_m``, ``com_y_m``, each foot's ground
    force ``grf_l_x_n``, ..., the total vertical force ``vertical_bw`` and the plates'
    ``plates_bw`` in body weights, the six joint torques ``torque_hip_l_nm``, ...), and the
    integrator's work ``stats``. A tracked run also has ``kp``, ``kd``,
    ``tracking_error_rad`` (the largest joint error) and ``feedback_share``."""

    def __init__(self, d: dict[str, Any]):
        self.columns: dict[str, np.ndarray] = dict(d["columns"])
        self.t_s: np.ndarray = self.columns["t_s"]
        self.stats: dict[str, int] = dict(d["stats"])
        self.kp: float | None = d.get("kp")
        self.kd: float | None = d.get("kd")
        self.tracking_error_rad: float | None = d.get("tracking_error_rad")
        self.feedback_share: float | None = d.get("feedback_share")

    def to_pandas(self) -> Any:
        """The columns as a pandas DataFrame indexed by time (needs pandas)."""
        return _frame(self.columns, "t_s")

    def __repr__(self) -> str:
        return f"SevenLinkRun({len(self.t_s)} samples, {self.stats['steps']} steps)"


class SevenLink:
    """The seven-link model on a trial's stride (see :func:`seven_link`): the model, the
    stride, the fit of the feet, the ``prescribed`` run and (asked for) the ``tracked`` one."""

    def __init__(self, d: dict[str, Any]):
        self.body: str = d["body"]
        self.mass_kg: float = d["mass_kg"]
        self.upper_mass_kg: float = d["upper_mass_kg"]
        self.weight_n: float = d["weight_n"]
        #: per sole sphere: stiffness [N/m], damping [N s/m], friction coefficient
        self.contact: tuple[float, float, float] = d["contact"]
        #: trial time of the stride's right foot strike, and the stride's duration [s]
        self.stride_start_s: float = d["stride_start_s"]
        self.period_s: float = d["period_s"]
        #: the stride's other events: (name, time from its start [s])
        self.events: list[tuple[str, float]] = d["events"]
        #: ((left, right) ankle offsets [rad], (left, right) sole shifts [m]), or None unfitted
        self.fit: tuple[tuple[float, float], tuple[float, float]] | None = d["fit"]
        self.prescribed = SevenLinkRun(d["prescribed"])
        self.tracked: SevenLinkRun | None = None if d["tracked"] is None else SevenLinkRun(d["tracked"])
        #: asked for with ``euler_steps``: the dop853 reference's steps, and per Euler step
        #: (step [s], RMS vertical force error [BW] or None, why the run failed or None)
        self.euler_steps: tuple[int, list[tuple[float, float | None, str | None]]] | None = d["euler_steps"]
        #: asked for with ``kc_table``: per (k [N/m], c [N s/m]) per sphere, the right foot's
        #: (first max, minimum, second max) vertical force (None without a two-humped stance),
        #: the largest total vertical force and its RMS against the plates, in body weights
        self.kc_table: list[tuple[float, float, tuple[float, float, float] | None, float, float]] | None = d[
            "kc_table"
        ]

    def __repr__(self) -> str:
        runs = "prescribed and tracked" if self.tracked is not None else "prescribed"
        return f"SevenLink({self.body!r}, {self.mass_kg:.2f} kg, stride of {self.period_s:.3f} s, {runs})"


def seven_link(
    trial: str | os.PathLike[str],
    *,
    body: str | os.PathLike[str] = "table3",
    stride: int = 1,
    strides: int = 1,
    integrator: str = "dop853",
    dt: float = 1e-4,
    tol: float = 1e-8,
    k: float | None = None,
    c: float | None = None,
    fit: bool = True,
    tracked: bool = False,
    kp: float = 2000.0,
    kd: float = 60.0,
    euler_steps: bool = False,
    kc_table: bool = False,
) -> SevenLink:
    """The seven-link model of seed 001 with spring-damper feet on a C3D trial's stride, as
    ``ambler human seven-link TRIAL`` with the same options: ``body`` (``"table3"``,
    ``"winter"`` or a TOML body file), ``stride`` (0 the first whole one), ``strides`` (1 to
    20), ``integrator`` (``"euler"``, ``"rk4"``, ``"dopri5"``, ``"dop853"``) with ``dt`` [s] or
    ``tol``, the contact's ``k`` [N/m] and ``c`` [N s/m] per sphere, ``fit=False`` for
    ``--no-fit``, ``tracked=True`` for the torque-driven run with PD gains ``kp``, ``kd``;
    ``euler_steps=True`` (``--euler-steps``) for Euler's error at steps from 2.5 ms down
    against dop853 at tolerance 1e-10, ``kc_table=True`` (``--kc-table``) for the vertical
    force over nine pairs of the contact's k and c (:attr:`SevenLink.euler_steps`,
    :attr:`SevenLink.kc_table`)."""
    return SevenLink(
        _ambler.seven_link(
            os.fspath(trial),
            os.fspath(body),
            int(stride),
            int(strides),
            integrator,
            float(dt),
            float(tol),
            None if k is None else float(k),
            None if c is None else float(c),
            bool(fit),
            bool(tracked),
            float(kp),
            float(kd),
            bool(euler_steps),
            bool(kc_table),
        )
    )
