"""Speed-up of `ambler.dask.basin` from 1 to 2 workers, the overhead per task, and the cost
per cell (for the README's estimate of a large basin).

    python3 python/bench/dask_scaling.py [NX NY]

Prints wall-clock seconds; run on an otherwise idle machine (the numbers in the README say
what the machine was doing)."""

import sys
import time

from dask.distributed import Client, LocalCluster

import ambler
import ambler.dask

X = ("theta", 0.15, 0.25)
Y = ("theta_dot", -0.3, -0.1)
STEPS = 50


def timed(f):
    t = time.perf_counter()
    r = f()
    return time.perf_counter() - t, r


def main():
    nx, ny = (int(a) for a in sys.argv[1:3]) if len(sys.argv) >= 3 else (60, 60)
    w = ambler.Walker("simplest")
    t1, single = timed(lambda: w.basin(X, Y, (nx, ny), steps=STEPS, threads=1, figures=False))
    steps_walked = int(single.steps.sum())
    print(f"basin {nx}x{ny} = {nx * ny} cells, {steps_walked} strides: one thread {t1:.2f} s, "
          f"{1e3 * t1 / (nx * ny):.3f} ms per cell, {1e6 * t1 / max(steps_walked, 1):.1f} us per stride")
    for workers in (1, 2):
        with LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None) as c, Client(c) as client:
            ambler.dask.basin(client, w, X, Y, (4, 4), steps=5, tiles=2, figures=False)  # warm up the workers
            t, b = timed(lambda: ambler.dask.basin(client, w, X, Y, (nx, ny), steps=STEPS, tiles=36, figures=False))
            assert b == single
            print(f"{workers} worker(s), 36 tiles: {t:.2f} s")
            # overhead: many one-cell tiles of a cell that falls at once
            n = 200
            t_small, _ = timed(lambda: ambler.dask.basin(client, w, ("theta", 0.0, 0.01), ("theta_dot", 0.5, 0.6), (n, 1),
                                                          steps=1, tiles=n, figures=False))
            t_direct, _ = timed(lambda: w.basin(("theta", 0.0, 0.01), ("theta_dot", 0.5, 0.6), (n, 1), steps=1,
                                                threads=1, figures=False))
            print(f"  {n} one-cell tasks: {t_small:.2f} s against {t_direct:.3f} s in one call: "
                  f"{1e3 * (t_small - t_direct) / n * workers:.1f} ms of overhead per task per worker")


if __name__ == "__main__":
    main()
