"""A basin split into tiles on a LocalCluster of 2 workers is the single-machine basin, bit for
bit, whatever the number of tiles; tiles written to a directory make a lost run resume."""

import json
import os

import pytest

import ambler

distributed = pytest.importorskip("dask.distributed")
import ambler.dask  # noqa: E402

X = ("theta", 0.17, 0.21)
Y = ("theta_dot", -0.25, -0.15)
GRID = (12, 10)


@pytest.fixture(scope="module")
def single():
    return ambler.Walker("simplest").basin(X, Y, GRID, steps=30, figures=False)


def test_tiles_assemble_to_the_single_machine_basin(client, single):
    w = ambler.Walker("simplest")
    assert len({o for o in single.outcome.flat}) >= 2
    for tiles in (1, 7, 120):
        b = ambler.dask.basin(client, w, X, Y, GRID, steps=30, tiles=tiles, figures=False)
        assert b == single, f"{tiles} tiles"
        assert (b.steps == single.steps).all() and (b.outcome == single.outcome).all()


def test_a_lost_run_resumes_from_its_tiles(client, single, tmp_path):
    w = ambler.Walker("simplest")
    d = tmp_path / "tiles"
    b = ambler.dask.basin(client, w, X, Y, GRID, steps=30, tiles=6, directory=d, figures=False)
    assert b == single
    files = sorted(p.name for p in d.glob("tile-*.json"))
    assert files == [f"tile-{i:06d}.json" for i in range(6)]
    # a run that stopped after four tiles: two are missing, and one kept tile is marked so
    # that recomputing it would show
    (d / "tile-000001.json").unlink()
    (d / "tile-000004.json").unlink()
    kept = json.loads((d / "tile-000002.json").read_text())
    before = os.stat(d / "tile-000002.json").st_mtime_ns
    resumed = ambler.dask.basin(client, w, X, Y, GRID, steps=30, tiles=6, directory=d, figures=False)
    assert resumed == single
    assert os.stat(d / "tile-000002.json").st_mtime_ns == before
    assert json.loads((d / "tile-000002.json").read_text()) == kept
    assert (d / "tile-000001.json").exists() and (d / "tile-000004.json").exists()


def test_a_directory_of_another_basin_is_refused(client, tmp_path):
    w = ambler.Walker("simplest")
    d = tmp_path / "tiles"
    ambler.dask.basin(client, w, X, Y, (4, 3), steps=5, tiles=2, directory=d, figures=False)
    with pytest.raises(ambler.ParameterError, match="holds the tiles of another basin"):
        ambler.dask.basin(client, w, X, Y, (4, 3), steps=6, tiles=2, directory=d, figures=False)


def test_bad_tile_counts_are_refused(client):
    with pytest.raises(ambler.ParameterError, match=r"tiles 0 is outside its valid range \[1, 12\]"):
        ambler.dask.basin(client, ambler.Walker("simplest"), X, Y, (4, 3), tiles=0)
