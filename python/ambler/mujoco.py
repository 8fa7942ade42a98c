"""Walking an exported walker (``ambler export MODEL --mjcf FILE.xml``) in MuJoCo.

MuJoCo's contacts are soft and its feet are real: a straight-legged walker's swing foot
passes below the ramp in mid-swing (the scuff that Ambler, as McGeer 1990 and Garcia 1998,
ignores). :func:`walk` therefore keeps the swing foot's contact off until the foot is ahead of
the stance foot and above the ramp, and turns the trailing foot's contact off at each heel
strike (its foot leaves the ground at once in Ambler's impact). The same rule is applied to
kneed walkers, whose swing foot clears the ground by itself. A kneed walker's knees follow
Ambler's phases through the joint equalities ``lock_a``/``lock_b`` of the export: the stance
knee is held at its stop (a free stance knee buckles in the first instants of McGeer's gait,
where Ambler's locking torque is briefly negative), the swing knee swings free until it
reaches the stop (knee strike) and is locked from then until heel strike.

    import mujoco, ambler.mujoco
    strikes = ambler.mujoco.walk("out/mcgeer-kneed.xml", steps=12)
    for s in strikes:
        print(s.time, s.state)     # Ambler's pre-impact state variables at each heel strike
"""

from __future__ import annotations

import dataclasses

import numpy as np

__all__ = ["HeelStrike", "walk"]


@dataclasses.dataclass(frozen=True)
class HeelStrike:
    """A heel strike in MuJoCo: its time, the hip's position, and the walker's state just
    before it in Ambler's variables (absolute link angles from the vertical, positive
    forward, and their rates; for a kneed walker the stance shank, the swing thigh and the
    swing shank), ordered as the walker's ``state_names``."""

    time: float
    hip: np.ndarray
    state: np.ndarray


def _leg_joints(model, tag: str) -> list[int]:
    import mujoco

    names = [f"hip_{tag}", f"knee_{tag}"]
    ids = [mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, n) for n in names]
    return [i for i in ids if i >= 0]


def _angles(model, data, joints: list[int]) -> tuple[list[float], list[float]]:
    """Absolute angles and rates of a leg's links from its hinge joints (hip, then knee)."""
    th, w, a, r = [], [], 0.0, 0.0
    for j in joints:
        a += data.qpos[model.jnt_qposadr[j]]
        r += data.qvel[model.jnt_dofadr[j]]
        th.append(a)
        w.append(r)
    return th, w


def _state(model, data, stance: list[int], swing: list[int]) -> np.ndarray:
    """Ambler's state: straight legs (stance, swing); kneed (stance shank, swing thigh,
    swing shank); angles then rates."""
    st, st_w = _angles(model, data, stance)
    sw, sw_w = _angles(model, data, swing)
    if len(stance) == 1:
        return np.array([st[0], sw[0], st_w[0], sw_w[0]])
    return np.array([st[-1], sw[0], sw[1], st_w[-1], sw_w[0], sw_w[1]])


def walk(path: str, steps: int = 10, *, max_time_per_step: float = 20.0) -> list[HeelStrike]:
    """Simulate the MJCF walker at ``path`` from its keyframe until ``steps`` heel strikes,
    a fall (the hip below half its start height over the ramp) or ``max_time_per_step``
    natural time units ``sqrt(L/g)`` without a heel strike. Returns the heel strikes."""
    import mujoco

    model = mujoco.MjModel.from_xml_path(str(path))
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, 0)
    mujoco.mj_forward(model, data)
    ramp = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, "ramp")
    feet = [mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, f"foot_{t}") for t in "ab"]
    legs = [_leg_joints(model, t) for t in "ab"]
    normal = data.geom_xmat[ramp].reshape(3, 3)[:, 2].copy()
    tangent = np.array([normal[2], 0.0, -normal[0]])
    radius = model.geom_size[feet[0], 0]
    hip_body = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, "hip")
    height0 = float(np.dot(data.xpos[hip_body], normal))
    # natural time from gravity and the hip's height
    t_nat = np.sqrt(height0 / abs(model.opt.gravity[2]))
    locks = [mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_EQUALITY, f"lock_{t}") for t in "ab"]
    kneed = all(i >= 0 for i in locks)
    if kneed:
        stop = -model.eq_data[locks[0], 0]  # the lock holds the knee at -knee_stop
        knee_q = [model.jnt_qposadr[legs[i][1]] for i in (0, 1)]
    stance, swing = 0, 1
    model.geom_contype[feet[swing]] = 0
    if kneed:
        data.eq_active[locks[stance]] = 1
        data.eq_active[locks[swing]] = 0
    armed = False
    strikes: list[HeelStrike] = []
    last = 0.0
    while len(strikes) < steps:
        # nothing can strike while the swing foot's contact is off: ten steps at a time
        mujoco.mj_step(model, data, 1 if armed else 10)
        if kneed and not data.eq_active[locks[swing]] and data.time - last > 0.05 * t_nat:
            if data.qpos[knee_q[swing]] <= -stop:  # knee strike
                data.eq_active[locks[swing]] = 1
        foot_sw = data.geom_xpos[feet[swing]]
        foot_st = data.geom_xpos[feet[stance]]
        if not armed:
            ahead = np.dot(foot_sw - foot_st, tangent) > 0.0
            above = np.dot(foot_sw, normal) - radius > 1e-3 * height0
            if ahead and above:
                model.geom_contype[feet[swing]] = 1
                armed = True
        else:
            pairs = data.contact.geom[: data.ncon]
            touching = bool(np.any(((pairs[:, 0] == ramp) & (pairs[:, 1] == feet[swing]))
                                   | ((pairs[:, 1] == ramp) & (pairs[:, 0] == feet[swing]))))
            if touching:
                strikes.append(
                    HeelStrike(data.time, data.xpos[hip_body].copy(), _state(model, data, legs[stance], legs[swing]))
                )
                model.geom_contype[feet[stance]] = 0
                if kneed:  # the new swing knee is released, the new stance knee stays locked
                    data.eq_active[locks[stance]] = 0
                    data.eq_active[locks[swing]] = 1
                stance, swing = swing, stance
                armed = False
                last = data.time
        if np.dot(data.xpos[hip_body], normal) < 0.5 * height0 or data.time - last > max_time_per_step * t_nat:
            break
    return strikes
