"""Basins of attraction, bifurcation diagrams and contour maps on a Dask cluster
(``dask.distributed``).

The work is cut into tiles, one task each, that run the same library code as ``ambler basin``,
``ambler bifurcation`` and ``ambler contour``; the assembled result is the single-machine one bit for bit,
whatever the number of workers or the order in which tiles finish. With ``directory``, each
tile is written there as it finishes (``tile-NNNNNN.json``, whole or not at all), beside
``plan.json`` describing the run: running the same call again computes only the tiles that
are missing, so a run that lost its workers or its client resumes where it stopped.

A basin's tiles are consecutive ranges of its cells (row-major), which are independent, so
they run in parallel. A bifurcation diagram's tiles are consecutive ranges of its parameter
values; each value walks from the attractor the value before it left, so each tile starts
from the state its predecessor ends in, and the tiles run one after another (on whichever
worker is free): the diagram gains resumption and remote workers, not parallel speed. A
contour map's tiles are the jobs of one round of the library's ``ContourRun`` (a wave of a
gait family's flood over the grid, or gait searches run ahead), which are independent; the
rounds run one after another.

    from dask.distributed import Client
    client = Client("tcp://scheduler:8786")      # or Client(LocalCluster(n_workers=2))
    b = ambler.dask.basin(client, ambler.Walker("simplest"),
                          ("theta", 0.15, 0.25), ("theta_dot", -0.25, -0.1), (200, 200),
                          tiles=100, directory="basin-tiles")

The workers need the ``ambler`` package installed (``pip install ./python`` on each).
"""

from __future__ import annotations

import json
import os
import pathlib
import tempfile
from typing import Any, Mapping, Unpack

from . import (
    Basin,
    Bifurcation,
    Contour,
    DiagramOptions,
    ParameterError,
    Walker,
    _basin_args,
    _contour_args,
    _diagram_args,
)

__all__ = ["basin", "bifurcation", "contour", "tile_ranges"]


def tile_ranges(cells: int, tiles: int, what: str = "cells") -> list[tuple[int, int]]:
    """``[start, stop)`` of each of ``tiles`` consecutive tiles over ``cells`` items (cells,
    or a diagram's ``what="values"``; sizes differ by at most one)."""
    if not (1 <= tiles <= max(cells, 1)):
        raise ParameterError(f"tiles {tiles} is outside its valid range [1, {cells}] for {cells} {what}")
    return [(i * cells // tiles, (i + 1) * cells // tiles) for i in range(tiles)]


def _tile(walker: Walker, args: tuple, start: int, stop: int, plan: tuple) -> str:
    """One task: the cells ``start..stop`` as JSON text (runs on a worker); ``plan`` holds the
    base state and attractors found once on the client."""
    return walker._w.basin_cells(*args, start, stop, plan)


def _write_whole(path: pathlib.Path, text: str) -> None:
    """Write ``text`` to ``path`` through a temporary file and a rename: whole or not at all."""
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as f:
            f.write(text)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        pathlib.Path(tmp).unlink(missing_ok=True)
        raise


class _TileStore:
    """The tiles of one run kept in ``directory`` beside its ``plan.json`` (nothing is kept
    without a directory): a directory holding another run's plan is refused, tiles found there
    are the run's, and a tile is written whole or not at all."""

    def __init__(self, directory: str | os.PathLike | None, plan: dict[str, Any], what: str):
        self.folder = pathlib.Path(directory) if directory is not None else None
        if self.folder is None:
            return
        self.folder.mkdir(parents=True, exist_ok=True)
        plan_path = self.folder / "plan.json"
        if plan_path.exists():
            if json.loads(plan_path.read_text(encoding="utf-8")) != plan:
                raise ParameterError(
                    f"{self.folder} holds the tiles of another {what} (its plan.json differs); "
                    "give an empty directory or the same walker, arguments and tiles"
                )
        else:
            _write_whole(plan_path, json.dumps(plan, indent=1))

    def _path(self, i: int) -> pathlib.Path:
        assert self.folder is not None
        return self.folder / f"tile-{i:06d}.json"

    def done(self, count: int) -> dict[int, str]:
        """The tiles of ``range(count)`` already written."""
        if self.folder is None:
            return {}
        return {i: self._path(i).read_text(encoding="utf-8") for i in range(count) if self._path(i).exists()}

    def get(self, i: int) -> str | None:
        """Tile ``i``'s text, if written."""
        if self.folder is None or not self._path(i).exists():
            return None
        return self._path(i).read_text(encoding="utf-8")

    def save(self, i: int, text: str) -> None:
        if self.folder is not None:
            _write_whole(self._path(i), text)


def _gather(store: _TileStore, futures: dict[Any, int], texts: dict[int, str], count: int) -> list[str]:
    """Wait for the tiles' ``futures``, each written to ``store`` as it finishes, and return
    every tile's text in order."""
    from dask.distributed import as_completed

    for f in as_completed(list(futures)):
        i = futures[f]
        texts[i] = f.result()
        store.save(i, texts[i])
    return [texts[i] for i in range(count)]


def basin(
    client: Any,
    walker: Walker,
    x: tuple[str, float, float],
    y: tuple[str, float, float],
    grid: tuple[int, int] = (50, 50),
    *,
    steps: int = 50,
    at: Mapping[str, float] | None = None,
    tiles: int | None = None,
    directory: str | os.PathLike | None = None,
    figures: bool = True,
) -> Basin:
    """:meth:`ambler.Walker.basin` with its cells computed as ``tiles`` tasks on the Dask
    ``client``'s cluster (default: about 1000 cells a tile), tiles written to ``directory``
    as they finish and read back from there when the run is repeated."""
    args = _basin_args(x, y, grid, steps, at)
    nx, ny = args[2]
    cells = nx * ny
    ranges = tile_ranges(cells, tiles if tiles is not None else max(1, -(-cells // 1000)))
    plan = {
        "walker": walker.cli_args,
        "x": args[0],
        "y": args[1],
        "grid": [nx, ny],
        "steps": args[3],
        "at": args[4],
        "tiles": [list(r) for r in ranges],
    }
    store = _TileStore(directory, plan, "basin")
    texts = store.done(len(ranges))
    todo = [i for i in range(len(ranges)) if i not in texts]
    plan_data = walker._w.basin_plan(*args) if todo else None
    futures = {client.submit(_tile, walker, args, *ranges[i], plan_data, pure=False): i for i in todo}
    ordered = _gather(store, futures, texts, len(ranges))
    return Basin(walker._w.basin(*args, None, ordered, figures))


def _part(walker: Walker, param: str, transient: int, keep: int, values: list[float], before: Any) -> str:
    """One task of a diagram: ``values`` walked from the attractor the tile before left
    (``before``: that tile's text, or the gait's state for the first tile); runs on a worker."""
    start = json.loads(before)["attractor"] if isinstance(before, str) else before
    return walker._w.bifurcation_part(param, transient, keep, values, start)


def bifurcation(
    client: Any,
    walker: Walker,
    param: str,
    from_: float | str,
    to: float | str,
    *,
    tiles: int | None = None,
    directory: str | os.PathLike | None = None,
    figures: bool = True,
    **options: Unpack[DiagramOptions],
) -> Bifurcation:
    """:meth:`ambler.Walker.bifurcation` with its values walked as ``tiles`` tasks on the Dask
    ``client``'s cluster (default: about 10 values a tile), each from the attractor the tile
    before it left, tiles written to ``directory`` as they finish and read back from there
    when the run is repeated."""
    args = _diagram_args(param, from_, to, **options)
    gait, start, values = walker._w.bifurcation_plan(args)
    ranges = tile_ranges(len(values), tiles if tiles is not None else max(1, -(-len(values) // 10)), "values")
    plan = {
        "walker": walker.cli_args,
        "param": param,
        "from": args[1],
        "to": args[2],
        "log": args[3],
        "points": args[4],
        "transient": args[5],
        "keep": args[6],
        "tiles": [list(r) for r in ranges],
    }
    store = _TileStore(directory, plan, "bifurcation diagram")
    texts = store.done(len(ranges))
    futures: dict[Any, int] = {}
    before: Any = start
    for i, (a, b) in enumerate(ranges):
        if i in texts:
            before = texts[i]
            continue
        before = client.submit(_part, walker, param, args[5], args[6], values[a:b], before, pure=False)
        futures[before] = i
    ordered = _gather(store, futures, texts, len(ranges))
    return Bifurcation(walker._w.bifurcation(args, figures, ordered))


def _contour_tile(walker: Walker, args: tuple, jobs: list[str]) -> str:
    """One task of a contour map: a round's ``jobs`` computed on a worker, as JSON text
    ``{"jobs": [...], "outcomes": [...]}``."""
    return json.dumps({"jobs": jobs, "outcomes": walker._w.contour_jobs(*args, jobs)})


def contour(
    client: Any,
    walker: Walker,
    x: tuple[str, float | str, float | str],
    y: tuple[str, float | str, float | str],
    grid: tuple[int, int] = (11, 11),
    *,
    tiles: int = 8,
    directory: str | os.PathLike | None = None,
    figures: bool = True,
) -> Contour:
    """:meth:`ambler.Walker.contour` computed in rounds on the Dask ``client``'s cluster, each
    round cut into at most ``tiles`` tasks; tiles written to ``directory`` as they finish and
    read back from there when the run is repeated.

    The library cuts the map into rounds of independent jobs (``ambler::gait::ContourRun``):
    each wave of a gait family's flood over the grid, or up to ``tiles`` gait searches in the
    cells no gait has reached, run ahead of their turn. The client asks for a round, its jobs
    run as tasks, their outcomes come back in order, and the next round follows; the map is
    the one-call map bit for bit, whatever the number of workers or the order tasks finish in.
    """
    if isinstance(tiles, bool) or not isinstance(tiles, int) or not 1 <= tiles <= 10_000:
        raise ParameterError(f"tiles {tiles!r} is outside its valid range [1, 10000]")
    args = _contour_args(x, y, grid)
    task = walker._w.contour_task(*args)
    plan = {"walker": walker.cli_args, "x": args[0], "y": args[1], "grid": list(args[2]), "tiles": tiles}
    store = _TileStore(directory, plan, "contour map")
    from dask.distributed import as_completed

    done = 0
    while jobs := task.jobs(tiles):
        ranges = tile_ranges(len(jobs), min(tiles, len(jobs)), "jobs")
        texts: dict[int, str] = {}
        futures = {}
        for t, (a, b) in enumerate(ranges, start=done):
            saved = store.get(t)
            if saved is not None and json.loads(saved)["jobs"] == jobs[a:b]:
                texts[t] = saved
            else:
                futures[client.submit(_contour_tile, walker, args, jobs[a:b], pure=False)] = t
        for f in as_completed(list(futures)):
            t = futures[f]
            texts[t] = f.result()
            store.save(t, texts[t])
        task.apply([o for t in range(done, done + len(ranges)) for o in json.loads(texts[t])["outcomes"]])
        done += len(ranges)
    return Contour(task.result(figures))
