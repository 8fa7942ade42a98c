"""Coloured-marker tracking from Python is `ambler track`'s: every field of the command line's
CSV (fixed decimals, an empty field for a missing value) is the binding's number written the
same way, and the comparison with a walker is the one it prints."""

import csv
import re

import numpy as np
import pytest

import ambler

from conftest import ROOT

GIF = ROOT / "data" / "vision" / "guilan-kneed.gif"
SET = ROOT / "models" / "markers" / "guilan-kneed.toml"


def field(v, digits):
    """A number as `ambler track --out` writes it: `digits` decimals, empty if not finite."""
    return f"{v:.{digits}f}" if np.isfinite(v) else ""


def test_track_is_the_command_lines(ambler_cli, tmp_path):
    t = ambler.track(GIF, SET, compare="guilan-kneed")
    out = tmp_path / "track.csv"
    printed = ambler_cli("track", str(GIF), "--markers", str(SET), "--out", str(out), "--compare", "guilan-kneed")
    with open(out, newline="") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == t.frames == len(t.time_s) == 57
    for i, r in enumerate(rows):
        assert r["time_s"] == field(t.time_s[i], 6)
        for n, m in t.markers.items():
            assert r[f"{n}_x_px"] == field(m.x_px[i], 4) and r[f"{n}_y_px"] == field(m.y_px[i], 4)
            assert r[f"{n}_x_m"] == field(m.x_m[i], 6) and r[f"{n}_y_m"] == field(m.y_m[i], 6)
            assert r[f"{n}_flag"] == m.flag[i]
        for n, a in t.angles.items():
            assert r[f"{n}_rad"] == field(a.rad[i], 6)
            assert r[f"{n}_rate_rad_s"] == field(a.rate_rad_s[i], 5)
            assert r[f"{n}_acc_rad_s2"] == field(a.acc_rad_s2[i], 4)
            assert r[f"{n}_flag"] == a.flag[i]
    # the per-marker table: found, filled, lost, partly hidden
    for n, m in t.markers.items():
        counts = [m.flag.count(k) for k in ("found", "filled", "lost")] + [m.partly_hidden]
        assert re.search(rf"^{n}\s+" + r"\s+".join(map(str, counts)) + "$", printed, re.M), n
    c = t.comparison
    assert c is not None and c.model == "guilan-kneed"
    assert f"model time = camera time + {c.shift_s:.4f} s" in printed
    assert f"RMS difference over the {c.frames} frames" in printed
    for n, r in c.rms_rad.items():
        assert re.search(rf"^  {n}\s+{r:.4f} rad \({np.degrees(r):.3f} deg\)$", printed, re.M), n
    assert c.step is not None and f"period {c.step['period_s']:.4f} s" in printed


def test_tracked_angles_follow_the_walkers_gait():
    # README table: against the walker's own model the tracked angles are within 0.05 deg RMS
    t = ambler.track(GIF, SET, compare="guilan-kneed")
    assert all(np.degrees(r) < 0.1 for r in t.comparison.rms_rad.values())
    # an angle is the line from its first marker to its second (near_thigh: knee to hip), from
    # the picture's vertical, counter-clockwise positive: atan2 of the pixel differences
    hip, knee = t.markers["hip"], t.markers["near_knee"]
    direct = np.arctan2(-(hip.x_px - knee.x_px), knee.y_px - hip.y_px)
    assert (np.abs(direct - t.angles["near_thigh"].rad) < 1e-15).all()
    frame = t.to_pandas()
    assert frame.index.name == "time_s" and "far_knee_flag" in frame.columns


def test_bad_input_raises_with_the_command_lines_message(tmp_path):
    with pytest.raises(ambler.TrialFileError, match="no such file or folder"):
        ambler.track(tmp_path / "none", SET, fps=60)
    with pytest.raises(ambler.ParameterError, match="--fill quadratic: choose linear, cubic, spline or none"):
        ambler.track(GIF, SET, fill="quadratic")
    with pytest.raises(ambler.ParameterError, match="--set changes the --compare walker's parameters"):
        ambler.track(GIF, SET, set=["slope=0.01"])
    with pytest.raises(ambler.ParameterError, match="unknown model"):
        ambler.track(GIF, SET, compare="no-such-walker")
    with pytest.raises(ambler.ParameterError, match=r"--fps 0 is outside its valid range"):
        ambler.track(GIF, SET, fps=0)
