"""Ambler from Python: passive dynamic walkers, their gaits, stability and control.

>>> import ambler
>>> w = ambler.Walker("simplest", slope=0.009)
>>> [g.name for g in w.cycle()]
['short-period', 'long-period']

Every analysis calls the same library code as the ``ambler`` command with the same inputs,
so the numbers are the command line's, bit for bit. Results hold numpy arrays and show their
figures inline in Jupyter (``_repr_svg_`` / ``_repr_html_``).
"""

from __future__ import annotations

import dataclasses
from typing import Any, Mapping, Sequence, TypedDict, Unpack

import numpy as np

from . import _ambler
from ._errors import AmblerError, ComputationError, ParameterError, TrialFileError, WalkerFileError
from .gait import Band, GaitSide, GaitTrial, gait_trial
from .human import HumanInverse, HumanSimulation, SevenLink, SevenLinkRun, human_inverse, human_simulate, seven_link
from .vision import AngleTrack, MarkerTrack, TrackComparison, Tracking, track

__all__ = [
    "AmblerError",
    "AngleTrack",
    "Band",
    "Basin",
    "Bifurcation",
    "ComputationError",
    "Contour",
    "ContourFamily",
    "Control",
    "DiagramOptions",
    "Figure",
    "Gait",
    "GaitSide",
    "GaitTrial",
    "HumanInverse",
    "HumanSimulation",
    "MarkerTrack",
    "Param",
    "ParameterError",
    "SevenLink",
    "SevenLinkRun",
    "Sweep",
    "TrackComparison",
    "Tracking",
    "TrialFileError",
    "Walk",
    "Walker",
    "WalkerFileError",
    "gait_trial",
    "human_inverse",
    "human_simulate",
    "models",
    "seven_link",
    "track",
]
__version__ = _ambler.__version__


def _number(value: float | int | str) -> str:
    """A parameter value as the command line takes it: ``repr`` of a float reads back
    exactly; a string (``"3deg"``) is passed as given."""
    if isinstance(value, str):
        return value
    if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise ParameterError(f"a parameter value must be a number or a string like '3deg', got {value!r}")
    return repr(float(value))


def _state_text(state: Mapping[str, float] | None) -> str | None:
    if state is None:
        return None
    if not isinstance(state, Mapping):
        raise ParameterError(f"a state is a dict {{name: value}}, got {state!r}")
    return ",".join(f"{k}={float(v)!r}" for k, v in state.items())


def models() -> list[tuple[str, str, str]]:
    """The built-in models and walker files: ``(name, title, source)``."""
    return _ambler.models()


class Figure:
    """An SVG figure (as ``ambler ... --plot`` writes), shown inline in Jupyter."""

    def __init__(self, name: str, svg: str):
        self.name = name
        self.svg = svg

    def _repr_svg_(self) -> str:
        return self.svg

    def save(self, path: str) -> None:
        """Write the SVG to ``path``."""
        with open(path, "w", encoding="utf-8") as f:
            f.write(self.svg)

    def __repr__(self) -> str:
        return f"Figure({self.name!r}, {len(self.svg)} bytes of SVG)"


class _Figures:
    """Results with figures: the first one is shown inline."""

    figures: list[Figure]

    def _repr_svg_(self) -> str | None:
        return self.figures[0].svg if self.figures else None


@dataclasses.dataclass(frozen=True)
class Param:
    """A walker parameter: value in ``unit``, valid ``range``, and what it is."""

    name: str
    value: float
    unit: str
    min: float
    max: float
    range: str
    kind: str
    description: str


@dataclasses.dataclass(eq=False)
class Gait(_Figures):
    """A period-one gait: the fixed point of the stride map and its measures.

    ``state`` is the start of a step (just after heel strike) in the walker's state
    variables (``Walker.state_names``); ``multipliers`` are the eigenvalues of the stride
    map's Jacobian (Floquet multipliers), largest first, and row ``i`` of ``eigenvectors``
    belongs to ``multipliers[i]``.
    """

    name: str
    state: np.ndarray
    pre_impact_state: np.ndarray
    period: float
    step_length: float
    speed: float
    collision_loss: float
    switch_loss: float
    cost_of_transport: float
    multipliers: np.ndarray
    eigenvectors: np.ndarray
    mode_names: list[str]
    spectral_radius: float
    stable: bool
    jacobian: np.ndarray
    newton_iterations: int
    residual: float
    figures: list[Figure] = dataclasses.field(default_factory=list, repr=False)


class Walk(_Figures):
    """A simulated walk: one row per completed step (``steps``) and the time series inside
    the steps (``samples``), as ``ambler simulate --out --samples`` writes them."""

    def __init__(self, walker: "Walker", d: dict[str, Any]):
        names = walker.state_names
        self.origin: str = d["origin"]
        self.start: np.ndarray = d["start"]
        self.outcome: str = d["outcome"]
        self.completed: bool = d["completed"]
        self.final_state: np.ndarray = d["final_state"]
        st, sa = d["steps"], d["samples"]
        self.steps: dict[str, np.ndarray] = {
            "step": np.asarray(st["step"], dtype=np.int64),
            **{name: st["start"][:, i] for i, name in enumerate(names)},
            "step_time": st["step_time"],
            "energy": st["energy"],
            "collision_loss": st["collision_loss"],
            "switch_loss": st["switch_loss"],
            "step_length": st["step_length"],
        }
        for j, c in enumerate(st["impact_columns"]):
            self.steps[c] = np.array([row[j] for row in st["impact"]], dtype=float)
        self.pre_impact: np.ndarray = st["pre_impact"]
        mode_names = sa["mode_names"]
        self.samples: dict[str, np.ndarray] = {
            "step": np.asarray(sa["step"], dtype=np.int64),
            "time_in_step": sa["time_in_step"],
            "time": sa["time"],
            "mode": np.array([mode_names[m] for m in sa["mode"]], dtype=object),
            **{name: sa["state"][:, i] for i, name in enumerate(names)},
            "energy": sa["energy"],
        }
        for j, c in enumerate(sa["extra_columns"]):
            self.samples[c] = np.array([row[j] for row in sa["extra"]], dtype=float)
        self.figures = [Figure(k, d[k + "_svg"]) for k in ("angles", "phase") if k + "_svg" in d]
        self.animation_html: str | None = d.get("animation_html")

    def _repr_html_(self) -> str | None:
        """The stick-figure animation (the page of ``ambler animate --out FILE.html``)."""
        if self.animation_html is None:
            return None
        import html

        return (
            '<iframe style="width:100%;height:480px;border:0" srcdoc="'
            + html.escape(self.animation_html, quote=True)
            + '"></iframe>'
        )

    def to_pandas(self) -> tuple[Any, Any]:
        """``(steps, samples)`` as pandas DataFrames (needs pandas)."""
        try:
            import pandas as pd
        except ImportError as e:  # pragma: no cover - depends on the environment
            raise ImportError("Walk.to_pandas needs pandas: pip install pandas") from e
        return pd.DataFrame(self.steps), pd.DataFrame(self.samples)

    def __repr__(self) -> str:
        return f"Walk({len(self.steps['step'])} steps, {len(self.samples['time'])} samples, outcome {self.outcome!r})"


@dataclasses.dataclass(eq=False)
class Branch:
    """One branch of a continuation: parameter ``values``, the fixed point ``states`` (one
    row per point), step ``periods``, stability and the multipliers at each point."""

    gait: str
    period_multiple: int
    parent: int | None
    end: str
    values: np.ndarray
    states: np.ndarray
    periods: np.ndarray
    stable: np.ndarray
    eigenvalues: list[np.ndarray]
    orbits: list[np.ndarray]


class Sweep(_Figures):
    """Every gait followed in a parameter by pseudo-arclength continuation (``ambler sweep``)."""

    def __init__(self, d: dict[str, Any]):
        self.param: str = d["param"]
        self.from_: float = d["from"]
        self.to: float = d["to"]
        self.branches = [
            Branch(**{**b, "stable": np.asarray(b["stable"], dtype=bool)}) for b in d["branches"]
        ]
        self.bifurcations: list[dict[str, Any]] = d["bifurcations"]
        self.notes: list[str] = d["notes"]
        self.figures = [Figure(n, s) for n, s in d["figures"]]

    def __repr__(self) -> str:
        return f"Sweep({self.param}: {len(self.branches)} branches, {len(self.bifurcations)} bifurcations)"


class Bifurcation(_Figures):
    """A brute-force bifurcation diagram (``ambler bifurcation``): at each parameter value the
    start-of-step states ``kept[i]`` after the transient, and their period."""

    def __init__(self, d: dict[str, Any]):
        self.param: str = d["param"]
        self.gait: str = d["gait"]
        self.values: np.ndarray = d["values"]
        self.kept: list[np.ndarray] = d["kept"]
        self.periods: list[int | None] = d["periods"]
        self.failures: list[str | None] = d["failures"]
        self.figures = [Figure(n, s) for n, s in d["figures"]]

    def __repr__(self) -> str:
        return f"Bifurcation({self.param}: {len(self.values)} values)"


class Basin(_Figures):
    """A basin of attraction on a 2-D slice of start-of-step states (``ambler basin``).

    Arrays have shape ``(ny, nx)``: row ``j`` is ``y[j]``, column ``i`` is ``x[i]``.
    ``outcome`` is ``converged``, ``fell``, ``failed`` or ``undecided``; ``gait`` names the
    attractor reached (or ``period-k cycle``); ``detail`` the guard that fired or the reason.
    """

    def __init__(self, d: dict[str, Any]):
        self.x_variable: str = d["x_variable"]
        self.y_variable: str = d["y_variable"]
        self.x: np.ndarray = d["x"]
        self.y: np.ndarray = d["y"]
        self.base_state: np.ndarray = d["base_state"]
        self.attractors: list[str] = d["attractors"]
        shape = (len(self.y), len(self.x))
        self.outcome = np.array(d["outcome"], dtype=object).reshape(shape)
        self.gait = np.array(d["gait"], dtype=object).reshape(shape)
        self.period = np.array(d["period"], dtype=np.int64).reshape(shape)
        self.steps = np.array(d["steps"], dtype=np.int64).reshape(shape)
        self.detail = np.array(d["detail"], dtype=object).reshape(shape)
        self.cells_json: str = d["cells_json"]
        self.figures = [Figure("basin", d["svg"])] if "svg" in d else []

    def counts(self) -> dict[tuple[str, str], int]:
        """Cells per ``(outcome, what)``, as the summary of ``ambler basin --json``."""
        out: dict[tuple[str, str], int] = {}
        for o, g, det in zip(self.outcome.flat, self.gait.flat, self.detail.flat):
            key = (o, g if o == "converged" else det)
            out[key] = out.get(key, 0) + 1
        return dict(sorted(out.items()))

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Basin) and self.cells_json == other.cells_json and np.array_equal(
            self.x, other.x
        ) and np.array_equal(self.y, other.y)

    __hash__ = None  # type: ignore[assignment]

    def __repr__(self) -> str:
        return f"Basin({self.x_variable} x {self.y_variable}, {self.outcome.size} cells)"


class ContourFamily:
    """One gait family of a contour map: arrays of shape ``(ny, nx)`` (``state``:
    ``(ny, nx, len(state_names))``), NaN (or ``False``, ``None``) where the family has no gait;
    ``admissible`` is ``None`` where the walker has no impulses to judge."""

    def __init__(self, name: str, d: dict[str, Any], shape: tuple[int, int]):
        self.name = name
        self.found = np.array(d["found"], dtype=bool).reshape(shape)
        self.period: np.ndarray = d["period"]
        self.step_length: np.ndarray = d["step_length"]
        self.speed: np.ndarray = d["speed"]
        self.state: np.ndarray = d["state"]
        self.stable = np.array(d["stable"], dtype=bool).reshape(shape)
        self.impulse_work: np.ndarray = d["impulse_work"]
        self.collision_loss: np.ndarray = d["collision_loss"]
        self.admissible = np.array(d["admissible"], dtype=object).reshape(shape)

    def __repr__(self) -> str:
        return f"ContourFamily({self.name!r}, found in {int(self.found.sum())} of {self.found.size} cells)"


class Contour(_Figures):
    """Every gait over a grid of two parameters (``ambler contour``, McGeer 1991 Fig. 14).

    Row ``j`` is ``y[j]``, column ``i`` is ``x[i]``; ``families`` maps each gait family's name
    to its :class:`ContourFamily`, in order of the cells it covers; ``csv`` is the text of
    ``ambler contour --out``; ``figures`` the maps of ``--plot`` (speed, period and start
    angle of each family).
    """

    def __init__(self, d: dict[str, Any]):
        self.x_param: str = d["x_param"]
        self.y_param: str = d["y_param"]
        self.x: np.ndarray = d["x"]
        self.y: np.ndarray = d["y"]
        self.state_names: list[str] = d["state_names"]
        shape = (len(self.y), len(self.x))
        self.families = {n: ContourFamily(n, g, shape) for n, g in zip(d["families"], d["gaits"])}
        self.csv: str = d["csv"]
        self.figures = [Figure(n, svg) for n, svg in d["figures"]]

    def __eq__(self, other: object) -> bool:
        # the CSV holds every number of every cell in its shortest exact form
        return (
            isinstance(other, Contour)
            and self.csv == other.csv
            and np.array_equal(self.x, other.x)
            and np.array_equal(self.y, other.y)
        )

    __hash__ = None  # type: ignore[assignment]

    def __repr__(self) -> str:
        return (
            f"Contour({self.x_param} x {self.y_param}, {len(self.x)}x{len(self.y)} cells, "
            f"families {list(self.families)})"
        )


class Control:
    """A controlled walk (``ambler control``): the linearised stride function at the gait
    (``b``, ``c``, ``d`` as McGeer 1991 eqs. 23-25), the controller's ``gain``, and per step the
    ``input`` used, the ``start`` state, ``step_length``, ``foothold`` and the energy."""

    def __init__(self, d: dict[str, Any]):
        self.gait: str = d["gait"]
        self.inputs: list[str] = d["inputs"]
        self.u_star: list[float] = d["u_star"]
        self.x_star: np.ndarray = d["x_star"]
        self.b = np.array(d["b"], dtype=float)
        self.c = np.array(d["c"], dtype=float)
        self.d = np.array(d["d"], dtype=float)
        self.gain = np.array(d["gain"], dtype=float)
        self.direction: list[float] | None = d.get("direction")
        self.closed_loop_multipliers: np.ndarray = d["closed_loop_multipliers"]
        self.step = np.asarray(d["step"], dtype=np.int64)
        self.input = np.array(d["input"], dtype=float).reshape(len(self.step), len(self.inputs))
        self.saturated = np.asarray(d["saturated"], dtype=bool)
        self.start: np.ndarray = d["start"]
        self.period: np.ndarray = d["period"]
        self.step_length: np.ndarray = d["step_length"]
        self.foothold: np.ndarray = d["foothold"]
        self.target = np.array([np.nan if t is None else t for t in d["target"]], dtype=float)
        self.state_error = np.array([np.nan if t is None else t for t in d["state_error"]], dtype=float)
        self.swing_work: np.ndarray = d["swing_work"]
        self.impulse_work: np.ndarray = d["impulse_work"]
        self.gravity_work: np.ndarray = d["gravity_work"]
        self.collision_loss: np.ndarray = d["collision_loss"]
        self.stopped: str | None = d["stopped"]

    def __repr__(self) -> str:
        return f"Control({', '.join(self.inputs)} on the {self.gait} gait, {len(self.step)} steps)"


class Walker:
    """A walker: a built-in model (``ambler.models()``) or a walker file, with parameters.

    ``Walker("compass", slope=0.05)`` sets parameters by keyword; a value is a number in the
    parameter's unit or a string with a unit suffix for angles (``slope="3deg"``). The
    integrator is ``dop853`` (default), ``dopri5``, ``rk4`` or ``euler``; ``tol`` sets the
    adaptive methods' tolerance as ``--tol`` does.
    """

    def __init__(self, model: str, *, integrator: str = "dop853", tol: float | None = None, **params: float | str):
        assignments = [f"{k}={_number(v)}" for k, v in params.items()]
        self._w = _ambler.Walker(model, assignments, integrator, tol)

    @classmethod
    def from_file(cls, path: str, **params: float | str) -> "Walker":
        """A walker from a walker file ``NAME.toml`` (see ``models/`` in the repository)."""
        path = str(path)
        if not path.endswith(".toml"):
            raise ParameterError(f"a walker file is NAME.toml; '{path}' does not end in .toml")
        return cls(path, **params)

    @classmethod
    def _wrap(cls, native: Any) -> "Walker":
        w = cls.__new__(cls)
        w._w = native
        return w

    def __reduce__(self) -> tuple[Any, ...]:
        # rebuilt from the model and its assignments (each read back exactly): for Dask workers
        return (_rebuild, (self._w.model, self._w.assignments, self._w.integrator, self._w.tol))

    @property
    def model(self) -> str:
        """The model name or walker-file path."""
        return self._w.model

    @property
    def name(self) -> str:
        """The walker's registry name."""
        return self._w.name

    @property
    def cli_args(self) -> list[str]:
        """The ``ambler`` command-line arguments that build this walker: model, ``--set``s,
        integrator."""
        args = [self._w.model]
        for a in self._w.assignments:
            args += ["--set", a]
        args += ["--integrator", self._w.integrator]
        if self._w.tol is not None:
            args += ["--tol", repr(self._w.tol)]
        return args

    @property
    def params(self) -> dict[str, Param]:
        """The parameters by name, with values, units and valid ranges."""
        return {p["name"]: Param(**p) for p in self._w.params()}

    @property
    def derived(self) -> list[str]:
        """Notes on parameters derived from those set (the compass gait's ``l = a + b``)."""
        return self._w.derived()

    def with_param(self, name: str, value: float | str) -> "Walker":
        """The same walker with parameter ``name`` set to ``value`` (checked against its range)."""
        return Walker._wrap(self._w.with_assignment(f"{name}={_number(value)}"))

    @property
    def state_names(self) -> list[str]:
        """Names of the start-of-step state variables."""
        return self._w.state()[0]

    @property
    def state_units(self) -> list[str]:
        """Units of the state variables."""
        return self._w.state()[1]

    @property
    def units(self) -> dict[str, str]:
        """The walker's units of length, time, mass and energy."""
        return dict(zip(("length", "time", "mass", "energy"), self._w.units()))

    @property
    def slope(self) -> float:
        """The ground slope [rad], positive downhill."""
        return self._w.slope()

    def cycle(self, *, figures: bool = True) -> list[Gait]:
        """The period-one gaits (``ambler cycle``), by increasing step period. Each shows its
        angles over four steps inline; ``figures=False`` skips drawing them."""
        d = self._w.cycle(figures)
        gaits = []
        for g in d["gaits"]:
            figs = [Figure(k, g.pop(k + "_svg")) for k in ("angles", "phase") if k + "_svg" in g]
            gaits.append(Gait(**g, figures=figs))
        if "eigenvalues_svg" in d:
            for g in gaits:
                g.figures.append(Figure("eigenvalues", d["eigenvalues_svg"]))
        return gaits

    def simulate(
        self,
        steps: int = 10,
        *,
        start: str | Mapping[str, float] = "cycle",
        perturb: Mapping[str, float] | None = None,
        sample_dt: float = 0.01,
        figures: bool = True,
    ) -> Walk:
        """Walk ``steps`` steps (``ambler simulate``) from ``start``: ``"cycle"`` (the stable
        gait, or the first), ``"cycle:NAME"``, or a dict giving every state variable; plus
        ``perturb`` (a dict of deltas). Samples every ``sample_dt`` in the walker's time unit."""
        start_text = start if isinstance(start, str) else _state_text(start)
        return Walk(self, self._w.simulate(int(steps), start_text, _state_text(perturb), float(sample_dt), figures))

    def sweep(
        self,
        param: str,
        from_: float | str,
        to: float | str,
        *,
        log: bool = False,
        max_period: int = 4,
        figures: bool = True,
    ) -> Sweep:
        """Follow every gait in ``param`` from ``from_`` to ``to`` (``ambler sweep``), with its
        bifurcations and period-doubled branches up to ``max_period``."""
        return Sweep(self._w.sweep(param, _number(from_), _number(to), log, int(max_period), figures))

    def bifurcation(
        self,
        param: str,
        from_: float | str,
        to: float | str,
        *,
        figures: bool = True,
        **options: Unpack[DiagramOptions],
    ) -> Bifurcation:
        """The brute-force bifurcation diagram (``ambler bifurcation``): walk at each of
        ``points`` values, dropping ``transient`` steps and keeping ``keep``
        (:class:`DiagramOptions`)."""
        return Bifurcation(self._w.bifurcation(_diagram_args(param, from_, to, **options), figures))

    def basin(
        self,
        x: tuple[str, float, float],
        y: tuple[str, float, float],
        grid: tuple[int, int] = (50, 50),
        *,
        steps: int = 50,
        at: Mapping[str, float] | None = None,
        threads: int | None = None,
        figures: bool = True,
    ) -> Basin:
        """The basin of attraction (``ambler basin``) over ``x = (name, lo, hi)`` and ``y`` on a
        ``grid = (nx, ny)``, walking each cell up to ``steps`` steps; the other state variables
        from ``at`` or the stable gait. ``ambler.dask.basin`` runs the same on a cluster."""
        return Basin(self._w.basin(*_basin_args(x, y, grid, steps, at), threads, None, figures))

    def contour(
        self,
        x: tuple[str, float | str, float | str],
        y: tuple[str, float | str, float | str],
        grid: tuple[int, int] = (11, 11),
        *,
        figures: bool = True,
    ) -> Contour:
        """Every gait over the parameters ``x = (name, lo, hi)`` and ``y`` on a ``grid = (nx, ny)``
        (``ambler contour``); ends may be strings like ``"10deg"``. ``ambler.dask.contour``
        runs the same on a cluster."""
        return Contour(self._w.contour(*_contour_args(x, y, grid), figures))

    def control(
        self,
        inputs: str | Sequence[str],
        *,
        footholds: Sequence[float] | None = None,
        exact: bool = False,
        q: float = 1.0,
        r: float = 1.0,
        steps: int | None = None,
        gait: str | None = None,
        perturb: Mapping[str, float] | None = None,
    ) -> Control:
        """Step-to-step control (``ambler control``) by the parameters ``inputs``: discrete LQR
        with ``Q = q I``, ``R = r`` (default), or with ``footholds`` McGeer's footfall law onto
        those positions (``exact``: then Newton on each stride)."""
        names = [inputs] if isinstance(inputs, str) else list(inputs)
        holds = None if footholds is None else [float(f) for f in footholds]
        return Control(
            self._w.control(names, holds, exact, float(q), float(r), steps, gait, _state_text(perturb))
        )

    def __repr__(self) -> str:
        return repr(self._w)


def _axis(a: tuple[str, float, float]) -> str:
    try:
        name, lo, hi = a
    except (TypeError, ValueError):
        raise ParameterError(f"an axis is (name, lo, hi), got {a!r}") from None
    return f"{name}:{float(lo)!r}:{float(hi)!r}"


class DiagramOptions(TypedDict, total=False):
    """The sizes of a bifurcation diagram (``ambler bifurcation``'s options), for
    :meth:`Walker.bifurcation` and ``ambler.dask.bifurcation``: ``points`` parameter values
    (default 101), evenly spaced or, with ``log``, in geometric progression; at each,
    ``transient`` steps dropped (200) and ``keep`` kept (32)."""

    points: int
    transient: int
    keep: int
    log: bool


def _diagram_args(
    param: str, from_: float | str, to: float | str, points: int = 101, transient: int = 200, keep: int = 32,
    log: bool = False,
) -> tuple[str, str, str, bool, int, int, int]:
    """A diagram's arguments as the native module takes them (``DiagramOptions``' defaults)."""
    return (param, _number(from_), _number(to), bool(log), int(points), int(transient), int(keep))


def _contour_args(x, y, grid) -> tuple[str, str, tuple[int, int]]:
    def axis(a):
        try:
            name, lo, hi = a
        except (TypeError, ValueError):
            raise ParameterError(f"an axis is (name, lo, hi), got {a!r}") from None
        return f"{name}:{_number(lo)}:{_number(hi)}"

    return axis(x), axis(y), _grid(grid)


def _grid(grid) -> tuple[int, int]:
    try:
        nx, ny = (int(g) for g in grid)
    except (TypeError, ValueError):
        raise ParameterError(f"grid is (nx, ny), got {grid!r}") from None
    return nx, ny


def _basin_args(x, y, grid, steps, at) -> tuple[str, str, tuple[int, int], int, str | None]:
    return _axis(x), _axis(y), _grid(grid), int(steps), _state_text(at)


def _rebuild(model: str, assignments: Sequence[str], integrator: str, tol: float | None) -> Walker:
    return Walker._wrap(_ambler.Walker(model, list(assignments), integrator, tol))
