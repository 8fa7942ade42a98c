"""Speed-up of `ambler.dask.bifurcation` from 1 to 2 workers and its overhead per task.

    python3 python/bench/dask_bifurcation.py [POINTS]

Each tile of a diagram walks from the attractor the tile before it left, so the tiles run one
after another whatever the workers: the speed-up is expected near 1 and the overhead is the
cost of the chain. Prints wall-clock seconds; run on an otherwise idle machine."""

import sys
import time

from dask.distributed import Client, LocalCluster

import ambler
import ambler.dask

ARGS = ("slope", 0.009, 0.0195)
TRANSIENT, KEEP = 100, 16


def timed(f):
    t = time.perf_counter()
    r = f()
    return time.perf_counter() - t, r


def main():
    points = int(sys.argv[1]) if len(sys.argv) >= 2 else 60
    w = ambler.Walker("simplest")
    kw = dict(points=points, transient=TRANSIENT, keep=KEEP, figures=False)
    t1, single = timed(lambda: w.bifurcation(*ARGS, **kw))
    strides = points * (TRANSIENT + KEEP)
    print(f"diagram of {points} values, at most {strides} strides: one call {t1:.2f} s, "
          f"{1e3 * t1 / points:.2f} ms per value")
    for workers in (1, 2):
        with LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None) as c, Client(c) as client:
            ambler.dask.bifurcation(client, w, *ARGS, points=2, transient=1, keep=1, tiles=2, figures=False)  # warm up
            t, d = timed(lambda: ambler.dask.bifurcation(client, w, *ARGS, **kw, tiles=12))
            assert d.periods == single.periods and all((a == b).all() for a, b in zip(d.kept, single.kept))
            print(f"{workers} worker(s), 12 tiles: {t:.2f} s (speed-up over one call {t1 / t:.2f})")
            t_small, _ = timed(lambda: ambler.dask.bifurcation(client, w, *ARGS, **kw, tiles=points))
            print(f"  {points} one-value tiles: {t_small:.2f} s: {1e3 * (t_small - t1) / points:.1f} ms of overhead per task")


if __name__ == "__main__":
    main()
