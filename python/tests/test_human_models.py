"""The nine-segment model's forward simulation and the seven-link model from Python are the
command line's, bit for bit: every float of `ambler human simulate --out/--json` and `ambler
human seven-link --out` (written in the shortest form that reads back exactly) equals the
binding's."""

import csv
import json
import math

import numpy as np
import pytest

import ambler

from conftest import ROOT

C3D = ROOT / "data" / "gaitalytics_treadmill_c3d" / "treadmill_events.c3d"


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def same(text, value):
    """A CSV field against a float: the same number (both NaN counts as the same)."""
    x = float(text)
    return (math.isnan(x) and math.isnan(value)) or x == value


@pytest.mark.parametrize("args", [{}, {"track": "pd"}, {"track": "pd", "integrator": "ros34pw2", "tol": 1e-4}])
def test_human_simulate_is_the_command_lines(ambler_cli, tmp_path, args):
    s = ambler.human_simulate(C3D, **args)
    out = tmp_path / "sim.csv"
    flags = [a for k, v in args.items() for a in (f"--{k}", str(v))]
    printed = json.loads(ambler_cli("human", "simulate", str(C3D), *flags, "--json", "--out", str(out)))
    rows = read_csv(out)
    assert len(rows) == len(s.time_s) > 5
    names = list(rows[0])
    assert names[2] == "phase" and [n for n in names if n != "phase"] == list(s.columns)
    for i, r in enumerate(rows):
        assert r["phase"] == s.phase[i]
        for name, values in s.columns.items():
            assert same(r[name], values[i]), (i, name, r[name], values[i])
    # every field of --json, exactly
    assert printed["gravity"] == s.gravity and printed["tolerance"] == s.tolerance
    assert (printed["start_s"], printed["end_s"]) == (s.start_s, s.end_s)
    assert printed["tracking"] == s.tracking and printed["moments"] == s.moments
    assert printed["stopped"] == s.stopped and printed["frames"] == len(s.time_s)
    assert printed["rms_error_deg"] == s.rms_error_deg
    assert printed["rms_hat_error_deg"] == s.rms_hat_error_deg
    assert printed["feedback_share"] == s.feedback_share
    assert printed["unphysical_contact_frames"] == s.unphysical_contact_frames
    assert printed["first_unphysical_contact_s"] == s.first_unphysical_contact_s
    assert (printed["steps"], printed["rejected"], printed["rhs_evals"]) == (
        s.stats["steps"],
        s.stats["rejected"],
        s.stats["rhs_evals"],
    )
    dep = printed["departure"]
    assert (dep is None) == (s.departure is None)
    if dep is not None:
        assert dep == s.departure


def test_open_loop_departs_and_pd_tracking_walks_the_cycle():
    # seed 004, Fig. 3: open loop the model leaves the measured motion; the README's bounds
    open_loop = ambler.human_simulate(C3D)
    assert open_loop.stopped is not None and open_loop.departure is not None
    assert open_loop.feedback_share == 0.0
    # open loop the applied moments are the inverse dynamics' own
    for n in ["hip_l", "knee_l", "ankle_l", "hip_r", "knee_r", "ankle_r"]:
        assert (open_loop.columns[f"{n}_moment_Nm"] == open_loop.columns[f"{n}_moment_inverse_Nm"]).all()
    pd_ = ambler.human_simulate(C3D, track="pd")
    assert pd_.stopped is None and len(pd_.time_s) > 4 * len(open_loop.time_s)
    assert all(pd_.rms_error_deg[j] < 1.0 for j in ["hip_l", "knee_l", "hip_r", "knee_r"])
    assert 0.0 < pd_.feedback_share < 1.0
    frame = pd_.to_pandas()
    assert list(frame.columns[:2]) == ["phase", "percent"] and frame.index.name == "time_s"


def test_seven_link_is_the_command_lines(ambler_cli, tmp_path):
    m = ambler.seven_link(C3D)
    out = tmp_path / "seven.csv"
    printed = ambler_cli("human", "seven-link", str(C3D), "--out", str(out))
    rows = read_csv(out)
    cols = m.prescribed.columns
    assert list(rows[0]) == list(cols) and len(rows) == len(m.prescribed.t_s) > 400
    for i, r in enumerate(rows):
        for name, values in cols.items():
            assert float(r[name]) == values[i], (i, name)
    st = m.prescribed.stats
    assert f"{st['steps']} steps ({st['rejected']} rejected), {st['rhs_evals']} right-hand sides" in printed
    assert m.tracked is None and m.fit is not None
    assert f"upper body {m.upper_mass_kg:.2f} kg" in printed


def test_seven_link_stride_carries_the_weight():
    # tests/human_seven_link.rs: the stride's mean vertical force is the body's weight to 2 %
    m = ambler.seven_link(C3D)
    c = m.prescribed.columns
    one = c["t_s"] <= m.period_s
    assert abs(np.mean(c["vertical_bw"][one]) - 1.0) < 0.02
    assert m.prescribed.to_pandas().index.name == "t_s"


@pytest.mark.parametrize(
    "call, says",
    [
        (lambda: ambler.human_simulate(C3D, track="lqr"), "--track 'lqr': choose none or pd"),
        (lambda: ambler.human_simulate(C3D, track="pd", kp=-5), r"--kp -5 is outside its valid range \[0, 1e7\]"),
        (lambda: ambler.human_simulate(C3D, kd=3), "--kp and --kd set the feedback"),
        (lambda: ambler.human_simulate(C3D, gravity=-2), r"gravity = -2 is outside its valid range \[0, 100\]"),
        (lambda: ambler.human_simulate(C3D, tol=0), r"--tol 0 is outside its valid range \[1e-14, 1e-2\]"),
        (lambda: ambler.human_simulate(C3D, moments="both"), "--moments 'both': choose plates or kinematic"),
        (lambda: ambler.human_simulate(C3D, integrator="rk4"), "--integrator 'rk4': choose dop853 or ros34pw2"),
        (lambda: ambler.seven_link(C3D, dt=0, integrator="euler"), "--dt 0 is out of range"),
        (lambda: ambler.seven_link(C3D, integrator="rk45"), "unknown integrator 'rk45'"),
        (lambda: ambler.seven_link(C3D, strides=0), "--strides 0 is out of range"),
        (lambda: ambler.seven_link(C3D, body="tall"), "--body tall: unknown body"),
        (lambda: ambler.seven_link(C3D, k=0), "contact.stiffness = 0"),
        (lambda: ambler.seven_link(C3D, stride=40), "stride 40 asked for"),
    ],
)
def test_bad_options_are_parameter_errors_with_the_command_lines_message(call, says):
    with pytest.raises(ambler.ParameterError, match=says):
        call()


def test_missing_trials_are_trial_file_errors(tmp_path):
    for call in (ambler.human_simulate, ambler.seven_link):
        with pytest.raises(ambler.TrialFileError, match="cannot read"):
            call(tmp_path / "missing.c3d")


def rust_display(v: float) -> str:
    """A float as Rust's `{}` prints it (no exponent, shortest digits): 1e-05 is 0.00001."""
    return format(v, "f").rstrip("0").rstrip(".")


def test_seven_link_studies_are_the_command_lines(ambler_cli):
    # --kc-table and --euler-steps through the library's request, as the command line runs them
    m = ambler.seven_link(C3D, kc_table=True, euler_steps=True)
    printed = ambler_cli("human", "seven-link", str(C3D), "--kc-table", "--euler-steps").splitlines()
    reference, steps = m.euler_steps
    assert f"Euler's step against dop853 at tolerance 1e-10 ({reference} steps):" in printed
    assert [s[0] for s in steps] == [2.5e-3, 1e-3, 5e-4, 2.5e-4, 1e-4, 5e-5, 2.5e-5, 1e-5]
    errors = [rms for _, rms, _ in steps if rms is not None]
    assert len(errors) >= 4 and errors[-1] < errors[0]  # Euler's error falls with its step
    for dt, rms, why in steps:
        tail = f"{rms:.4f}" if rms is not None else f"fails: {why}"
        assert f"  {rust_display(dt):<9}  {tail}" in printed
    assert [(k, c) for k, c, *_ in m.kc_table] == [(k, c) for k in (5e4, 2e5, 1e6) for c in (500.0, 2000.0, 5000.0)]
    for k, c, humps, largest, rms in m.kc_table:
        head = f"  {rust_display(k):<9} {rust_display(c):<9}"
        if humps is None:
            line = f"{head}  (no two-humped stance)  {largest:>7.3f}  {rms:>10.3f}"
        else:
            line = f"{head}  {humps[0]:>9.3f}  {humps[1]:>7.3f}  {humps[2]:>10.3f}  {largest:>7.3f}  {rms:>10.3f}"
        assert line in printed, line
    # the default run asks for neither
    plain = ambler.seven_link(C3D)
    assert plain.euler_steps is None and plain.kc_table is None
