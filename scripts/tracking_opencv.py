#!/usr/bin/env python3
"""Ambler's marker tracking against the usual Python pipeline, side by side on the same frames.

Renders the kneed walker of seed 002 as 640x480 PNG frames (`ambler render`), then tracks them
twice:

* OpenCV (opencv-python-headless): per colour, `cv2.inRange` on the RGB box and on the HSV
  range inside the colour's zones, `cv2.connectedComponentsWithStats` (8-connectivity), blobs
  kept by area and zone, one centroid per marker (the largest blob, the way a script does);
* `ambler track --timing` on the same folder.

It prints frames per second for both: decoding and tracking from the PNG files, and (OpenCV)
tracking alone on frames already in memory. Both cores are used by Ambler; OpenCV runs as
the Python loop calls it. Needs: pip install opencv-python-headless numpy.

    python3 scripts/tracking_opencv.py [--frames DIR] [--steps 3] [--repeat 3]
"""

import argparse
import os
import re
import subprocess
import sys
import time
import tomllib

try:
    import cv2
    import numpy as np
except ImportError:
    sys.exit("needs OpenCV and numpy: pip install opencv-python-headless numpy")

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
MARKERS = os.path.join(ROOT, "models", "markers", "guilan-kneed.toml")


def ambler(*args):
    exe = os.path.join(ROOT, "target", "release", "ambler")
    cmd = [exe] if os.path.exists(exe) else ["cargo", "run", "--release", "--quiet", "--"]
    return subprocess.run(cmd + list(args), cwd=ROOT, capture_output=True, text=True, check=True)


def colour_groups(markers, width, height):
    """Markers sharing a colour test share one pass, over the union of their zones."""
    groups = []
    for m in markers:
        key = (tuple(m["rgb"]), tuple(m.get("hsv", [])))
        zone = m.get("zone", [0, 0, width, height])
        for g in groups:
            if g["key"] == key:
                g["members"].append(m)
                z = g["rect"]
                g["rect"] = [min(z[0], zone[0]), min(z[1], zone[1]), max(z[2], zone[2]), max(z[3], zone[3])]
                break
        else:
            groups.append({"key": key, "rect": list(zone), "members": [m]})
    for g in groups:
        r = g["key"][0]
        g["lo"] = np.array([r[0], r[2], r[4]], np.uint8)
        g["hi"] = np.array([r[1], r[3], r[5]], np.uint8)
        h = g["key"][1]
        if h:
            # OpenCV's 8-bit HSV: H in [0, 180), S and V in [0, 255]
            g["hsv_lo"] = np.array([h[0] / 2, h[2] * 255, h[4] * 255]).round().astype(np.uint8)
            g["hsv_hi"] = np.array([h[1] / 2, h[3] * 255, h[5] * 255]).round().astype(np.uint8)
    return groups


def track_frame(rgb, groups):
    """One frame: every marker's centroid (or None)."""
    out = {}
    for g in groups:
        x0, y0, x1, y1 = g["rect"]
        roi = rgb[y0:y1, x0:x1]
        mask = cv2.inRange(roi, g["lo"], g["hi"])
        if "hsv_lo" in g:
            hsv = cv2.cvtColor(roi, cv2.COLOR_RGB2HSV)
            mask &= cv2.inRange(hsv, g["hsv_lo"], g["hsv_hi"])
        n, _, stats, centroids = cv2.connectedComponentsWithStats(mask, connectivity=8)
        for m in g["members"]:
            lo, hi = m.get("area", [4, 1e5])
            zx0, zy0, zx1, zy1 = m.get("zone", [0, 0, rgb.shape[1], rgb.shape[0]])
            best = None
            for k in range(1, n):
                a = stats[k, cv2.CC_STAT_AREA]
                cx, cy = centroids[k][0] + x0, centroids[k][1] + y0
                if lo <= a <= hi and zx0 <= cx < zx1 and zy0 <= cy < zy1 and (best is None or a > best[0]):
                    best = (a, cx, cy)
            out[m["name"]] = None if best is None else (best[1], best[2])
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--frames", help="a folder of PNG frames (default: render them)")
    ap.add_argument("--steps", type=int, default=3)
    ap.add_argument("--repeat", type=int, default=3, help="timed runs; the best is reported")
    a = ap.parse_args()
    frames = a.frames or os.path.join(ROOT, "target", "tracking-bench-frames")
    if not a.frames:
        ambler("render", "guilan-kneed", "--markers", MARKERS, "--out", frames, "--steps", str(a.steps),
               "--noise", "4", "--light", "0.3")
    files = sorted(os.path.join(frames, f) for f in os.listdir(frames) if f.endswith(".png"))
    with open(MARKERS, "rb") as f:
        markers = tomllib.load(f)["marker"]

    def decode():
        return [cv2.cvtColor(cv2.imread(p, cv2.IMREAD_COLOR), cv2.COLOR_BGR2RGB) for p in files]

    imgs = decode()
    h, w = imgs[0].shape[:2]
    groups = colour_groups(markers, w, h)
    best_mem = best_file = float("inf")
    for _ in range(a.repeat):
        t = time.perf_counter()
        for img in imgs:
            track_frame(img, groups)
        best_mem = min(best_mem, time.perf_counter() - t)
        t = time.perf_counter()
        for img in decode():
            track_frame(img, groups)
        best_file = min(best_file, time.perf_counter() - t)
    found = sum(v is not None for v in track_frame(imgs[0], groups).values())

    best_ambler = float("inf")
    detect_ambler = None
    for _ in range(a.repeat):
        r = ambler("track", frames, "--markers", MARKERS, "--fps", "60", "--timing")
        m = re.search(r"in ([0-9.]+) s", r.stderr)
        if not m:
            sys.exit("ambler track --timing printed no time:\n" + r.stderr)
        best_ambler = min(best_ambler, float(m.group(1)))
        d = re.search(r"detection alone ([0-9.]+) frames/s", r.stderr)
        if d:
            detect_ambler = max(detect_ambler or 0.0, float(d.group(1)))

    n = len(files)
    print(f"{n} frames {w}x{h} from {frames} ({found} of {len(markers)} markers in frame 0 by OpenCV)")
    print(f"OpenCV {cv2.__version__} ({cv2.getNumThreads()} threads), Python {sys.version.split()[0]}:")
    print(f"  decode + track    {n / best_file:8.1f} frames/s")
    print(f"  track (in memory) {n / best_mem:8.1f} frames/s")
    print(f"ambler track ({os.cpu_count()} cores):")
    print(f"  decode + track    {n / best_ambler:8.1f} frames/s")
    if detect_ambler:
        print(f"  detection alone   {detect_ambler:8.1f} frames/s per thread")
    print(f"ratio, decode + track: {best_file / best_ambler:.2f}x")


if __name__ == "__main__":
    main()
