"""Shared fixtures: the `ambler` command-line binary the results are compared with, and the
Dask `LocalCluster`s the tiled analyses run on."""

import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


def _binary() -> pathlib.Path:
    """The `ambler` binary: $AMBLER_BIN, else the checkout's release build."""
    env = os.environ.get("AMBLER_BIN")
    path = pathlib.Path(env) if env else ROOT / "target" / "release" / "ambler"
    if not path.is_file():
        pytest.fail(f"no ambler binary at {path}: build it with `cargo build --release` or set AMBLER_BIN")
    return path


@pytest.fixture(scope="session")
def ambler_cli():
    """Run `ambler ARGS...`, returning its standard output; fails the test on a non-zero exit."""
    binary = _binary()

    def run(*args: str, cwd=None) -> str:
        p = subprocess.run([str(binary), *args], capture_output=True, text=True, cwd=cwd)
        assert p.returncode == 0, f"ambler {' '.join(args)} failed: {p.stderr}"
        return p.stdout

    return run


def _local_client(workers: int):
    distributed = pytest.importorskip("dask.distributed")
    cluster = distributed.LocalCluster(
        n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None
    )
    return cluster, distributed.Client(cluster)


@pytest.fixture(scope="session")
def client():
    """A client of a `LocalCluster` of 2 worker processes, one thread each."""
    cluster, c = _local_client(2)
    yield c
    c.close()
    cluster.close()


@pytest.fixture(scope="session")
def client_1():
    """A client of a `LocalCluster` of 1 worker process."""
    cluster, c = _local_client(1)
    yield c
    c.close()
    cluster.close()
