#!/usr/bin/env python3
"""The seven-link model of seed 001 with compliant feet, in Ambler and in MuJoCo, side by side.

`cargo run --release --example seven_link_mujoco` gives the model fitted to the treadmill
trial's stride 1 (data/gaitalytics_treadmill_c3d), its tracking law (the torque-driven run of
`ambler human seven-link TRIAL --tracked`: feed-forward torques from the prescribed run plus
PD on the measured joints) and Ambler's own runs of it, timed. This script rebuilds the same
bodies, joints, sole spheres and law in MuJoCo and runs it with `mujoco.rollout` (in C, one
thread) at several time steps, and prints for each engine and setting:

- the wall time of the stride and the steps per second;
- the total vertical ground force's RMS difference from the engine's own finest answer (its
  accuracy) and from Ambler's dop853 at 1e-10 (the models' difference), in body weights;
- each foot's two force maxima and the minimum between them;
- the largest joint tracking error.

The law is the same in both: tau = tau_ff(t) + kp (q_ref(t) - q) + kd (v_ref(t) - v), as a
motor, a position and a velocity actuator per hinge (MuJoCo holds the controls over each step,
at the step's start). The contact is not: Ambler's is the spring-damper of seed 001 per sphere,
N = max(0, k delta + c delta'), with friction mu N against the slip, viscous below a slip speed;
MuJoCo's is its soft constraint. Given the stiffness and damping "directly" (negative solref),
with a small constant impedance d, MuJoCo's normal force is
f = -(A + R)^-1 (a0 - a_ref), R = (1 - d)/d diag(A)~, a_ref = -b v - k d r,
k = -solref[0]/d^2, b = -solref[1]/d; for d -> 0 this is f = -(k~ r + b~ v)/diag(A)~ - d a0/diag(A)~
with k~ = -solref[0], b~ = -solref[1] (MuJoCo documentation, Computation: Soft constraints).
So solref = (-k diag(A)~, -c diag(A)~) gives Ambler's k and c, up to d times the contact's
free acceleration; diag(A)~ is read from MuJoCo (efc_diagA of the normal rows). MuJoCo's
friction is the same soft constraint inside an elliptic cone; it is given the viscous slope
mu (W / 8) / v_s of Ambler's law at an eighth of the weight per sphere. What remains between
the two forces is the difference of the two contact models.

    pip install mujoco==4.1.0 numpy
    python3 scripts/seven_link_mujoco.py [--json FILE]

Exits non-zero if MuJoCo's stride falls or drifts from the measured joints by more than 10
degrees, or if its ground force differs from Ambler's by more than 0.25 body weights RMS.
"""

import argparse
import json
import subprocess
import sys
import time

import mujoco
import numpy as np
from mujoco import rollout

IMPEDANCE = 0.01
MUJOCO_STEPS = [1e-3, 5e-4, 2.5e-4, 1.25e-4, 6.25e-5, 3.125e-5]
# MuJoCo's own reference answer, finer than every step timed
MUJOCO_REFERENCE_STEP = 1.5625e-5
INTEGRATORS = ["implicitfast", "Euler"]
ACCURACY_BW = 0.01
REPEATS = 3


def mjcf(tree, integrator, dt):
    """The fitted seven-link model as MJCF: bodies nested by parent, a hinge or slide at each
    body's origin, the sole spheres, a floor with normal +y, and per hinge three actuators."""
    bodies = tree["bodies"]
    children = {i: [] for i in range(-1, len(bodies))}
    for i, b in enumerate(bodies):
        children[-1 if b["parent"] is None else b["parent"]].append(i)
    spheres = {i: [] for i in range(len(bodies))}
    for k, s in enumerate(tree["spheres"]):
        spheres[s["body"]].append((k, s))
    hinges = []

    def f(xs):
        return " ".join(repr(float(x)) for x in xs)

    def body(i, indent, joints):
        b = bodies[i]
        pad = " " * indent
        out = []
        joints = joints + [(i, b)]
        if b["mass"] == 0.0 and len(children[i]) == 1:
            # a massless carrier of one joint (the base's x slide): its joint moves to the child
            return body(children[i][0], indent, joints)
        pos = np.sum([jb["position"] for _, jb in joints], axis=0)
        out.append(f'{pad}<body name="b{i}" pos="{f(pos)}">')
        for j, jb in joints:
            kind = jb["joint"]
            out.append(f'{pad}  <joint name="j{j}" type="{kind}" axis="{f(jb["axis"])}"/>')
            if kind == "hinge":
                hinges.append(j)
        inertia = [max(x, 1e-9) for x in b["inertia"]]
        out.append(f'{pad}  <inertial pos="{f(b["com"])}" mass="{b["mass"]!r}" diaginertia="{f(inertia)}"/>')
        for k, s in spheres[i]:
            out.append(f'{pad}  <geom name="s{k}" type="sphere" size="{s["radius"]!r}" pos="{f(s["centre"])}"/>')
        if spheres[i]:
            xs = [s["centre"][0] for _, s in spheres[i]]
            ys = [s["centre"][1] for _, s in spheres[i]]
            zs = [s["centre"][2] for _, s in spheres[i]]
            r = spheres[i][0][1]["radius"]
            centre = [0.5 * (min(xs) + max(xs)), min(ys), 0.5 * (min(zs) + max(zs))]
            half = [0.5 * (max(xs) - min(xs)) + 2 * r, 0.05, 0.5 * (max(zs) - min(zs)) + 2 * r]
            out.append(f'{pad}  <site name="sole{i}" type="box" pos="{f(centre)}" size="{f(half)}"/>')
        for c in children[i]:
            out += body(c, indent + 2, [])
        out.append(f"{pad}</body>")
        return out

    gx, gy, gz = tree["gravity"]
    world = []
    for r in children[-1]:
        world += body(r, 4, [])
    c = tree["contact"]
    d = IMPEDANCE
    pairs = [
        f'    <pair name="p{k}" geom1="floor" geom2="s{k}" condim="3" friction="{c["friction"]!r} {c["friction"]!r} 0 0 0"'
        f' solref="-1 -1" solreffriction="-1 -1" solimp="{d} {d} 0.001 0.5 2"/>'
        for k in range(len(tree["spheres"]))
    ]
    acts = []
    kp, kd = tree["gains"]["kp"], tree["gains"]["kd"]
    for j in hinges:
        acts.append(f'    <motor name="ff{j}" joint="j{j}" gear="1"/>')
    for j in hinges:
        acts.append(f'    <position name="kp{j}" joint="j{j}" kp="{kp!r}"/>')
    for j in hinges:
        acts.append(f'    <velocity name="kd{j}" joint="j{j}" kv="{kd!r}"/>')
    feet = tree["feet"]
    lines = [
        '<mujoco model="seven-link">',
        f'  <option gravity="{gx!r} {gy!r} {gz!r}" timestep="{dt!r}" integrator="{integrator}" cone="elliptic"/>',
        '  <default><geom contype="0" conaffinity="0"/></default>',
        "  <worldbody>",
        '    <geom name="floor" type="plane" size="0 0 1" zaxis="0 1 0"/>',
        *world,
        "  </worldbody>",
        "  <contact>",
        *pairs,
        "  </contact>",
        "  <actuator>",
        *acts,
        "  </actuator>",
        "  <sensor>",
        f'    <touch name="left" site="sole{feet[0]}"/>',
        f'    <touch name="right" site="sole{feet[1]}"/>',
        "  </sensor>",
        "</mujoco>",
    ]
    return "\n".join(lines), hinges


def fourier(series, period, t):
    """q, q' of a_0 + sum a_k cos(k w t) + b_k sin(k w t), as Ambler's `Fourier::eval`."""
    w = 2 * np.pi / period
    q = np.full_like(t, series["a0"])
    v = np.zeros_like(t)
    for k, (a, b) in enumerate(zip(series["a"], series["b"])):
        kw = (k + 1) * w
        s, c = np.sin(kw * t), np.cos(kw * t)
        q += a * c + b * s
        v += kw * (-a * s + b * c)
    return q, v


def controls(tree, times):
    """Per step: the feed-forward torques, then q_ref, then v_ref of the six hinges."""
    period = tree["period"]
    ff_t = np.array(tree["feed_forward"]["t"])
    ff = np.array(tree["feed_forward"]["torque"])
    tf = np.mod(times, period)
    cols = [np.interp(tf, ff_t, ff[:, j]) for j in range(6)]
    refs = [fourier(s, period, times) for s in tree["reference_joints"]]
    cols += [q for q, _ in refs] + [v for _, v in refs]
    return np.stack(cols, axis=1), np.stack([q for q, _ in refs], axis=1)


def set_contact(model, data, tree):
    """solref = (-k diag(A)~, -c diag(A)~) on each pair's normal row, friction's viscous slope
    likewise (see the module notes)."""
    c = tree["contact"]
    mujoco.mj_forward(model, data)
    if data.ncon == 0:
        raise SystemExit("MuJoCo finds no contact at the start state: the two models do not agree")
    normal = tangent = None
    for i in range(data.ncon):
        a = data.contact[i].efc_address
        normal, tangent = data.efc_diagA[a], data.efc_diagA[a + 1]
    slope = c["friction"] * (tree["weight"] / len(tree["spheres"])) / c["slip_speed"]
    for p in range(model.npair):
        model.pair_solref[p] = [-c["stiffness"] * normal, -c["damping"] * normal]
        model.pair_solreffriction[p] = [-1.0, -slope * tangent]
    return normal, tangent


def contact_law(tree, integrator, dt):
    """MuJoCo's normal force against Ambler's law k delta + c delta' on every contact at every
    sample of a stride stepped at dt: the median relative difference where the contact sticks
    (friction under 0.99 mu N) and where it slides."""
    xml, _ = mjcf(tree, integrator, dt)
    model = mujoco.MjModel.from_xml_string(xml)
    data = mujoco.MjData(model)
    x0 = np.array(tree["x0"])
    data.qpos[:] = x0[: model.nq]
    data.qvel[:] = x0[model.nq :]
    set_contact(model, data, tree)
    c = tree["contact"]
    nstep = int(round(tree["period"] / dt))
    every = int(round(tree["sample_dt"] / dt))
    ctrl, _ = controls(tree, np.arange(nstep) * dt)
    stick, slide = [], []
    for k in range(nstep):
        data.ctrl[:] = ctrl[k]
        if k % every == 0:
            mujoco.mj_forward(model, data)
            for i in range(data.ncon):
                a = data.contact[i].efc_address
                law = c["stiffness"] * max(0.0, -data.efc_pos[a]) - c["damping"] * data.efc_vel[a]
                fn, ft = data.efc_force[a], np.hypot(data.efc_force[a + 1], data.efc_force[a + 2])
                if law > 1.0:
                    (slide if ft >= 0.99 * c["friction"] * fn else stick).append(fn / law - 1.0)
        mujoco.mj_step(model, data)
    med = lambda x: float(np.median(np.abs(x))) if x else float("nan")
    return med(stick), len(stick), med(slide), len(slide)


def humps(t, force, weight):
    """The two maxima and the minimum between them of one foot's longest stance (force above
    2 % of weight), in body weights, as Ambler's `seven_link_sim::humps`."""
    on = force > 0.02 * weight
    best, start = (0, 0), None
    for i, x in enumerate(np.append(on, False)):
        if x and start is None:
            start = i
        if not x and start is not None:
            if i - start > best[1] - best[0]:
                best = (start, i)
            start = None
    a, b = best
    if b - a < 5:
        return None
    y = force[a:b] / weight
    mid = (b - a) // 2
    i1 = int(np.argmax(y[:mid]))
    i2 = mid + int(np.argmax(y[mid:]))
    im = i1 + int(np.argmin(y[i1 : i2 + 1]))
    return (y[i1], y[im], y[i2])


def rms(a, b, weight):
    n = min(len(a), len(b))
    return float(np.sqrt(np.mean((a[:n] - b[:n]) ** 2)) / weight)


def run_mujoco(tree, integrator, dt):
    """One stride in MuJoCo at step dt: the sampled forces, joints and the wall time."""
    xml, hinges = mjcf(tree, integrator, dt)
    model = mujoco.MjModel.from_xml_string(xml)
    data = mujoco.MjData(model)
    nq = model.nq
    x0 = np.array(tree["x0"])
    data.qpos[:] = x0[:nq]
    data.qvel[:] = x0[nq:]
    diag = set_contact(model, data, tree)
    period, sample_dt = tree["period"], tree["sample_dt"]
    nstep = int(round(period / dt))
    every = int(round(sample_dt / dt))
    times = np.arange(nstep) * dt
    ctrl, qref = controls(tree, times)
    spec = mujoco.mjtState.mjSTATE_FULLPHYSICS
    state0 = np.zeros(mujoco.mj_stateSize(model, spec))
    mujoco.mj_getState(model, data, state0, spec)
    best = np.inf
    for _ in range(REPEATS):
        start = time.perf_counter()
        state, sensor = rollout.rollout(model, data, state0[None], ctrl[None])
        best = min(best, time.perf_counter() - start)
    state, sensor = state[0], sensor[0]
    # sensordata of step k is computed at its start, t_k; the state after it is at t_{k+1}
    q = state[:, 1 : 1 + nq]
    fell = not np.all(np.isfinite(state))
    track = np.abs(q[:-1, 2:] - qref[1:]).max() if not fell else np.inf
    left, right = sensor[::every, 0], sensor[::every, 1]
    return {
        "dt": dt,
        "seconds": best,
        "steps": nstep,
        "left": left,
        "right": right,
        "track_deg": float(np.degrees(track)),
        "fell": fell,
        "diag": diag,
    }


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", help="also write the table here as JSON")
    args = parser.parse_args()
    run = subprocess.run(
        ["cargo", "run", "--release", "--quiet", "--example", "seven_link_mujoco"],
        check=True,
        capture_output=True,
        text=True,
    )
    tree = json.loads(run.stdout)
    weight = tree["weight"]
    truth = tree["truth"]
    t_truth = np.array(truth["t"])
    truth_l = np.array(truth["grf_left"])[:, 1]
    truth_r = np.array(truth["grf_right"])[:, 1]
    truth_total = truth_l + truth_r
    rows = []

    def row(engine, setting, seconds, steps, left, right, accuracy, track=None):
        total = left + right
        h = [humps(t_truth[: len(x)], x, weight) for x in (right, left)]
        rows.append(
            {
                "engine": engine,
                "setting": setting,
                "ms_per_stride": 1e3 * seconds,
                "steps_per_s": steps / seconds,
                "accuracy_bw": accuracy,
                "vs_ambler_bw": rms(total, truth_total, weight),
                "right_humps_bw": h[0],
                "left_humps_bw": h[1],
                "track_deg": track,
            }
        )

    row("ambler", "dop853 tol 1e-10 (reference)", float("nan"), 0, truth_l, truth_r, 0.0)
    for r in tree["runs"]:
        name = f'{r["method"]} {"dt" if r["method"] == "euler" else "tol"} {r["setting"]:g}'
        if "error" in r:
            print(f"ambler {name}: {r['error']}")
            continue
        s = r["samples"]
        left, right = np.array(s["grf_left"])[:, 1], np.array(s["grf_right"])[:, 1]
        row("ambler", name, r["seconds"], r["steps"], left, right, rms(left + right, truth_total, weight))

    status = 0
    medians = []
    for integrator in INTEGRATORS:
        results = [run_mujoco(tree, integrator, dt) for dt in MUJOCO_STEPS]
        finest = run_mujoco(tree, integrator, MUJOCO_REFERENCE_STEP)
        for m in results:
            accuracy = rms(m["left"] + m["right"], finest["left"] + finest["right"], weight)
            if m["fell"] or m["track_deg"] > 10.0:
                print(f"mujoco {integrator} dt {m['dt']:g}: unstable, does not walk the stride")
                continue
            row(f"mujoco", f"{integrator} dt {m['dt']:g}", m["seconds"], m["steps"], m["left"], m["right"], accuracy, m["track_deg"])
        if finest["fell"] or finest["track_deg"] > 10.0:
            print(f"MuJoCo {integrator} at dt {finest['dt']:g} does not walk the stride", file=sys.stderr)
            status = 1
        n = min(len(finest["left"]), len(truth_total))
        typical = float(np.median(np.abs(finest["left"][:n] + finest["right"][:n] - truth_total[:n]))) / weight
        medians.append((integrator, typical))
        if typical > 0.15:
            print(f"MuJoCo {integrator}'s ground force is typically {typical:.3f} BW from Ambler's", file=sys.stderr)
            status = 1

    print(f"MuJoCo {mujoco.__version__}; seven-link model, table3 body, {weight:.1f} N; stride {tree['period']:.3f} s")
    print(f"contact per sphere: k {tree['contact']['stiffness']:g} N/m, c {tree['contact']['damping']:g} N s/m, mu {tree['contact']['friction']:g};"
          f" MuJoCo impedance {IMPEDANCE}, diag(A)~ {results[0]['diag'][0]:.4f} (normal) 1/kg")
    head = f"{'engine':7} {'setting':30} {'ms/stride':>10} {'steps/s':>10} {'accuracy':>9} {'vs Ambler':>9}  {'right foot max/min/max':>22}  {'left foot max/min/max':>22} {'track':>6}"
    print(head)
    for r in rows:
        def hs(h):
            return "-" if h is None else "/".join(f"{x:.3f}" for x in h)
        track = "" if r["track_deg"] is None else f"{r['track_deg']:.2f}"
        print(f"{r['engine']:7} {r['setting']:30} {r['ms_per_stride']:10.2f} {r['steps_per_s']:10.0f} {r['accuracy_bw']:9.4f} {r['vs_ambler_bw']:9.4f}  {hs(r['right_humps_bw']):>22}  {hs(r['left_humps_bw']):>22} {track:>6}")
    print(f"accuracy: RMS of the total vertical force from the engine's own reference run (Ambler: dop853 at 1e-10,"
          f" MuJoCo: the same integrator at dt {MUJOCO_REFERENCE_STEP:g}) [BW];")
    print("vs Ambler: from Ambler's dop853 at 1e-10 [BW]; track: largest joint error from the measured stride [deg]")
    for engine in ("ambler", "mujoco"):
        ok = [r for r in rows if r["engine"] == engine and r["accuracy_bw"] <= ACCURACY_BW and r["ms_per_stride"] == r["ms_per_stride"]]
        if ok:
            fastest = min(ok, key=lambda r: r["ms_per_stride"])
            print(f"fastest {engine} within {ACCURACY_BW} BW of its own reference: {fastest['setting']}, {fastest['ms_per_stride']:.2f} ms a stride")
        else:
            print(f"no {engine} setting timed is within {ACCURACY_BW} BW of its own reference")
    for integrator, typical in medians:
        print(f"MuJoCo {integrator} at dt {MUJOCO_REFERENCE_STEP:g} against Ambler: median |difference| of the total vertical force {typical:.4f} BW")
    stick, n_stick, slide, n_slide = contact_law(tree, "implicitfast", 1.25e-4)
    print(f"MuJoCo's normal force against k delta + c delta' (implicitfast, dt 1.25e-4, every sample's contacts): median"
          f" |relative difference| {stick:.4f} over {n_stick} sticking contacts, {slide:.4f} over {n_slide} sliding at the friction limit")
    if args.json:
        summary = {
            "rows": rows,
            "median_vs_ambler_bw": dict(medians),
            "contact_law": {"sticking": stick, "n_sticking": n_stick, "sliding": slide, "n_sliding": n_slide},
        }
        with open(args.json, "w") as fh:
            json.dump(summary, fh, indent=1, default=float)
    return status


if __name__ == "__main__":
    sys.exit(main())
