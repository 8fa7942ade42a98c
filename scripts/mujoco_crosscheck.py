#!/usr/bin/env python3
"""Cross-check the multibody core against MuJoCo on the seven-link walker of seed 001.

Runs `cargo run --release --example multibody_seven_link` (the tree's description, its mass
matrix and its bias C v + g at one state, as JSON), rebuilds the same tree in MuJoCo (the
planar floating root as slide x, slide y and hinge z joints, every other joint a hinge about
z), and compares MuJoCo's mass matrix (mj_fullM) and bias (qfrc_bias) with the core's.
Exits non-zero if they differ by more than 1e-10 relative to the largest entry.

    pip install mujoco==4.1.0   (mj_fullM(m, d, dst) as in MuJoCo 4)
    python3 scripts/mujoco_crosscheck.py
"""

import json
import subprocess
import sys

import mujoco
import numpy as np

TOL = 1e-10


def mjcf(tree):
    """The tree as MJCF: bodies nested by parent, positions from the joint placements."""
    bodies = tree["bodies"]
    children = {i: [] for i in range(-1, len(bodies))}
    for i, b in enumerate(bodies):
        children[-1 if b["parent"] is None else b["parent"]].append(i)

    def body(i, indent):
        b = bodies[i]
        pad = " " * indent
        px, py, pz = b["position"]
        out = [f'{pad}<body name="b{i}" pos="{px!r} {py!r} {pz!r}">']
        if b["joint"] == "planar":
            out += [
                f'{pad}  <joint name="x{i}" type="slide" axis="1 0 0"/>',
                f'{pad}  <joint name="y{i}" type="slide" axis="0 1 0"/>',
                f'{pad}  <joint name="t{i}" type="hinge" axis="0 0 1"/>',
            ]
        elif b["joint"] == "hinge z":
            out.append(f'{pad}  <joint name="t{i}" type="hinge" axis="0 0 1"/>')
        else:
            raise SystemExit(f"joint {b['joint']!r} has no MuJoCo counterpart here")
        cx, cy, cz = b["com"]
        ix, iy, iz = b["inertia"]
        out.append(
            f'{pad}  <inertial pos="{cx!r} {cy!r} {cz!r}" mass="{b["mass"]!r}" diaginertia="{ix!r} {iy!r} {iz!r}"/>'
        )
        for c in children[i]:
            out += body(c, indent + 2)
        out.append(f"{pad}</body>")
        return out

    gx, gy, gz = tree["gravity"]
    lines = [f'<mujoco model="seven-link">', f'  <option gravity="{gx!r} {gy!r} {gz!r}"/>', "  <worldbody>"]
    for r in children[-1]:
        lines += body(r, 4)
    lines += ["  </worldbody>", "</mujoco>"]
    return "\n".join(lines)


def main():
    run = subprocess.run(
        ["cargo", "run", "--release", "--quiet", "--example", "multibody_seven_link"],
        check=True,
        capture_output=True,
        text=True,
    )
    tree = json.loads(run.stdout)
    model = mujoco.MjModel.from_xml_string(mjcf(tree))
    data = mujoco.MjData(model)
    nv = model.nv
    data.qpos[:] = tree["q"]
    data.qvel[:] = tree["v"]
    mujoco.mj_forward(model, data)
    m_mj = np.zeros((nv, nv))
    mujoco.mj_fullM(model, data, m_mj)
    m_core = np.array(tree["mass_matrix"]).reshape(nv, nv)
    h_core = np.array(tree["bias"])
    dm = np.abs(m_mj - m_core).max() / (1.0 + np.abs(m_core).max())
    dh = np.abs(data.qfrc_bias - h_core).max() / (1.0 + np.abs(h_core).max())
    print(f"MuJoCo {mujoco.__version__}, seven-link walker, nv = {nv}")
    print(f"mass matrix: max |M_mujoco - M_core| / (1 + max |M|) = {dm:.2e}")
    print(f"bias C v + g: max |h_mujoco - h_core| / (1 + max |h|) = {dh:.2e}")
    if max(dm, dh) > TOL:
        print(f"differ by more than {TOL:g}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
