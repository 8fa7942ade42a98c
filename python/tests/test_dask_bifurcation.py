"""A bifurcation diagram cut into tiles of parameter values on a LocalCluster of 2 workers is
the single-machine diagram, bit for bit, whatever the number of tiles; tiles written to a
directory make a lost run resume from the attractor its last kept tile left."""

import json
import os

import numpy as np
import pytest

import ambler

distributed = pytest.importorskip("dask.distributed")
import ambler.dask  # noqa: E402

# the simplest walker's period doubling (Garcia et al. 1998, Fig. 5) and its fall
ARGS = ("slope", 0.014, 0.0195)
KW = dict(points=12, transient=40, keep=8)


@pytest.fixture(scope="module")
def single():
    return ambler.Walker("simplest").bifurcation(*ARGS, **KW, figures=False)


def same(a, b):
    assert a.gait == b.gait and a.param == b.param
    assert np.array_equal(a.values, b.values)
    assert a.periods == b.periods and a.failures == b.failures
    assert len(a.kept) == len(b.kept)
    for x, y in zip(a.kept, b.kept):
        assert x.shape == y.shape and np.array_equal(x, y)


def test_tiles_assemble_to_the_single_machine_diagram(client, single):
    # the diagram has more than one behaviour: a period 1 and a longer period or a fall
    assert len({p for p in single.periods}) >= 2 or any(single.failures)
    w = ambler.Walker("simplest")
    for tiles in (1, 5, 12):
        d = ambler.dask.bifurcation(client, w, *ARGS, **KW, tiles=tiles, figures=False)
        same(d, single)


def test_a_lost_run_resumes_from_its_tiles(client, single, tmp_path):
    w = ambler.Walker("simplest")
    d = tmp_path / "tiles"
    first = ambler.dask.bifurcation(client, w, *ARGS, **KW, tiles=4, directory=d, figures=False)
    same(first, single)
    assert sorted(p.name for p in d.glob("tile-*.json")) == [f"tile-{i:06d}.json" for i in range(4)]
    # a run that stopped after two tiles: the later ones start from tile 1's attractor
    (d / "tile-000002.json").unlink()
    (d / "tile-000003.json").unlink()
    before = os.stat(d / "tile-000001.json").st_mtime_ns
    kept = json.loads((d / "tile-000001.json").read_text())
    resumed = ambler.dask.bifurcation(client, w, *ARGS, **KW, tiles=4, directory=d, figures=True)
    same(resumed, single)
    assert os.stat(d / "tile-000001.json").st_mtime_ns == before
    assert json.loads((d / "tile-000001.json").read_text()) == kept
    assert resumed.figures and (d / "tile-000003.json").exists()


def test_a_directory_of_another_diagram_is_refused(client, tmp_path):
    w = ambler.Walker("simplest")
    d = tmp_path / "tiles"
    ambler.dask.bifurcation(client, w, *ARGS, points=3, transient=2, keep=2, tiles=2, directory=d, figures=False)
    with pytest.raises(ambler.ParameterError, match="holds the tiles of another bifurcation diagram"):
        ambler.dask.bifurcation(client, w, *ARGS, points=3, transient=3, keep=2, tiles=2, directory=d, figures=False)


def test_bad_tile_counts_and_arguments_are_refused(client):
    w = ambler.Walker("simplest")
    with pytest.raises(ambler.ParameterError, match=r"tiles 13 is outside its valid range \[1, 12\] for 12 values"):
        ambler.dask.bifurcation(client, w, *ARGS, **KW, tiles=13)
    with pytest.raises(ambler.ParameterError, match=r"points 1 is outside its valid range \[2, 100000\]"):
        ambler.dask.bifurcation(client, w, *ARGS, points=1)
