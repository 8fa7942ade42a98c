//! The two-parameter contour map (`ambler contour`): computed here in one call, or as a
//! [`ContourTask`] whose rounds of jobs ([`ambler::gait::ContourRun`]) run anywhere, as JSON
//! text, and come back in order; either way the map is the library's, bit for bit.

use crate::Walker;
use crate::convert::vector;
use crate::errors::{from_ambler, parameter};
use ambler::gait::{
    ContourJob, ContourMap, ContourOutcome, ContourRun, FixedPoint, GridAxis, MAX_GRID_CELLS, Stride,
    axis_name, contour_csv, contour_job, contour_with_progress, parse_grid_axis,
};
use ambler::plots::contour_figures;
use ambler::walkers::Walker as W;
use ambler::with_walker;
use numpy::{PyArray1, PyArrayMethods};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use serde_json::{Value, json};
use std::any::Any;
use std::sync::Mutex;

/// The axes of a contour map from `NAME:LO:HI` texts and `(nx, ny)` cells, checked as
/// `ambler contour` checks them.
fn axes<const N: usize, M: W<N>>(
    w: &M,
    x: &str,
    y: &str,
    (nx, ny): (usize, usize),
) -> PyResult<(GridAxis, GridAxis)> {
    if !(1..=MAX_GRID_CELLS).contains(&nx) || !(1..=MAX_GRID_CELLS).contains(&ny) {
        return Err(parameter(format!("grid {nx}x{ny}: each side must be in [1, {MAX_GRID_CELLS}]")));
    }
    let x = parse_grid_axis(w, "x", x, nx).map_err(from_ambler)?;
    let y = parse_grid_axis(w, "y", y, ny).map_err(from_ambler)?;
    Ok((x, y))
}

/// The map in one call on this thread (`ambler contour`).
pub fn contour<'py>(
    py: Python<'py>,
    me: &Walker,
    x: &str,
    y: &str,
    grid: (usize, usize),
    figures: bool,
) -> PyResult<Bound<'py, PyDict>> {
    with_walker!(&me.walker, w => {
        let (x, y) = axes(w, x, y, grid)?;
        let q = ambler::progress::Quiet;
        let map = py.detach(|| contour_with_progress(w, &x, &y, me.options, &q)).map_err(from_ambler)?;
        contour_dict(py, w, &map, figures)
    })
}

/// The jobs `jobs` (JSON texts from [`ContourTask::jobs`]) computed on this thread, their
/// outcomes as JSON texts in the same order: one tile of a map split over many machines.
pub fn contour_jobs(
    py: Python<'_>,
    me: &Walker,
    x: &str,
    y: &str,
    grid: (usize, usize),
    jobs: Vec<String>,
) -> PyResult<Vec<String>> {
    with_walker!(&me.walker, w => {
        let (x, y) = axes(w, x, y, grid)?;
        let jobs = jobs.iter().map(|t| job_from_json(t)).collect::<PyResult<Vec<ContourJob<_>>>>()?;
        let outcomes = py.detach(|| {
            jobs.iter().map(|j| contour_job(w, &x, &y, me.options, j)).collect::<ambler::Result<Vec<_>>>()
        });
        Ok(outcomes.map_err(from_ambler)?.iter().map(|o| outcome_json(o).to_string()).collect())
    })
}

/// A contour map being computed round by round, on the client of a cluster.
#[pyclass(module = "ambler._ambler", frozen)]
pub struct ContourTask {
    walker: Walker,
    /// The library's `ContourRun<N>` for the walker's `N`.
    run: Mutex<Box<dyn Any + Send>>,
}

/// A new [`ContourTask`] over the axes, checked.
pub fn contour_task(me: &Walker, x: &str, y: &str, grid: (usize, usize)) -> PyResult<ContourTask> {
    with_walker!(&me.walker, w => {
        let (x, y) = axes(w, x, y, grid)?;
        let run: Box<dyn Any + Send> = Box::new(new_run(w, &x, &y)?);
        Ok(ContourTask { walker: me.clone(), run: Mutex::new(run) })
    })
}

fn new_run<const N: usize, M: W<N>>(w: &M, x: &GridAxis, y: &GridAxis) -> PyResult<ContourRun<N>> {
    ContourRun::new(w, x, y).map_err(from_ambler)
}

fn the_run<'a, const N: usize, M: W<N>>(_w: &M, run: &'a mut dyn Any) -> &'a mut ContourRun<N> {
    run.downcast_mut::<ContourRun<N>>().expect("a task's run has its walker's state size")
}

#[pymethods]
impl ContourTask {
    /// The next round of jobs as JSON texts (none when the map is done), with up to `ahead`
    /// gait searches run ahead of their turn.
    fn jobs(&self, ahead: usize) -> PyResult<Vec<String>> {
        let mut run = self.run.lock().expect("no panic while the run is held");
        with_walker!(&self.walker.walker, w => {
            let jobs = the_run(w, run.as_mut()).jobs(w, ahead).map_err(from_ambler)?;
            Ok(jobs.iter().map(|j| job_json(j).to_string()).collect())
        })
    }

    /// The outcomes (JSON texts from `Walker.contour_jobs`) of the last round's jobs, in order.
    fn apply(&self, outcomes: Vec<String>) -> PyResult<()> {
        let mut run = self.run.lock().expect("no panic while the run is held");
        with_walker!(&self.walker.walker, w => {
            let outs = outcomes.iter().map(|t| outcome_from_json(t)).collect::<PyResult<Vec<_>>>()?;
            the_run(w, run.as_mut()).apply(w, outs).map_err(from_ambler)
        })
    }

    /// The finished map, as `Walker.contour` gives it.
    fn result<'py>(&self, py: Python<'py>, figures: bool) -> PyResult<Bound<'py, PyDict>> {
        let run = self.run.lock().expect("no panic while the run is held");
        with_walker!(&self.walker.walker, w => {
            let mut copy = the_run_ref(w, run.as_ref()).clone();
            if !copy.jobs(w, 1).map_err(from_ambler)?.is_empty() {
                return Err(parameter("the contour map is not finished: a round of jobs is left".into()));
            }
            let map = copy.finish();
            contour_dict(py, w, &map, figures)
        })
    }
}

fn the_run_ref<'a, const N: usize, M: W<N>>(_w: &M, run: &'a dyn Any) -> &'a ContourRun<N> {
    run.downcast_ref::<ContourRun<N>>().expect("a task's run has its walker's state size")
}

/// The map as a dict: axes, families, and per family `(ny, nx)` arrays (NaN where the family
/// has no gait), the CSV of `ambler contour --out`, and the figures of `--plot` as SVG.
fn contour_dict<'py, const N: usize, M: W<N>>(
    py: Python<'py>,
    w: &M,
    map: &ContourMap<N>,
    figures: bool,
) -> PyResult<Bound<'py, PyDict>> {
    let out = PyDict::new(py);
    out.set_item("x_param", &map.x.param)?;
    out.set_item("y_param", &map.y.param)?;
    out.set_item("x_name", axis_name(w, &map.x))?;
    out.set_item("y_name", axis_name(w, &map.y))?;
    let xs: Vec<f64> = (0..map.x.cells).map(|i| map.x.value(i)).collect();
    let ys: Vec<f64> = (0..map.y.cells).map(|j| map.y.value(j)).collect();
    out.set_item("x", vector(py, &xs))?;
    out.set_item("y", vector(py, &ys))?;
    out.set_item("families", map.families.clone())?;
    out.set_item("state_names", w.state_names().to_vec())?;
    let (nx, ny) = (map.x.cells, map.y.cells);
    let families = PyList::empty(py);
    for f in 0..map.families.len() {
        let d = PyDict::new(py);
        let gaits: Vec<_> = map.cells.iter().map(|c| c.gaits[f].as_ref()).collect();
        let field = |v: &dyn Fn(&ambler::gait::ContourGait<N>) -> f64| -> PyResult<Bound<'py, PyAny>> {
            let vals: Vec<f64> = gaits.iter().map(|g| g.map_or(f64::NAN, v)).collect();
            Ok(PyArray1::from_vec(py, vals).reshape([ny, nx])?.into_any())
        };
        d.set_item("found", gaits.iter().map(|g| g.is_some()).collect::<Vec<_>>())?;
        d.set_item("period", field(&|g| g.gait.period)?)?;
        d.set_item("step_length", field(&|g| g.gait.step_length)?)?;
        d.set_item("speed", field(&|g| g.gait.speed)?)?;
        d.set_item("impulse_work", field(&|g| g.impulse_work)?)?;
        d.set_item("collision_loss", field(&|g| g.gait.collision_loss)?)?;
        let state: Vec<f64> =
            gaits.iter().flat_map(|g| g.map_or([f64::NAN; N], |g| g.gait.fixed_point.state)).collect();
        d.set_item("state", PyArray1::from_vec(py, state).reshape([ny, nx, N])?)?;
        d.set_item("stable", gaits.iter().map(|g| g.is_some_and(|g| g.gait.stable)).collect::<Vec<_>>())?;
        d.set_item("admissible", gaits.iter().map(|g| g.and_then(|g| g.admissible)).collect::<Vec<_>>())?;
        families.append(d)?;
    }
    out.set_item("gaits", families)?;
    out.set_item("csv", contour_csv(w, map))?;
    let figs: Vec<(String, String)> = if figures {
        py.detach(|| contour_figures(w, map).into_iter().map(|(n, f)| (n, f.to_svg())).collect())
    } else {
        Vec::new()
    };
    out.set_item("figures", figs)?;
    Ok(out)
}

// ---------------------------------------------------------------- JSON of jobs and outcomes

/// A float as JSON, the non-finite ones as strings (JSON numbers are finite).
fn num(v: f64) -> Value {
    if v.is_finite() { json!(v) } else { json!(v.to_string()) }
}

fn num_from(v: &Value) -> Result<f64, String> {
    match v {
        Value::Number(n) => n.as_f64().ok_or_else(|| format!("{n} is not a float")),
        Value::String(s) => s.parse::<f64>().map_err(|_| format!("'{s}' is not a float")),
        other => Err(format!("{other} is not a float")),
    }
}

fn nums(v: &[f64]) -> Value {
    Value::Array(v.iter().map(|&x| num(x)).collect())
}

fn state_from<const N: usize>(v: &Value) -> Result<[f64; N], String> {
    let a = v.as_array().ok_or("a state is not a list")?;
    let x = a.iter().map(num_from).collect::<Result<Vec<f64>, String>>()?;
    <[f64; N]>::try_from(x.as_slice()).map_err(|_| format!("a state has {} values, not {N}", x.len()))
}

fn states_from<const N: usize>(v: &Value) -> Result<Vec<[f64; N]>, String> {
    v.as_array().ok_or("not a list of states")?.iter().map(state_from).collect()
}

fn rows<const N: usize>(m: &[[f64; N]; N]) -> Value {
    Value::Array(m.iter().map(|r| nums(r)).collect())
}

fn rows_from<const N: usize>(v: &Value) -> Result<[[f64; N]; N], String> {
    let r = states_from::<N>(v)?;
    <[[f64; N]; N]>::try_from(r.as_slice()).map_err(|_| format!("a matrix has {} rows, not {N}", r.len()))
}

fn fixed_point_json<const N: usize>(fp: &FixedPoint<N>) -> Value {
    let s = &fp.stride;
    json!({
        "state": nums(&fp.state),
        "next": nums(&s.next),
        "pre": nums(&s.pre),
        "period": num(s.period),
        "switch_loss": num(s.switch_loss),
        "actuator_work": s.actuator_work.map(num),
        "stride_jacobian": s.jacobian.as_ref().map(rows),
        "jacobian": rows(&fp.jacobian),
        "iterations": fp.iterations,
        "residual": num(fp.residual),
    })
}

fn fixed_point_from<const N: usize>(v: &Value) -> Result<FixedPoint<N>, String> {
    let opt = |k: &str| (!v[k].is_null()).then(|| &v[k]);
    Ok(FixedPoint {
        state: state_from(&v["state"])?,
        stride: Stride {
            next: state_from(&v["next"])?,
            pre: state_from(&v["pre"])?,
            period: num_from(&v["period"])?,
            switch_loss: num_from(&v["switch_loss"])?,
            actuator_work: opt("actuator_work").map(num_from).transpose()?,
            jacobian: opt("stride_jacobian").map(rows_from).transpose()?,
        },
        jacobian: rows_from(&v["jacobian"])?,
        iterations: v["iterations"].as_u64().ok_or("no iterations")? as usize,
        residual: num_from(&v["residual"])?,
    })
}

fn job_json<const N: usize>(j: &ContourJob<N>) -> Value {
    match j {
        ContourJob::Search { cell } => json!({ "search": cell }),
        ContourJob::Follow { cell, guesses, taken } => json!({
            "follow": cell,
            "guesses": guesses.iter().map(|g| nums(g)).collect::<Vec<_>>(),
            "taken": taken.iter().map(|g| nums(g)).collect::<Vec<_>>(),
        }),
    }
}

fn job_from_json<const N: usize>(text: &str) -> PyResult<ContourJob<N>> {
    let bad = |e: String| parameter(format!("not a job of a contour map: {e}"));
    let v: Value = serde_json::from_str(text).map_err(|e| bad(e.to_string()))?;
    let cell = |k: &str| v[k].as_u64().map(|c| c as usize);
    if let Some(cell) = cell("search") {
        return Ok(ContourJob::Search { cell });
    }
    let Some(cell) = cell("follow") else { return Err(bad("neither a search nor a follow".into())) };
    Ok(ContourJob::Follow {
        cell,
        guesses: states_from(&v["guesses"]).map_err(bad)?,
        taken: states_from(&v["taken"]).map_err(bad)?,
    })
}

fn outcome_json<const N: usize>(o: &ContourOutcome<N>) -> Value {
    match o {
        ContourOutcome::Search(found) => {
            json!({ "search": found.iter().map(|(n, fp)| json!([n, fixed_point_json(fp)])).collect::<Vec<_>>() })
        }
        ContourOutcome::Follow(fp) => json!({ "follow": fp.as_ref().map(fixed_point_json) }),
    }
}

fn outcome_from_json<const N: usize>(text: &str) -> PyResult<ContourOutcome<N>> {
    let bad = |e: String| parameter(format!("not an outcome of a contour job: {e}"));
    let v: Value = serde_json::from_str(text).map_err(|e| bad(e.to_string()))?;
    if let Some(found) = v.get("search") {
        let found = found.as_array().ok_or_else(|| bad("a search's gaits are not a list".into()))?;
        let mut out = Vec::with_capacity(found.len());
        for g in found {
            let name = g[0].as_str().ok_or_else(|| bad("a gait has no name".into()))?;
            out.push((name.to_string(), fixed_point_from(&g[1]).map_err(bad)?));
        }
        return Ok(ContourOutcome::Search(out));
    }
    match v.get("follow") {
        Some(Value::Null) => Ok(ContourOutcome::Follow(None)),
        Some(fp) => Ok(ContourOutcome::Follow(Some(fixed_point_from(fp).map_err(bad)?))),
        None => Err(bad("neither a search nor a follow".into())),
    }
}
