"""Basins of attraction on a Dask cluster (``dask.distributed``).

The grid's cells, in row-major order, are cut into ``tiles`` consecutive ranges; each tile is
one task that classifies its cells with the same library code as ``ambler basin``. Cells are
independent, so the assembled basin is the single-machine one bit for bit, whatever the number
of workers or the order in which tiles finish. With ``directory``, each tile is written there
as it finishes (``tile-NNNNNN.json``, whole or not at all), beside ``plan.json`` describing the
run: running the same call again computes only the tiles that are missing, so a run that lost
its workers or its client resumes where it stopped.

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
from typing import Any, Mapping

from . import Basin, ParameterError, Walker, _basin_args

__all__ = ["basin", "tile_ranges"]


def tile_ranges(cells: int, tiles: int) -> list[tuple[int, int]]:
    """``[start, stop)`` of each of ``tiles`` consecutive tiles over ``cells`` cells (sizes
    differ by at most one)."""
    if not (1 <= tiles <= max(cells, 1)):
        raise ParameterError(f"tiles {tiles} is outside its valid range [1, {cells}] for {cells} cells")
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
    from dask.distributed import as_completed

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
    texts: dict[int, str] = {}
    folder = pathlib.Path(directory) if directory is not None else None
    if folder is not None:
        folder.mkdir(parents=True, exist_ok=True)
        plan_path = folder / "plan.json"
        if plan_path.exists():
            old = json.loads(plan_path.read_text(encoding="utf-8"))
            if old != plan:
                raise ParameterError(
                    f"{folder} holds the tiles of another basin (its plan.json differs); "
                    "give an empty directory or the same walker, slice, grid, steps and tiles"
                )
        else:
            _write_whole(plan_path, json.dumps(plan, indent=1))
        for i in range(len(ranges)):
            p = folder / f"tile-{i:06d}.json"
            if p.exists():
                texts[i] = p.read_text(encoding="utf-8")
    todo = [i for i in range(len(ranges)) if i not in texts]
    plan_data = walker._w.basin_plan(*args) if todo else None
    futures = {client.submit(_tile, walker, args, *ranges[i], plan_data, pure=False): i for i in todo}
    for f in as_completed(list(futures)):
        i = futures[f]
        texts[i] = f.result()
        if folder is not None:
            _write_whole(folder / f"tile-{i:06d}.json", texts[i])
    ordered = [texts[i] for i in range(len(ranges))]
    return Basin(walker._w.basin(*args, None, ordered, figures))

