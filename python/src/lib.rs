//! The native part of the `ambler` Python package: a walker and the library's analyses,
//! returning plain Python data (dicts, lists, numpy arrays) that `ambler/__init__.py` wraps
//! in result classes. Every analysis calls the same library function as the `ambler`
//! command with the same inputs, so the numbers are the command line's, bit for bit.

mod analyses;
mod contour;
mod convert;
mod errors;
mod gait;
mod human;
mod track;

use ambler::num::{Method, Options};
use ambler::walkers::{AnyWalker, Walker as _};
use ambler::with_walker;
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// A walker: a built-in model or a walker file, with parameters set, and the integrator
/// its analyses use.
#[pyclass(module = "ambler._ambler", frozen)]
#[derive(Clone)]
pub struct Walker {
    /// Model name or walker-file path, as given to `ambler MODEL`.
    model: String,
    /// `NAME=VALUE` assignments, as given to `--set`.
    assignments: Vec<String>,
    integrator: String,
    tol: Option<f64>,
    pub(crate) walker: AnyWalker,
    pub(crate) options: Options,
}

/// Tolerances of the adaptive methods accepted (the command line's `--tol` range).
const TOL_RANGE: (f64, f64) = (1e-14, 1e-2);

impl Walker {
    fn build(model: &str, assignments: Vec<String>, integrator: &str, tol: Option<f64>) -> PyResult<Self> {
        let walker = ambler::walkers::build(model, &assignments).map_err(errors::from_ambler)?;
        let Some(method) = Method::parse(integrator) else {
            return Err(errors::parameter(format!(
                "unknown integrator '{integrator}'; choose one of: euler, rk4, dopri5, dop853"
            )));
        };
        let mut options = Options { method, ..Options::default() };
        if let Some(t) = tol {
            if !(t.is_finite() && (TOL_RANGE.0..=TOL_RANGE.1).contains(&t)) {
                return Err(errors::parameter(format!(
                    "tol {} is outside its valid range [1e-14, 1e-2]",
                    ambler::io::shortest(t)
                )));
            }
            if !method.is_adaptive() {
                return Err(errors::parameter(format!(
                    "tol sets the tolerance of dopri5 and dop853; {} uses a fixed step",
                    method.name()
                )));
            }
            options.rtol = t;
            options.atol = t;
        }
        Ok(Walker { model: model.into(), assignments, integrator: integrator.into(), tol, walker, options })
    }
}

#[pymethods]
impl Walker {
    /// Build `model` with the assignments `NAME=VALUE` applied to its defaults.
    #[new]
    #[pyo3(signature = (model, assignments = Vec::new(), integrator = "dop853".to_string(), tol = None))]
    fn new(model: &str, assignments: Vec<String>, integrator: String, tol: Option<f64>) -> PyResult<Self> {
        Walker::build(model, assignments, &integrator, tol)
    }

    /// The same walker with one more assignment `NAME=VALUE`.
    fn with_assignment(&self, assignment: String) -> PyResult<Self> {
        let mut a = self.assignments.clone();
        a.push(assignment);
        Walker::build(&self.model, a, &self.integrator, self.tol)
    }

    #[getter]
    fn model(&self) -> String {
        self.model.clone()
    }
    #[getter]
    fn assignments(&self) -> Vec<String> {
        self.assignments.clone()
    }
    #[getter]
    fn integrator(&self) -> String {
        self.integrator.clone()
    }
    #[getter]
    fn tol(&self) -> Option<f64> {
        self.tol
    }
    /// The registry name of the walker (`compass`, `mcgeer-kneed`, ...).
    #[getter]
    fn name(&self) -> &'static str {
        with_walker!(&self.walker, w => w.name())
    }

    /// The parameters: a list of dicts with name, value, unit, min, max, range, kind,
    /// description.
    fn params<'py>(&self, py: Python<'py>) -> PyResult<Vec<Bound<'py, PyDict>>> {
        with_walker!(&self.walker, w => {
            let p = w.params();
            p.specs
                .iter()
                .zip(&p.values)
                .map(|(s, v)| {
                    let d = PyDict::new(py);
                    d.set_item("name", s.name)?;
                    d.set_item("value", *v)?;
                    d.set_item("unit", s.unit)?;
                    d.set_item("min", s.min)?;
                    d.set_item("max", s.max)?;
                    d.set_item("range", s.range_text())?;
                    d.set_item("kind", format!("{:?}", s.kind).to_lowercase())?;
                    d.set_item("description", s.description)?;
                    Ok(d)
                })
                .collect()
        })
    }

    /// Notes on the parameters derived from the ones set (the compass gait's `l = a + b`).
    fn derived(&self) -> Vec<String> {
        with_walker!(&self.walker, w => w.params().derived.clone())
    }

    /// `(names, units)` of the start-of-step state.
    fn state(&self) -> (Vec<&'static str>, Vec<&'static str>) {
        with_walker!(&self.walker, w => (w.state_names().to_vec(), w.state_units().to_vec()))
    }

    /// The walker's units: length, time, mass, energy.
    fn units(&self) -> (&'static str, &'static str, &'static str, &'static str) {
        let u = with_walker!(&self.walker, w => w.units());
        (u.length, u.time, u.mass, u.energy)
    }

    /// The ground slope [rad].
    fn slope(&self) -> f64 {
        with_walker!(&self.walker, w => w.slope())
    }

    fn cycle<'py>(&self, py: Python<'py>, figures: bool) -> PyResult<Bound<'py, PyDict>> {
        analyses::cycle(py, self, figures)
    }

    #[pyo3(signature = (steps, start, perturb, sample_dt, figures))]
    fn simulate<'py>(
        &self,
        py: Python<'py>,
        steps: usize,
        start: &str,
        perturb: Option<&str>,
        sample_dt: f64,
        figures: bool,
    ) -> PyResult<Bound<'py, PyDict>> {
        analyses::simulate(py, self, steps, start, perturb, sample_dt, figures)
    }

    #[pyo3(signature = (param, from_, to, log, max_period, figures))]
    #[allow(clippy::too_many_arguments)]
    fn sweep<'py>(
        &self,
        py: Python<'py>,
        param: &str,
        from_: &str,
        to: &str,
        log: bool,
        max_period: usize,
        figures: bool,
    ) -> PyResult<Bound<'py, PyDict>> {
        analyses::sweep(py, self, param, (from_, to), log, max_period, figures)
    }

    /// The brute-force bifurcation diagram, computed here, or assembled from `parts` (the JSON
    /// texts of consecutive parts from `bifurcation_part`, in order) when given.
    #[pyo3(signature = (diagram, figures, parts = None))]
    fn bifurcation<'py>(
        &self,
        py: Python<'py>,
        diagram: Diagram,
        figures: bool,
        parts: Option<Vec<String>>,
    ) -> PyResult<Bound<'py, PyDict>> {
        analyses::bifurcation(py, self, &diagram.args(), parts, figures)
    }

    /// The gait walked from, its state and the parameter values of a bifurcation diagram: the
    /// gait search's part of it, done once for all its parts.
    fn bifurcation_plan(&self, py: Python<'_>, diagram: Diagram) -> PyResult<analyses::DiagramPlan> {
        analyses::bifurcation_plan(py, self, &diagram.args())
    }

    /// Consecutive values of a bifurcation diagram walked from `start` (the attractor the
    /// values before them left), as JSON text with the attractor the next part starts from.
    fn bifurcation_part(
        &self,
        py: Python<'_>,
        param: &str,
        transient: usize,
        keep: usize,
        values: Vec<f64>,
        start: Vec<f64>,
    ) -> PyResult<String> {
        analyses::bifurcation_part(py, self, param, (transient, keep), values, start)
    }

    /// The cells `start..stop` of a basin (row-major, x fastest) as JSON text, classified on
    /// this thread: one tile of a basin split over many machines.
    /// With `plan` (from `basin_plan`) the gait search is not repeated.
    #[pyo3(signature = (x, y, grid, steps, at, start, stop, plan = None))]
    #[allow(clippy::too_many_arguments)]
    fn basin_cells(
        &self,
        py: Python<'_>,
        x: &str,
        y: &str,
        grid: (usize, usize),
        steps: usize,
        at: Option<&str>,
        start: usize,
        stop: usize,
        plan: Option<analyses::BasinPlan>,
    ) -> PyResult<String> {
        analyses::basin_cells(py, self, &analyses::BasinArgs { x, y, grid, steps, at }, (start, stop), plan)
    }

    /// The base state and the attractors `(name, points)` of a basin: the gait search's part
    /// of it, done once for all its tiles.
    fn basin_plan(
        &self,
        py: Python<'_>,
        x: &str,
        y: &str,
        grid: (usize, usize),
        steps: usize,
        at: Option<&str>,
    ) -> PyResult<analyses::BasinPlan> {
        analyses::basin_plan(py, self, &analyses::BasinArgs { x, y, grid, steps, at })
    }

    /// The basin, computed on `threads` threads, or assembled from `cells` (the JSON texts of
    /// consecutive tiles, in order) when given.
    #[pyo3(signature = (x, y, grid, steps, at, threads, cells, figures))]
    #[allow(clippy::too_many_arguments)]
    fn basin<'py>(
        &self,
        py: Python<'py>,
        x: &str,
        y: &str,
        grid: (usize, usize),
        steps: usize,
        at: Option<&str>,
        threads: Option<usize>,
        cells: Option<Vec<String>>,
        figures: bool,
    ) -> PyResult<Bound<'py, PyDict>> {
        analyses::basin(py, self, &analyses::BasinArgs { x, y, grid, steps, at }, threads, cells, figures)
    }

    /// The contour map over the parameters `x` and `y` (`NAME:LO:HI`) on `grid = (nx, ny)`
    /// cells, computed here (`ambler contour`).
    fn contour<'py>(
        &self,
        py: Python<'py>,
        x: &str,
        y: &str,
        grid: (usize, usize),
        figures: bool,
    ) -> PyResult<Bound<'py, PyDict>> {
        contour::contour(py, self, x, y, grid, figures)
    }

    /// The same map as a task computed round by round: its jobs run anywhere
    /// (`contour_jobs`), their outcomes given back in order.
    fn contour_task(&self, x: &str, y: &str, grid: (usize, usize)) -> PyResult<contour::ContourTask> {
        contour::contour_task(self, x, y, grid)
    }

    /// Jobs of a contour map's round (JSON texts from `ContourTask.jobs`) computed on this
    /// thread, their outcomes as JSON texts in order: one tile of a map split over machines.
    fn contour_jobs(
        &self,
        py: Python<'_>,
        x: &str,
        y: &str,
        grid: (usize, usize),
        jobs: Vec<String>,
    ) -> PyResult<Vec<String>> {
        contour::contour_jobs(py, self, x, y, grid, jobs)
    }

    /// Step-to-step control of a gait by the parameters `inputs`: LQR with weights `(q, r)`
    /// when `footholds` is `None`, else McGeer's footfall law onto the footholds.
    #[pyo3(signature = (inputs, footholds, exact, q, r, steps, gait, perturb))]
    #[allow(clippy::too_many_arguments)]
    fn control<'py>(
        &self,
        py: Python<'py>,
        inputs: Vec<String>,
        footholds: Option<Vec<f64>>,
        exact: bool,
        q: f64,
        r: f64,
        steps: Option<usize>,
        gait: Option<&str>,
        perturb: Option<&str>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let kind = match footholds {
            Some(footholds) => {
                // checked as a footholds file is: finite, increasing, at least one
                let text: Vec<String> = footholds.iter().map(|v| format!("{v:?}")).collect();
                let footholds =
                    ambler::control::read_footholds(&text.join("\n")).map_err(errors::from_ambler)?;
                analyses::ControlKind::Footfall { footholds, exact }
            }
            None if exact => {
                return Err(errors::parameter(
                    "exact refines footfall control; it does nothing with LQR".into(),
                ));
            }
            None => analyses::ControlKind::Lqr { q, r },
        };
        analyses::control(py, self, inputs, kind, steps, gait, perturb)
    }

    fn __repr__(&self) -> String {
        let set: String = self.assignments.iter().map(|a| format!(", {a:?}")).collect();
        format!("Walker({:?}{set})", self.model)
    }
}

/// A bifurcation diagram's arguments as `ambler/__init__.py`'s `_diagram_args` gives them:
/// `(param, from, to, log, points, transient, keep)`.
#[derive(FromPyObject)]
struct Diagram(String, String, String, bool, usize, usize, usize);

impl Diagram {
    fn args(&self) -> analyses::DiagramArgs<'_> {
        let Diagram(param, from, to, log, points, transient, keep) = self;
        analyses::DiagramArgs {
            param,
            range: (from, to),
            log: *log,
            points: *points,
            transient: *transient,
            keep: *keep,
        }
    }
}

#[pymodule]
fn _ambler(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<Walker>()?;
    m.add_class::<contour::ContourTask>()?;
    m.add_function(wrap_pyfunction!(models, m)?)?;
    m.add_function(wrap_pyfunction!(gait::gait_trial, m)?)?;
    m.add_function(wrap_pyfunction!(human::human_inverse, m)?)?;
    m.add_function(wrap_pyfunction!(human::human_simulate, m)?)?;
    m.add_function(wrap_pyfunction!(human::seven_link, m)?)?;
    m.add_function(wrap_pyfunction!(track::track, m)?)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}

/// The built-in models and walker files: `(name, title, source)`.
#[pyfunction]
fn models() -> Vec<(String, String, String)> {
    let built_in = ambler::walkers::MODELS.iter().map(|m| (m.name.into(), m.title.into(), m.source.into()));
    let files = ambler::walkers::FILE_MODELS.iter().filter_map(|(n, _)| {
        ambler::walkers::file_model_info(n)
            .ok()
            .flatten()
            .map(|m| (m.name.to_string(), m.title.to_string(), m.source.to_string()))
    });
    built_in.chain(files).collect()
}
