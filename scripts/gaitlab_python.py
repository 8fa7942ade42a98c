#!/usr/bin/env python3
"""The gait lab's C3D pipeline written the usual way in Python, timed beside `ambler`.

Read the treadmill trial with ezc3d (force plates in lab axes by ezc3d), low-pass markers and
forces with scipy's zero-lag Butterworth (filtfilt, 6 Hz with Winter's 0.802 correction),
differentiate with numpy, project onto the plane of progression, and run the sagittal
Newton-Euler inverse dynamics of both legs (Winter 2009 Table 4.1 segments, Harrington 2007 hip
centres, each plate's load to the foot nearest its centre of pressure), then write a CSV.
The same steps as `ambler gait inverse FILE --out FILE.csv`, which is timed in the same run.

    python3 -m pip install ezc3d scipy numpy
    cargo build --release
    python3 scripts/gaitlab_python.py [--repeat N]
"""

import argparse
import os
import subprocess
import sys
import tempfile
import time

import ezc3d
import numpy as np
from scipy.signal import butter, filtfilt

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
TRIAL = os.path.join(ROOT, "data", "gaitalytics_treadmill_c3d", "treadmill_events.c3d")
G = 9.81
# Winter 2009 Table 4.1: mass fraction, centre of mass from proximal, radius of gyration.
FOOT, SHANK, THIGH = (0.0145, 0.5, 0.475), (0.0465, 0.433, 0.302), (0.100, 0.433, 0.323)


def lowpass(x, rate, cutoff=6.0):
    b, a = butter(2, cutoff / 0.802 / (rate / 2.0))
    return filtfilt(b, a, x, axis=0)


def pipeline(path, out_csv):
    c = ezc3d.c3d(path, extract_forceplat_data=True)
    labels = c["parameters"]["POINT"]["LABELS"]["value"]
    pts = c["data"]["points"][:3] / 1000.0  # (3, points, frames), m
    rate = c["header"]["points"]["frame_rate"]
    arate = c["header"]["analogs"]["frame_rate"]
    mass = float(c["parameters"]["PROCESSING"]["Bodymass"]["value"][0])
    n = pts.shape[2]
    t = (c["header"]["points"]["first_frame"] + np.arange(n)) / rate
    m = lambda name: pts[:, labels.index(name), :].T  # (frames, 3)
    up = np.array([0.0, 0.0, 1.0])
    lasis, rasis, lpsis, rpsis = m("LASIS"), m("RASIS"), m("LPSIS"), m("RPSIS")
    masis, mpsis = (lasis + rasis) / 2, (lpsis + rpsis) / 2
    a = (masis - mpsis).mean(axis=0)
    fwd = a - up * a.dot(up)
    fwd /= np.linalg.norm(fwd)
    right = rasis - lasis
    pw = np.linalg.norm(right, axis=1, keepdims=True) * 1000
    right /= np.linalg.norm(right, axis=1, keepdims=True)
    ant0 = masis - mpsis
    pd = np.linalg.norm(ant0, axis=1, keepdims=True) * 1000
    ant = ant0 - right * (ant0 * right).sum(1, keepdims=True)
    ant /= np.linalg.norm(ant, axis=1, keepdims=True)
    pup = np.cross(right, ant)
    proj = lambda p: np.stack([p @ fwd, p @ up], axis=1)

    def track(p):
        y = lowpass(proj(p), rate)
        v = np.gradient(y, t, axis=0)
        return y, v, np.gradient(v, t, axis=0)

    pelvis_top, pelvis_bot = track(masis), track(masis - 0.1 * pup)
    # Plates: ezc3d's force and centre of pressure in lab axes, at the analog rate.
    plates = c["data"]["platform"]
    feet = {s: (m(s + "HEE"), m(s + "MT2")) for s in "LR"}
    per_frame = int(round(arate / rate))
    loads = {s: np.zeros((plates[0]["force"].shape[1], 4)) for s in "LR"}
    for p in plates:
        f = p["force"].T
        cop = p["center_of_pressure"].T / 1000.0
        ok = f[:, 2] > 20.0
        frame = np.minimum(np.arange(len(f)) // per_frame, n - 1)
        dist = {}
        for s, (h, toe) in feet.items():
            hh, tt = h[frame][:, :2], toe[frame][:, :2]
            ab = tt - hh
            w = np.clip(((cop[:, :2] - hh) * ab).sum(1) / (ab * ab).sum(1), 0, 1)
            dist[s] = np.linalg.norm(cop[:, :2] - hh - ab * w[:, None], axis=1)
        for s in "LR":
            mine = ok & ((dist["L"] <= dist["R"]) if s == "L" else (dist["R"] < dist["L"]))
            fs, cs = proj(f), proj(np.nan_to_num(cop))
            loads[s][mine, 0] += fs[mine, 0] / mass
            loads[s][mine, 1] += fs[mine, 1] / mass
            loads[s][mine, 2] += (cs[mine, 0] * fs[mine, 1] - cs[mine, 1] * fs[mine, 0]) / mass
    columns, names = [t], ["time_s"]
    for s, sgn in (("L", -1.0), ("R", 1.0)):
        hjc = masis + ant * ((-0.24 * pd - 9.9) / 1000) + pup * ((-0.30 * pw - 10.9) / 1000) + right * (sgn * (0.33 * pw + 7.3) / 1000)
        hip, knee = track(hjc), track((m(s + "LEK") + m(s + "MEK")) / 2)
        ankle = track((m(s + "LM") + m(s + "MM")) / 2)
        heel, toe = track(m(s + "HEE")), track(m(s + "MT2"))
        load = lowpass(loads[s][:, :3], arate)[::per_frame][:n]

        def angle(p, d):
            r = d[0] - p[0]
            th = np.unwrap(np.arctan2(r[:, 1], r[:, 0]))
            w = np.gradient(th, t)
            return th, w, np.gradient(w, t)

        def newton_euler(par, p, d, body, joint, dist_at, fd, md):
            mm, cm, k = par
            L = np.linalg.norm(body[1][0] - body[0][0], axis=1).mean()
            com = body[0][0] + cm * (body[1][0] - body[0][0])
            acc = body[0][2] + cm * (body[1][2] - body[0][2])
            _, _, al = angle(p, d)
            fp = mm * acc - fd + np.array([0.0, mm * G])
            cr = lambda a, b: a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0]
            mp = mm * (k * L) ** 2 * al - md - cr(joint - com, fp) - cr(dist_at - com, fd)
            return fp, mp

        zero = np.zeros((n, 2))
        fa, ma = newton_euler(FOOT, heel, toe, (ankle, toe), ankle[0], zero, load[:, :2], load[:, 2])
        fk, mk = newton_euler(SHANK, knee, ankle, (knee, ankle), knee[0], ankle[0], -fa, -ma)
        fh, mh = newton_euler(THIGH, hip, knee, (hip, knee), hip[0], knee[0], -fk, -mk)
        th = [angle(*x) for x in ((pelvis_top, pelvis_bot), (hip, knee), (knee, ankle), (heel, toe))]
        for j, (sign, (prox, dist), mom) in enumerate(zip((1, -1, -1), ((0, 1), (1, 2), (2, 3)), (mh, mk, ma))):
            ang = sign * (th[dist][0] - th[prox][0])
            vel = sign * (th[dist][1] - th[prox][1])
            columns += [ang, vel, sign * mom, sign * mom * vel]
            names += [f"{s}_{j}_{q}" for q in ("angle", "angvel", "moment", "power")]
    np.savetxt(out_csv, np.column_stack(columns), delimiter=",", header=",".join(names), comments="")


def best_of(fn, repeat):
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return min(times), sorted(times)[len(times) // 2]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=10)
    args = ap.parse_args()
    ambler = os.path.join(ROOT, "target", "release", "ambler")
    if not os.path.exists(ambler):
        sys.exit("build ambler first: cargo build --release")
    with tempfile.TemporaryDirectory() as d:
        py_csv, rs_csv = os.path.join(d, "python.csv"), os.path.join(d, "ambler.csv")
        py = best_of(lambda: pipeline(TRIAL, py_csv), args.repeat)
        cmd = [ambler, "gait", "inverse", TRIAL, "--out", rs_csv]
        # write-only: ambler takes a read-write /dev/null (subprocess.DEVNULL) for a closed stdout
        with open(os.devnull, "w") as null:
            rs = best_of(lambda: subprocess.run(cmd, check=True, stdout=null), args.repeat)
    print(f"python (ezc3d {ezc3d.__version__ if hasattr(ezc3d, '__version__') else '?'}, numpy, scipy): best {py[0] * 1e3:.1f} ms, median {py[1] * 1e3:.1f} ms")
    print(f"ambler gait inverse (whole process): best {rs[0] * 1e3:.1f} ms, median {rs[1] * 1e3:.1f} ms")
    print(f"ratio python / ambler (best): {py[0] / rs[0]:.1f}")


if __name__ == "__main__":
    main()
