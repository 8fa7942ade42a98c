"""`scripts/seven_link_mujoco.py`: the seven-link model with compliant feet in Ambler and in
MuJoCo on the same body, law and stride (README, "The seven-link model against MuJoCo")."""

import json
import subprocess
import sys

import pytest

from conftest import ROOT

pytest.importorskip("mujoco")


@pytest.fixture(scope="module")
def side_by_side(tmp_path_factory):
    out = tmp_path_factory.mktemp("seven_link_mujoco") / "table.json"
    p = subprocess.run(
        [sys.executable, str(ROOT / "scripts" / "seven_link_mujoco.py"), "--json", str(out)],
        capture_output=True,
        text=True,
        cwd=ROOT,
    )
    assert p.returncode == 0, p.stdout + p.stderr
    return json.loads(out.read_text()), p.stdout


def rows(summary, engine):
    return {r["setting"]: r for r in summary["rows"] if r["engine"] == engine}


def test_mujoco_is_given_ambler_s_contact_law(side_by_side):
    # solref = (-k diag(A), -c diag(A)) at impedance 0.01: k delta + c delta' to about 1 % (the
    # impedance times the contact's free acceleration) wherever the contact sticks
    law = side_by_side[0]["contact_law"]
    assert law["n_sticking"] > 500
    assert law["sticking"] < 0.02
    # MuJoCo's convex friction cone adds normal force where a sole slides at mu N
    assert law["sliding"] > 0.2


def test_both_engines_walk_the_stride(side_by_side):
    summary, text = side_by_side
    mujoco = rows(summary, "mujoco")
    for setting in ("implicitfast dt 0.000125", "implicitfast dt 3.125e-05", "Euler dt 3.125e-05"):
        assert mujoco[setting]["track_deg"] < 5.0, setting
    for integrator, median in summary["median_vs_ambler_bw"].items():
        assert median < 0.15, integrator
    assert "fastest ambler within 0.01 BW" in text


def test_ambler_s_own_settings_converge_to_its_reference(side_by_side):
    ambler = rows(side_by_side[0], "ambler")
    assert ambler["dop853 tol 0.0001"]["accuracy_bw"] < 1e-3
    euler = [ambler[f"euler dt {dt:g}"]["accuracy_bw"] for dt in (2.5e-4, 1.25e-4, 6.25e-5, 3.125e-5)]
    assert euler == sorted(euler, reverse=True)
    assert euler[-1] < 0.05
