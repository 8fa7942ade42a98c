"""A contour map computed in rounds of tiles on a LocalCluster is the single-machine map and
the command line's `--out` CSV, bit for bit, on 1 or 2 workers, whatever the number of tiles
or the order they finish in; tiles written to a directory make a lost run resume."""

import csv
import io
import json
import os
import random
import re

import numpy as np
import pytest

import ambler

distributed = pytest.importorskip("dask.distributed")
import ambler.dask  # noqa: E402

# the level simplest walker pushed off with a given work in a given direction
# (docs/powered-walking.md): three gait families, and a third of the grid with no gait,
# where the gait search runs cell after cell
SET = ["slope=0"]
X = ("pushoff_work", 1e-4, 1e-3)
Y = ("pushoff_angle", -0.5, 0.3)
GRID = (10, 9)
CLI = ["simplest", "--set", "slope=0", "--x", "pushoff_work:1e-4:1e-3", "--y", "pushoff_angle:-0.5:0.3", "--grid", "10x9"]


def walker():
    return ambler.Walker("simplest", slope=0)


@pytest.fixture(scope="module")
def single():
    return walker().contour(X, Y, GRID, figures=False)


def test_one_call_is_the_command_line_csv(single, ambler_cli, tmp_path):
    out = tmp_path / "cells.csv"
    ambler_cli("contour", *CLI, "--out", str(out))
    assert single.csv == out.read_text()
    assert len(single.families) >= 2
    # the arrays hold the CSV's numbers: row j, column i, in the shortest exact form
    rows = list(csv.reader(io.StringIO(single.csv)))
    head = rows[0]
    col = {h.split(" [")[0]: k for k, h in enumerate(head)}
    found = 0
    for r in rows[1:]:
        i = int(np.flatnonzero(single.x == float(r[0]))[0])
        j = int(np.flatnonzero(single.y == float(r[1]))[0])
        fam = single.families[r[2]]
        assert fam.found[j, i] == (r[3] == "true")
        if r[3] == "true":
            found += 1
            assert fam.period[j, i] == float(r[col["period"]])
            assert fam.speed[j, i] == float(r[col["speed"]])
            assert fam.state[j, i, 0] == float(r[col["theta"]])
            assert fam.stable[j, i] == (r[col["stable"]] == "true")
        else:
            assert np.isnan(fam.period[j, i])
    assert 0 < found < len(rows) - 1


@pytest.mark.parametrize("tiles", [1, 3, 16])
def test_tiles_on_two_workers_are_the_one_call_map(client, single, tiles):
    m = ambler.dask.contour(client, walker(), X, Y, GRID, tiles=tiles, figures=False)
    assert m == single
    for name, fam in single.families.items():
        got = m.families[name]
        for field in ("period", "speed", "state", "impulse_work", "collision_loss"):
            assert np.array_equal(getattr(got, field), getattr(fam, field), equal_nan=True), (name, field)


def test_one_worker_and_shuffled_finishing_give_the_same_map(client, client_1, single, monkeypatch):
    assert ambler.dask.contour(client_1, walker(), X, Y, GRID, tiles=4, figures=False) == single
    # tasks finishing in any order: every round's tiles handed back shuffled
    real = distributed.as_completed
    rng = random.Random(7)

    def shuffled(futures):
        fs = list(real(futures))
        rng.shuffle(fs)
        return fs

    monkeypatch.setattr(distributed, "as_completed", shuffled)
    assert ambler.dask.contour(client, walker(), X, Y, GRID, tiles=5, figures=False) == single


def test_a_lost_run_resumes_from_its_tiles(client, single, tmp_path):
    d = tmp_path / "tiles"
    m = ambler.dask.contour(client, walker(), X, Y, GRID, tiles=4, directory=d, figures=False)
    assert m == single
    files = sorted(d.glob("tile-*.json"))
    assert len(files) > 8
    # a run that stopped part way: the last tiles and one in the middle are missing; a kept
    # tile must be read, not recomputed
    for f in files[-3:] + [files[len(files) // 2]]:
        f.unlink()
    kept = files[2]
    before = os.stat(kept).st_mtime_ns
    text = kept.read_text()
    resumed = ambler.dask.contour(client, walker(), X, Y, GRID, tiles=4, directory=d, figures=False)
    assert resumed == single
    assert os.stat(kept).st_mtime_ns == before and kept.read_text() == text
    assert sorted(d.glob("tile-*.json")) == files
    t = json.loads(text)
    assert t["jobs"] and len(t["jobs"]) == len(t["outcomes"])
    # another run's directory is refused
    with pytest.raises(ambler.ParameterError, match="another contour map"):
        ambler.dask.contour(client, walker(), X, Y, (10, 8), tiles=4, directory=d, figures=False)


def test_figures_are_the_command_lines(single):
    m = walker().contour(X, Y, GRID)
    assert m == single
    names = [f"{n}-{q}" for n in m.families for q in ("speed", "period", "start-angle")]
    assert [f.name for f in m.figures] == names
    assert m._repr_svg_().startswith("<svg")


@pytest.mark.parametrize(
    "x, y, grid, cli_x, cli_y, cli_grid, want",
    [
        (("pushoff", 0.01, 3), ("pushoff_angle", 0, 0.1), (2, 2), "pushoff:0.01:3", "pushoff_angle:0:0.1", "2x2", "outside its valid range [0, 1]"),
        (("pushoff", 0.01, 0.02), ("pushoff", 0.01, 0.02), (2, 2), "pushoff:0.01:0.02", "pushoff:0.01:0.02", "2x2", "different parameters"),
        (("push", 0, 0.1), ("pushoff_angle", 0, 0.1), (2, 2), "push:0:0.1", "pushoff_angle:0:0.1", "2x2", "has no parameter 'push'"),
        (("pushoff", 0.01, 0.01), ("pushoff_angle", 0, 0.1), (2, 2), "pushoff:0.01:0.01", "pushoff_angle:0:0.1", "2x2", "must not be empty"),
    ],
)
def test_bad_arguments_raise_the_library_message(client, ambler_cli, x, y, grid, cli_x, cli_y, cli_grid, want):
    import subprocess

    from conftest import _binary

    w = ambler.Walker("simplest", slope=0)
    p = subprocess.run(
        [str(_binary()), "contour", "simplest", "--set", "slope=0", "--x", cli_x, "--y", cli_y, "--grid", cli_grid],
        capture_output=True,
        text=True,
    )
    assert p.returncode != 0
    for run in (lambda: w.contour(x, y, grid), lambda: ambler.dask.contour(client, w, x, y, grid)):
        with pytest.raises(ambler.ParameterError, match=re.escape(want)) as e:
            run()
        # the library's message: the command line's, the axis named without the flag's dashes
        assert str(e.value) in p.stderr.replace("--x", "x").replace("--y", "y")


def test_bad_sizes_raise_parameter_errors(client):
    w = ambler.Walker("simplest", slope=0)
    with pytest.raises(ambler.ParameterError, match=r"\[1, 200\]"):
        w.contour(X, Y, (0, 3))
    with pytest.raises(ambler.ParameterError, match="tiles 0 is outside its valid range"):
        ambler.dask.contour(client, w, X, Y, GRID, tiles=0)
    with pytest.raises(ambler.ParameterError, match="an axis is"):
        w.contour(("pushoff", 0.1), Y, GRID)
