"""Every number of the Python results equals the command line's `--json` (or CSV) output
exactly: both call the same library code with the same inputs, and serde_json and the CSV
writer print the shortest text that reads back to the same float."""

import csv
import json
import math

import numpy as np
import pytest

import ambler

# one walker of each kind: scaled point-mass, SI compass, kneed walker file, rimless wheel
CYCLE_MODELS = [("simplest", {}), ("compass", {"slope": 0.05}), ("mcgeer-kneed", {}), ("rimless", {})]


def same(a, b, what):
    """`a == b` exactly, for floats, lists and arrays (NaN, an empty CSV cell, equals NaN)."""
    a = np.asarray(a)
    b = np.asarray(b)
    assert a.shape == b.shape, f"{what}: shape {a.shape} != {b.shape}"
    assert np.array_equal(a, b, equal_nan=a.dtype.kind in "fc"), f"{what}: {a} != {b} (max difference {np.max(np.abs(a - b))})"


@pytest.mark.parametrize("model,params", CYCLE_MODELS)
def test_cycle_is_the_command_lines(model, params, ambler_cli):
    w = ambler.Walker(model, **params)
    cli = json.loads(ambler_cli("cycle", *w.cli_args, "--json"))
    gaits = w.cycle(figures=False)
    assert len(gaits) == len(cli["gaits"]) >= 1
    names = w.state_names
    for g, c in zip(gaits, cli["gaits"]):
        assert g.name == c["name"]
        same(g.state, [c["state"][n] for n in names], "state")
        same(g.pre_impact_state, [c["pre_impact_state"][n] for n in names], "pre-impact state")
        for k in ("period", "step_length", "speed", "collision_loss", "switch_loss", "cost_of_transport",
                  "spectral_radius", "residual"):
            assert getattr(g, k) == c[k], k
        assert g.newton_iterations == c["newton_iterations"]
        assert g.stable == c["stable"]
        same(g.multipliers.real, [e[0] for e in c["eigenvalues"]], "multipliers (real)")
        same(g.multipliers.imag, [e[1] for e in c["eigenvalues"]], "multipliers (imaginary)")
        same(g.eigenvectors.real, [[z[0] for z in v] for v in c["eigenvectors"]], "eigenvectors (real)")
        same(g.eigenvectors.imag, [[z[1] for z in v] for v in c["eigenvectors"]], "eigenvectors (imaginary)")
        assert g.mode_names == c.get("mode_names", [])


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


def cell(text):
    """A CSV cell as a float: empty for a non-finite value."""
    return float(text) if text else math.nan


@pytest.mark.parametrize("model,params", [("compass", {}), ("mcgeer-kneed", {})])
def test_simulate_is_the_command_lines(model, params, ambler_cli, tmp_path):
    w = ambler.Walker(model, **params)
    perturb = {w.state_names[1]: 0.01}
    walk = w.simulate(6, perturb=perturb, sample_dt=0.05)
    ambler_cli("simulate", *w.cli_args, "--steps", "6", "--perturb", f"{w.state_names[1]}=0.01",
               "--sample-dt", "0.05", "--out", str(tmp_path / "steps.csv"), "--samples", str(tmp_path / "s.csv"))
    header, rows = read_csv(tmp_path / "steps.csv")
    assert len(rows) == len(walk.steps["step"]) == 6
    for col, name in enumerate(header):
        key = name.split(" [")[0]
        if key.startswith(("min_", "max_")):
            continue  # per-step extremes of the sampled quantities: in `samples` here
        values = [cell(r[col]) for r in rows]
        key = name if name in walk.steps else key
        same(walk.steps[key], values, f"steps: {name}")
    header, rows = read_csv(tmp_path / "s.csv")
    assert len(rows) == len(walk.samples["time"]) > 6
    for col, name in enumerate(header):
        key = name if name in walk.samples else name.split(" [")[0]
        if key == "mode":
            assert list(walk.samples["mode"]) == [r[col] for r in rows]
        else:
            same(walk.samples[key], [cell(r[col]) for r in rows], f"samples: {name}")


def test_sweep_is_the_command_lines(ambler_cli):
    w = ambler.Walker("simplest")
    s = w.sweep("slope", 0.008, 0.0095, figures=False)
    cli = json.loads(ambler_cli("sweep", *w.cli_args, "--param", "slope", "--from", "0.008", "--to", "0.0095", "--json"))
    assert len(s.branches) == len(cli["branches"]) >= 2
    names = w.state_names
    for b, c in zip(s.branches, cli["branches"]):
        assert (b.gait, b.period_multiple, b.parent, b.end) == (c["gait"], c["period_multiple"], c.get("parent"), c["end"])
        pts = c["points"]
        same(b.values, [p["value"] for p in pts], "values")
        same(b.states, [[p["state"][n] for n in names] for p in pts], "states")
        same(b.periods, [p["period"] for p in pts], "periods")
        same(b.stable, [p["stable"] for p in pts], "stable")
        for e, p in zip(b.eigenvalues, pts):
            same(np.stack([e.real, e.imag], axis=1), p["eigenvalues"], "eigenvalues")
    assert len(s.bifurcations) == len(cli["bifurcations"])
    assert s.notes == cli["notes"]


def test_bifurcation_is_the_command_lines(ambler_cli):
    w = ambler.Walker("simplest")
    d = w.bifurcation("slope", 0.008, 0.012, points=5, transient=20, keep=4, figures=False)
    cli = json.loads(ambler_cli("bifurcation", *w.cli_args, "--param", "slope", "--from", "0.008", "--to", "0.012",
                                "--points", "5", "--transient", "20", "--keep", "4", "--json"))
    assert d.gait == cli["started_from"]
    for v, kept, period, c in zip(d.values, d.kept, d.periods, cli["columns"], strict=True):
        assert v == c["value"]
        assert period == c.get("period")
        same(kept, [[s[n] for n in w.state_names] for s in c["states"]], f"kept states at {v}")


def test_basin_is_the_command_lines(ambler_cli, tmp_path):
    w = ambler.Walker("simplest")
    g = [g for g in w.cycle(figures=False) if g.stable][0]
    x = ("theta", float(g.state[0] - 0.02), float(g.state[0] + 0.02))
    y = ("theta_dot", float(g.state[1] - 0.05), float(g.state[1] + 0.05))
    b = w.basin(x, y, (9, 7), steps=40)
    ambler_cli("basin", *w.cli_args, "--x", f"theta:{x[1]!r}:{x[2]!r}", "--y", f"theta_dot:{y[1]!r}:{y[2]!r}",
               "--grid", "9x7", "--steps", "40", "--out", str(tmp_path / "cells.csv"))
    header, rows = read_csv(tmp_path / "cells.csv")
    assert len(rows) == b.outcome.size == 63
    assert len({r[2] for r in rows}) >= 2, "the slice should hold more than one outcome"
    for k, r in enumerate(rows):
        j, i = divmod(k, 9)
        assert (float(r[0]), float(r[1])) == (b.x[i], b.y[j])
        assert r[2] == b.outcome[j, i]
        assert r[3] == (b.gait[j, i] if b.outcome[j, i] == "converged" else "")
        assert int(r[5]) == b.steps[j, i]


def test_control_lqr_is_the_command_lines(ambler_cli):
    w = ambler.Walker("simplest", slope=0.0, pushoff=0.02)
    c = w.control("pushoff", perturb={"theta_dot": -2e-4}, steps=12)
    cli = json.loads(ambler_cli("control", *w.cli_args, "--input", "pushoff", "--lqr",
                                "--perturb", "theta_dot=-2e-4", "--steps", "12", "--json"))
    assert c.gait == cli["gait"] and c.u_star == cli["u_star"]
    same(c.b, cli["b"], "B")
    same(c.c, cli["c"], "C")
    same(c.d, cli["d"], "D")
    same(c.gain, cli["design"]["gain"], "LQR gain")
    same(np.stack([c.closed_loop_multipliers.real, c.closed_loop_multipliers.imag], axis=1),
         cli["design"]["closed_loop_eigenvalues"], "closed-loop multipliers")
    steps = cli["steps"]
    assert len(steps) == len(c.step) == 12
    same(c.input, [s["inputs"] for s in steps], "inputs")
    same(c.start, [s["start"] for s in steps], "start states")
    same(c.step_length, [s["step_length"] for s in steps], "step lengths")
    same(c.state_error, [s["state_error"] for s in steps], "state errors")
    same(c.collision_loss, [s["energy"]["collision_loss"] for s in steps], "collision loss")


def test_control_footfall_is_the_command_lines(ambler_cli):
    import pathlib

    holds_file = pathlib.Path(__file__).resolve().parents[2] / "docs" / "footholds-compass.txt"
    holds = [float(line.split("#")[0]) for line in holds_file.read_text().splitlines() if line.split("#")[0].strip()]
    w = ambler.Walker("compass", slope="3deg")
    c = w.control("hip_torque", footholds=holds)
    cli = json.loads(ambler_cli("control", *w.cli_args, "--input", "hip_torque", "--footholds", str(holds_file), "--json"))
    steps = cli["steps"]
    assert len(steps) == len(c.step) == len(holds)
    same(c.input, [s["inputs"] for s in steps], "inputs")
    same(c.foothold, [s["foothold"] for s in steps], "footholds reached")
    same(c.start, [s["start"] for s in steps], "start states")
