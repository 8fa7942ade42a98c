"""`ambler export MODEL --mjcf` loads in MuJoCo and walks: at least 10 heel strikes from the
keyframe at the gait's start, each close to Ambler's exact pre-impact state. The drift per
step (MuJoCo's soft contact against Ambler's instantaneous impact) is printed with `-s`."""

import numpy as np
import pytest

import ambler

mujoco = pytest.importorskip("mujoco")
import ambler.mujoco  # noqa: E402

# (model, most drift of any angle at any of the 10 heel strikes [rad]): about twice the drift
# measured with MuJoCo 4.1.0 (compass 4.6e-3, kneed 1.7e-2; the README's MuJoCo section)
WALKERS = [("compass-file", 0.01), ("mcgeer-kneed", 0.03)]


def fixed_point(model):
    w = ambler.Walker(model)
    gaits = w.cycle(figures=False)
    return w, [g for g in gaits if g.stable][0]


@pytest.mark.parametrize("model,bound", WALKERS)
def test_exported_walker_walks_ten_steps_in_mujoco(model, bound, ambler_cli, tmp_path):
    path = tmp_path / f"{model}.xml"
    out = ambler_cli("export", model, "--mjcf", str(path))
    assert f"mjcf: {path}" in out
    w, g = fixed_point(model)
    # the keyframe is the gait's start: MuJoCo's energy there is Ambler's (the inertia floor
    # of point masses, 1e-6 m L^2, is all that differs)
    m = mujoco.MjModel.from_xml_path(str(path))
    d = mujoco.MjData(m)
    m.opt.enableflags |= mujoco.mjtEnableBit.mjENBL_ENERGY
    mujoco.mj_resetDataKeyframe(m, d, 0)
    mujoco.mj_forward(m, d)
    mujoco.mj_energyPos(m, d)
    mujoco.mj_energyVel(m, d)
    e0 = w.simulate(1, sample_dt=0.5, figures=False).samples["energy"][0]
    assert abs(d.energy.sum() - e0) < 1e-5 * abs(e0)
    strikes = ambler.mujoco.walk(str(path), steps=10)
    assert len(strikes) == 10, f"{model} fell after {len(strikes)} heel strikes in MuJoCo"
    # the first step lasts about the gait's period
    assert abs(strikes[0].time - g.period) < 0.1 * g.period
    n = len(g.state) // 2
    print(f"\n{model}: MuJoCo {mujoco.__version__} against Ambler's {g.name} gait (pre-impact state)")
    print(" step   time      max |angle - angle*| [rad]   max |rate - rate*|")
    worst = 0.0
    for k, s in enumerate(strikes, 1):
        d = s.state - g.pre_impact_state
        da, dr = np.abs(d[:n]).max(), np.abs(d[n:]).max()
        worst = max(worst, da)
        print(f" {k:4d} {s.time:8.4f}   {da:.3e}                    {dr:.3e}")
    assert worst < bound
