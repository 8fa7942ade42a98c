"""Speed-up of `ambler.dask.contour` from 1 to 2 workers and its overhead per task.

    python3 python/bench/dask_contour.py [NX NY]

The map is McGeer's Fig. 14 on the level simplest walker (docs/powered-walking.md), a grid of
NX x NY cells (default 21x22). Its rounds (a wave of a family's flood, or gait searches run
ahead) run one after another, each cut into at most 8 tasks. Prints wall-clock seconds, the
number of rounds and tasks, and the machine's load average; run on an otherwise idle machine.
"""

import os
import sys
import tempfile
import time

from dask.distributed import Client, LocalCluster

import ambler
import ambler.dask

X = ("pushoff", 0.005, 0.045)
Y = ("pushoff_angle", -0.12, 0.3)
TILES = 8


def timed(f):
    t = time.perf_counter()
    r = f()
    return time.perf_counter() - t, r


def tasks_of(client, w, grid, tiles):
    """Seconds, and the tasks the run made (the tiles it wrote)."""
    with tempfile.TemporaryDirectory() as d:
        t, m = timed(lambda: ambler.dask.contour(client, w, X, Y, grid, tiles=tiles, directory=d, figures=False))
        return t, m, len([f for f in os.listdir(d) if f.startswith("tile-")])


def in_process(w, grid):
    """The rounds run here, without Dask: the cost of the rounds and their JSON alone."""
    args = ambler._contour_args(X, Y, grid)
    task, rounds = w._w.contour_task(*args), 0
    while jobs := task.jobs(TILES):
        task.apply(w._w.contour_jobs(*args, jobs))
        rounds += 1
    return ambler.Contour(task.result(False)), rounds


def main():
    grid = (int(sys.argv[1]), int(sys.argv[2])) if len(sys.argv) >= 3 else (21, 22)
    w = ambler.Walker("simplest", slope=0)
    cells = grid[0] * grid[1]
    print(f"load average {os.getloadavg()[0]:.2f} (2 cores)")
    t1, single = timed(lambda: w.contour(X, Y, grid, figures=False))
    print(f"contour {grid[0]}x{grid[1]}, families {list(single.families)}: one call {t1:.2f} s, "
          f"{1e3 * t1 / cells:.2f} ms per cell")
    t_rounds, (m, rounds) = timed(lambda: in_process(w, grid))
    assert m == single
    print(f"the same in {rounds} rounds of jobs as JSON, in this process: {t_rounds:.2f} s")
    for workers in (1, 2):
        with LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None) as c, Client(c) as client:
            ambler.dask.contour(client, w, X, Y, (2, 2), tiles=2, figures=False)  # warm up
            t, m, tasks = tasks_of(client, w, grid, TILES)
            assert m == single
            print(f"{workers} worker(s), at most {TILES} tasks a round: {t:.2f} s in {tasks} tasks "
                  f"(speed-up over one call {t1 / t:.2f}); load {os.getloadavg()[0]:.2f}")
            if workers == 1:
                t_one, m, one = tasks_of(client, w, grid, 1)
                assert m == single
                print(f"  one task a round: {t_one:.2f} s in {one} tasks: "
                      f"{1e3 * (t_one - t1) / one:.1f} ms of overhead per task (round trip, JSON)")


if __name__ == "__main__":
    main()
