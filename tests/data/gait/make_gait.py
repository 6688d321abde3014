"""Walking trials with no force plates and known foot contacts, for marker-based event detection
(Zeni et al. 2008): three QTM 3D exports at 100 Hz and expected.json with the model's true heel
strikes and toe offs. Run: python3 tests/data/gait/make_gait.py (deterministic: seeded noise).

The model, in the walker's frame (x forward, y left, z up, mm): the pelvis moves forward at a
constant speed (over ground) or stays put (treadmill: the belt carries the feet back); each foot
has a heel marker and a toe marker 180 mm ahead of it. Stance: the heel lands pitched 15 degrees
toes-up, the toe comes down to foot flat, the heel rises about the toe from 60 % of stance, the
toe leaves at toe off. Swing: each marker's forward speed is c0 + (c1 - c0) smooth(s) +
A sin^2(pi s) over the swing fraction s, A chosen so that it covers the stride; the heel lands
moving forward at the pelvis's speed (c1 = speed) and the toe leaves at it (c0 = speed), so the
heel's most forward position about the pelvis is at heel strike and the toe's most backward at
toe off: the fixture tests the detector, not the method's bias in real gait (the running sample
measures that against its force plate).
"""

import json
import math
import os
import random

HERE = os.path.dirname(os.path.abspath(__file__))
FREQ = 100
FRAMES = 400  # 4 s
FOOT = 180.0  # heel marker to toe marker, mm
HEEL_Z, TOE_Z = 40.0, 30.0
LAND_PITCH = math.radians(15)
LIFT_PITCH = math.radians(35)
NOISE = 0.2  # mm, gaussian, every coordinate

# name, heading (deg from +X, counterclockwise), treadmill, speed (mm/s), cycle (s), stance
# fraction, left heel strike (s), marker names, gaps {marker: (first frame, last frame)}.
TRIALS = [
    dict(file="walk_x.tsv", heading=0, treadmill=False, speed=1300.0, period=1.05, stance=0.62, left_hs=0.35,
         names=dict(heel=("LHEE", "RHEE"), toe=("LTOE", "RTOE"), pelvis=("SACR", "LASI", "RASI"), extra=()),
         gaps={"LHEE": (240, 251), "RHEE": (110, 113)}),
    dict(file="walk_y.tsv", heading=90, treadmill=False, speed=1100.0, period=1.15, stance=0.63, left_hs=0.8,
         names=dict(heel=("L_heel_B", "R_heel_B"), toe=("L_toe", "R_toe"),
                    pelvis=("WaistLFront", "WaistRFront", "WaistLBack", "WaistRBack"), extra=("L_heel_T", "R_met_5")),
         gaps={"WaistLBack": (150, 185)}),
    dict(file="treadmill_minus_x.tsv", heading=180, treadmill=True, speed=1200.0, period=1.1, stance=0.62, left_hs=0.2,
         names=dict(heel=("LHeelBack", "RHeelBack"), toe=("LToeTip", "RToeTip"), pelvis=("LPSI", "RPSI"), extra=()),
         gaps={}),
]


def smooth(u):
    u = min(1.0, max(0.0, u))
    return u * u * (3 - 2 * u)


def smooth_integral(s):
    return s ** 3 - s ** 4 / 2


def swing_x(s, T, D, c0, c1):
    """Distance covered at swing fraction s by a marker whose speed runs from c0 to c1 and covers D in T."""
    a = 2 * D / T - (c0 + c1)
    return T * (c0 * s + (c1 - c0) * smooth_integral(s) + a * (s / 2 - math.sin(2 * math.pi * s) / (4 * math.pi)))


def stance_markers(tr, t_in, heel_x):
    """(heel x, heel z, toe x, toe z) at time t_in after heel strike, the heel landing at heel_x."""
    st = tr["stance"] * tr["period"]
    land = 0.1 * st
    rise = 0.6 * st
    if t_in < land:  # the toe coming down about the heel
        p = LAND_PITCH * (1 - smooth(t_in / land))
        return heel_x, HEEL_Z, heel_x + FOOT * math.cos(p), HEEL_Z + FOOT * math.sin(p) - (HEEL_Z - TOE_Z) * (1 - p / LAND_PITCH)
    toe_x = heel_x + FOOT
    if t_in < rise:
        return heel_x, HEEL_Z, toe_x, TOE_Z
    p = LIFT_PITCH * smooth((t_in - rise) / (st - rise))  # the heel rising about the toe
    return toe_x - FOOT * math.cos(p), HEEL_Z + FOOT * math.sin(p), toe_x, TOE_Z


def foot(tr, side, t):
    """(heel x, heel z, toe x, toe z) of one foot, over ground (x from the first heel strike)."""
    P, st, v = tr["period"], tr["stance"] * tr["period"], tr["speed"]
    hs0 = tr["left_hs"] + (0 if side == 0 else P / 2)
    k = math.floor((t - hs0) / P)
    hs = hs0 + k * P
    heel_x = v * hs  # a stride per cycle, at the pelvis's speed
    if t - hs <= st:
        return stance_markers(tr, t - hs, heel_x)
    a = stance_markers(tr, st, heel_x)
    b = stance_markers(tr, 0.0, heel_x + v * P)
    T = P - st
    s = (t - hs - st) / T
    hx = a[0] + swing_x(s, T, b[0] - a[0], 0.0, v)
    tx = a[2] + swing_x(s, T, b[2] - a[2], v, 0.0)
    hz = a[1] + (b[1] - a[1]) * smooth(s) + 100 * math.sin(math.pi * s)
    tz = a[3] + (b[3] - a[3]) * smooth(s) + 60 * math.sin(math.pi * s)
    return hx, hz, tx, tz


def pelvis(tr, t):
    P = tr["period"]
    return tr["speed"] * t, 15 * math.sin(2 * math.pi * (t - tr["left_hs"]) / P), 950 + 12 * math.cos(4 * math.pi * t / P)


def markers_at(tr, t):
    """{name: (x, y, z)} in the walker's frame, the treadmill's belt taken off."""
    out = {}
    belt = tr["speed"] * t if tr["treadmill"] else 0.0
    px, py, pz = pelvis(tr, t)
    n = tr["names"]
    offsets = {1: [(-110, 0, 10)], 2: [(-100, 55, 20), (-100, -55, 20)], 3: [(-110, 0, 10), (120, 125, 0), (120, -125, 0)],
               4: [(120, 125, 0), (120, -125, 0), (-100, 55, 20), (-100, -55, 20)]}[len(n["pelvis"])]
    for name, (ox, oy, oz) in zip(n["pelvis"], offsets):
        out[name] = (px + ox - belt, py + oy, pz + oz)
    for side in (0, 1):
        hx, hz, tx, tz = foot(tr, side, t)
        y = 90.0 if side == 0 else -90.0
        out[n["heel"][side]] = (hx - belt, y, hz)
        out[n["toe"][side]] = (tx - belt, y + 10 * (1 if side == 0 else -1), tz)
    for name in n["extra"]:  # a heel top 40 mm above the heel back, a fifth metatarsal head
        side = 0 if name.startswith("L") else 1
        hx, hz, tx, tz = foot(tr, side, t)
        y = 90.0 if side == 0 else -90.0
        out[name] = ((hx - belt, y, hz + 40) if "heel" in name else (tx - 40 - belt, y - 35 * (1 if side == 0 else -1), tz))
    return out


def truth(tr):
    """The model's heel strikes and toe offs inside the recording: (name, context, time)."""
    P, st = tr["period"], tr["stance"] * tr["period"]
    end = (FRAMES - 1) / FREQ
    events = []
    for side, word in ((0, "Left"), (1, "Right")):
        hs0 = tr["left_hs"] + (0 if side == 0 else P / 2)
        for k in range(-2, 10):
            for role, t in (("Foot Strike", hs0 + k * P), ("Foot Off", hs0 + k * P + st)):
                if 2 / FREQ < t < end - 2 / FREQ:
                    events.append((word + " " + role, word, round(t, 6)))
    return sorted(events, key=lambda e: e[2])


def lab(tr, p):
    c, s = math.cos(math.radians(tr["heading"])), math.sin(math.radians(tr["heading"]))
    x, y, z = p
    return 500 + c * x - s * y, 300 + s * x + c * y, z


def write_trial(tr, rng):
    n = tr["names"]
    names = list(n["pelvis"]) + [n["heel"][0], n["toe"][0], n["heel"][1], n["toe"][1]] + list(n["extra"])
    lines = ["NO_OF_FRAMES\t%d" % FRAMES, "NO_OF_CAMERAS\t8", "NO_OF_MARKERS\t%d" % len(names), "FREQUENCY\t%d" % FREQ,
             "NO_OF_ANALOG\t0", "ANALOG_FREQUENCY\t0", "DESCRIPTION\t--", "TIME_STAMP\t2026-05-04, 09:12:45.120\t5120.250",
             "DATA_INCLUDED\t3D", "MARKER_NAMES\t" + "\t".join(names),
             "TRAJECTORY_TYPES\t" + "\t".join("Measured" for _ in names)]
    header = ["Frame", "Time"] + ["%s %s" % (m, a) for m in names for a in "XYZ"]
    lines.append("\t".join(header))
    for i in range(1, FRAMES + 1):
        t = (i - 1) / FREQ
        at = markers_at(tr, t)
        row = [str(i), "%.5f" % t]
        for m in names:
            gap = tr["gaps"].get(m)
            if gap and gap[0] <= i <= gap[1]:
                row += ["0.000"] * 3
                continue
            row += ["%.3f" % (v + rng.gauss(0, NOISE)) for v in lab(tr, at[m])]
        lines.append("\t".join(row))
    with open(os.path.join(HERE, tr["file"]), "w", newline="\n") as out:
        out.write("\n".join(lines) + "\n")


def expected(tr):
    """The truth, and the events a gap hides (inside a gap of the foot's heel or toe marker)."""
    n = tr["names"]
    out = {"file": tr["file"], "frequency": FREQ, "frames": FRAMES, "treadmill": tr["treadmill"],
           "progression": {0: "+X", 90: "+Y", 180: "-X", 270: "-Y"}[tr["heading"]],
           "heel": list(n["heel"]), "toe": list(n["toe"]), "pelvis": list(n["pelvis"]), "events": [], "hidden": []}
    for name, context, t in truth(tr):
        side = 0 if context == "Left" else 1
        marker = n["heel"][side] if name.endswith("Strike") else n["toe"][side]
        gap = tr["gaps"].get(marker)
        frame = round(t * FREQ) + 1
        e = {"name": name, "context": context, "time": t, "frame": frame}
        hidden = gap and gap[0] - 3 <= frame <= gap[1] + 3
        (out["hidden"] if hidden else out["events"]).append(e)
    return out


def main():
    rng = random.Random(27)
    trials = []
    for tr in TRIALS:
        write_trial(tr, rng)
        trials.append(expected(tr))
    for t in trials:
        assert len(t["events"]) >= 12, t["file"]  # three cycles or more of each foot
    with open(os.path.join(HERE, "expected.json"), "w") as out:
        json.dump({"tolerance_frames": 2, "trials": trials}, out, indent=1)
        out.write("\n")


if __name__ == "__main__":
    main()
