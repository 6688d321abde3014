#!/usr/bin/env python3
"""Writes the compare fixture pair: two trials (reach_01, reach_02) of the same wand movement,
each a 3D file (markers) and a 6D file (bodies) with EVENTs Start and Hit; the movement's phase
runs from Start (0) to Hit (1). reach_02 starts it 0.33 s later and takes 10 % longer (its events
at 0.53 and 1.19 s against 0.20 and 0.80 s), is 4 % wider and 5 mm further along X, and has one
marker more (Stray). Run: python3 tests/data/compare/make_compare.py
"""
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))
CRLF = "\r\n"
FREQ = 100
# name, frames, time stamp, event times (Start, Hit), amplitude, x offset (mm), extra markers
TRIALS = [
    ("reach_01", 120, ("2026-05-04, 09:00:00.000", "1000.00000000"), (0.20, 0.80), 1.00, 0.0, []),
    ("reach_02", 150, ("2026-05-04, 09:05:00.000", "1300.00000000"), (0.53, 1.19), 1.04, 5.0, ["Stray"]),
]
BODIES = ["Wand", "Base"]
MARKERS = ["WandTip", "WandTail", "Ref"]


def f(v, d):
    return format(v, ".%df" % d)


def rot(roll, pitch, yaw):
    """R = Rx(roll) Ry(pitch) Rz(yaw), angles in degrees, as rows."""
    a, b, c = (math.radians(x) for x in (roll, pitch, yaw))
    rx = [[1, 0, 0], [0, math.cos(a), -math.sin(a)], [0, math.sin(a), math.cos(a)]]
    ry = [[math.cos(b), 0, math.sin(b)], [0, 1, 0], [-math.sin(b), 0, math.cos(b)]]
    rz = [[math.cos(c), -math.sin(c), 0], [math.sin(c), math.cos(c), 0], [0, 0, 1]]
    mul = lambda p, q: [[sum(p[i][k] * q[k][j] for k in range(3)) for j in range(3)] for i in range(3)]
    return mul(mul(rx, ry), rz)


def apply(r, v):
    return [sum(r[i][k] * v[k] for k in range(3)) for i in range(3)]


def poses(t, events, amp, dx):
    """Each body's (position, (roll, pitch, yaw)) at time t: the movement's phase runs from the
    Start event (0) to the Hit event (1)."""
    s = (t - events[0]) / (events[1] - events[0])
    w = 2 * math.pi * s
    wand = ([500 + dx + amp * 300 * math.sin(w), amp * 200 * math.cos(w), 1000 + 100 * s],
            (10 * s, 5 * math.sin(w), amp * 30 * math.sin(w)))
    base = ([0 + dx, -400, 800], (0, 0, 20 * s))
    return {"Wand": wand, "Base": base}


def marker_points(p, extra):
    pos, ang = p["Wand"]
    r = rot(*ang)
    tip = [a + b for a, b in zip(pos, apply(r, [150, 0, 0]))]
    tail = [a + b for a, b in zip(pos, apply(r, [-150, 0, 0]))]
    out = {"WandTip": tip, "WandTail": tail, "Ref": [0, 0, 0.5]}
    bpos, bang = p["Base"]
    for name in extra:
        out[name] = [a + b for a, b in zip(bpos, apply(rot(*bang), [0, 100, 0]))]
    return out


def keys(kind, count_key, count, frames, stamp, events, extra):
    lines = ["FILE_VERSION\t2.0.0", "NO_OF_FRAMES\t%d" % frames, "NO_OF_CAMERAS\t8", "%s\t%d" % (count_key, count),
             "FREQUENCY\t%d" % FREQ, "NO_OF_ANALOG\t0", "ANALOG_FREQUENCY\t0", "DESCRIPTION\t--",
             "TIME_STAMP\t%s\t%s" % stamp, "DATA_INCLUDED\t%s" % kind] + extra
    for name, t in zip(("Start", "Hit"), events):
        lines.append("EVENT\t%s\t%d\t%s" % (name, round(t * FREQ) + 1, f(t, 5)))
    return lines


def write(name, lines):
    with open(os.path.join(HERE, name), "wb") as out:
        out.write((CRLF.join(lines) + CRLF).encode("ascii"))


def trial(name, frames, stamp, events, amp, dx, extra):
    names = MARKERS + extra
    l3 = keys("3D", "NO_OF_MARKERS", len(names), frames, stamp, events,
              ["MARKER_NAMES\t" + "\t".join(names), "TRAJECTORY_TYPES\t" + "\t".join("Measured" for _ in names)])
    l3.append("\t".join(["Frame", "Time"] + ["%s %s" % (n, a) for n in names for a in "XYZ"]) + "\t")
    l6 = keys("6D", "NO_OF_BODIES", len(BODIES), frames, stamp, events,
              ["BODY_NAMES\t" + "\t".join(BODIES),
               "TRANSLATION_ORIGIN\t" + "\t".join("Global" for _ in BODIES) + "\t",
               "ROTATION_ORIGIN\t" + "\t".join("Global" for _ in BODIES) + "\t"])
    head = ["Frame", "Time"]
    for b in BODIES:
        head += ["%s X" % b, "Y", "Z", "Roll", "Pitch", "Yaw", "Residual"] + ["Rot[%d]" % k for k in range(9)]
    l6.append("\t".join(head) + "\t")
    for i in range(1, frames + 1):
        t = (i - 1) / FREQ
        p = poses(t, events, amp, dx)
        pts = marker_points(p, extra)
        l3.append("\t".join([str(i), f(t, 5)] + [f(v, 3) for n in names for v in pts[n]]))
        row = [str(i), f(t, 5)]
        for b in BODIES:
            pos, ang = p[b]
            r = rot(*ang)
            colmajor = [r[0][0], r[1][0], r[2][0], r[0][1], r[1][1], r[2][1], r[0][2], r[1][2], r[2][2]]
            row += [f(v, 5) for v in pos] + [f(v, 5) for v in ang] + ["0.50000"] + [f(v, 6) for v in colmajor]
        l6.append("\t".join(row) + "\t")
    write("%s.tsv" % name, l3)
    write("%s_6D.tsv" % name, l6)
    # Self-check: the rotation written matches its angles' convention and is orthonormal.
    r = rot(10, 5, 30)
    assert abs(r[0][2] - math.sin(math.radians(5))) < 1e-12
    assert all(abs(sum(r[i][k] * r[j][k] for k in range(3)) - (i == j)) < 1e-12 for i in range(3) for j in range(3))


if __name__ == "__main__":
    for tr in TRIALS:
        trial(*tr)
    print("wrote", ", ".join("%s.tsv, %s_6D.tsv" % (t[0], t[0]) for t in TRIALS))
