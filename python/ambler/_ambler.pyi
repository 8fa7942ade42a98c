"""Type stubs of the native module. Use the wrappers in ``ambler`` (``ambler.Walker``): these
functions return plain dicts that the wrappers turn into result classes."""

from typing import Any

# (param, from, to, log, points, transient, keep), as ambler._diagram_args gives it
Diagram = tuple[str, str, str, bool, int, int, int]

__version__: str

def models() -> list[tuple[str, str, str]]: ...
def gait_trial(
    file: str,
    mass: float | None = None,
    cutoff: float | None = None,
    filter: str | None = None,
    segments: str | None = None,
    preset: str | None = None,
    side: str = "both",
    joint_centres: str = "markers",
) -> dict[str, Any]: ...
def human_inverse(file: str, body: str | None = None) -> dict[str, Any]: ...
def human_simulate(
    file: str,
    body: str | None = None,
    track: str = "none",
    kp: float | None = None,
    kd: float | None = None,
    moments: str = "plates",
    gravity: float | None = None,
    stride: int = 1,
    tol: float = 1e-8,
    integrator: str = "dop853",
) -> dict[str, Any]: ...
def seven_link(
    trial: str,
    body: str,
    stride: int,
    strides: int,
    integrator: str,
    dt: float,
    tol: float,
    k: float | None,
    c: float | None,
    fit: bool,
    tracked: bool,
    kp: float,
    kd: float,
    euler_steps: bool,
    kc_table: bool,
) -> dict[str, Any]: ...
def track(
    frames: str,
    markers: str,
    fps: float | None = None,
    fill: str | None = None,
    compare: str | None = None,
    set: list[str] = ...,
) -> dict[str, Any]: ...

class ContourTask:
    def jobs(self, ahead: int) -> list[str]: ...
    def apply(self, outcomes: list[str]) -> None: ...
    def result(self, figures: bool) -> dict[str, Any]: ...

class Walker:
    def __init__(
        self, model: str, assignments: list[str] = ..., integrator: str = "dop853", tol: float | None = None
    ) -> None: ...
    def with_assignment(self, assignment: str) -> Walker: ...
    @property
    def model(self) -> str: ...
    @property
    def assignments(self) -> list[str]: ...
    @property
    def integrator(self) -> str: ...
    @property
    def tol(self) -> float | None: ...
    @property
    def name(self) -> str: ...
    def params(self) -> list[dict[str, Any]]: ...
    def derived(self) -> list[str]: ...
    def state(self) -> tuple[list[str], list[str]]: ...
    def units(self) -> tuple[str, str, str, str]: ...
    def slope(self) -> float: ...
    def cycle(self, figures: bool) -> dict[str, Any]: ...
    def simulate(
        self, steps: int, start: str, perturb: str | None, sample_dt: float, figures: bool
    ) -> dict[str, Any]: ...
    def sweep(
        self, param: str, from_: str, to: str, log: bool, max_period: int, figures: bool
    ) -> dict[str, Any]: ...
    def bifurcation(
        self, diagram: Diagram, figures: bool, parts: list[str] | None = None
    ) -> dict[str, Any]: ...
    def bifurcation_plan(self, diagram: Diagram) -> tuple[str, list[float], list[float]]: ...
    def bifurcation_part(
        self, param: str, transient: int, keep: int, values: list[float], start: list[float]
    ) -> str: ...
    def basin_cells(
        self,
        x: str,
        y: str,
        grid: tuple[int, int],
        steps: int,
        at: str | None,
        start: int,
        stop: int,
        plan: tuple[list[float], list[tuple[str, list[list[float]]]]] | None = None,
    ) -> str: ...
    def basin(
        self,
        x: str,
        y: str,
        grid: tuple[int, int],
        steps: int,
        at: str | None,
        threads: int | None,
        cells: list[str] | None,
        figures: bool,
    ) -> dict[str, Any]: ...
    def contour(self, x: str, y: str, grid: tuple[int, int], figures: bool) -> dict[str, Any]: ...
    def contour_task(self, x: str, y: str, grid: tuple[int, int]) -> ContourTask: ...
    def contour_jobs(self, x: str, y: str, grid: tuple[int, int], jobs: list[str]) -> list[str]: ...
    def control(
        self,
        inputs: list[str],
        footholds: list[float] | None,
        exact: bool,
        q: float,
        r: float,
        steps: int | None,
        gait: str | None,
        perturb: str | None,
    ) -> dict[str, Any]: ...
    def basin_plan(
        self, x: str, y: str, grid: tuple[int, int], steps: int, at: str | None
    ) -> tuple[list[float], list[tuple[str, list[list[float]]]]]: ...
