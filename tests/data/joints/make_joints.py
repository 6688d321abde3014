#!/usr/bin/python3
"""Writes a lower body walking with known joint angles, as QTM writes a 3D export, and the truth.

Run once with Debian's NumPy and SciPy (apt-get install -y python3-scipy):
    /usr/bin/python3 tests/data/joints/make_joints.py

walker.tsv: 2 s at 100 Hz of a pelvis, thighs, shanks and feet whose frames (ISB: X anterior,
Y proximal, Z to the subject's right) are made from clinical joint angles given as functions of
time, and markers placed on them so that each segment's definition (expected.json "segments",
the text `sixdof derive --segment` reads) gives that frame back: origins and axes run through
marker midpoints exactly; positions written with 3 decimals, as QTM does. The hip joint centres
are exported as virtual markers (RHJC, LHJC), as a lab's pipeline writes them; they lie where
Harrington et al. (2007) predict from the pelvis's width and depth, so the lower-body template
(which computes them so where the file has none) gives the same frames.

expected.json: the segment definitions, and per frame the truth: each joint's flexion, adduction
and internal rotation (deg) as given, which SciPy's Rotation gives back from the segments'
matrices (checked here: R_rel = R_prox^T R_dist, as_euler('ZXY'), the clinical signs: knee
flexion -Z, a left limb's X and Y negated), and each segment's rotation (column-major, as Rot[]).
The lab: X forward (walking), Y to the left, Z up, mm.
"""
import json
import math
import os

import numpy as np
from scipy.spatial.transform import Rotation

HERE = os.path.dirname(os.path.abspath(__file__))
FREQ = 100
FRAMES = 200
SPEED = 1300.0  # mm/s

# The pelvis's frame in the lab: X forward, Y up, Z right (lab -Y), turning a little about up.
PELVIS0 = np.column_stack([[1, 0, 0], [0, 0, 1], [0, -1, 0]]).astype(float)


# The pelvis's markers (below) in its frame: ASIS 240 mm apart, the PSIS 170 mm behind them; the
# hip joint centres where Harrington et al. (2007) put them for that width and depth, from the
# ASIS' midpoint: x = -0.24 PD - 9.9, y = -0.30 PW - 10.9, z = +-(0.33 PW + 7.3) mm.
MID_ASIS = np.array([60.0, 0.0, 0.0])
PELVIS_WIDTH, PELVIS_DEPTH = 240.0, 170.0


def harrington(z_side):
    return np.array([-0.24 * PELVIS_DEPTH - 9.9, -0.30 * PELVIS_WIDTH - 10.9, z_side * (0.33 * PELVIS_WIDTH + 7.3)])


def clinical(t, side):
    """Each joint's (flexion, adduction, internal rotation) in degrees at time t; the left half a cycle on."""
    p = 2 * math.pi * (t + (0.5 if side == "L" else 0.0))
    return {
        "hip": (10 + 20 * math.cos(p), 5 * math.sin(p + 0.3), 6 * math.sin(p - 0.4)),
        "knee": (35 - 30 * math.cos(p + 0.6), 3 * math.sin(p), 8 * math.sin(p + 1.1)),
        "ankle": (8 * math.sin(p + 0.9), 5 * math.sin(p - 0.2), 4 * math.cos(p)),
    }


def cardan(angles, joint, side):
    """The ZXY Cardan angles of the distal frame in the proximal one for clinical angles."""
    flex, add, rot = angles
    z = -flex if joint == "knee" else flex
    mirror = -1 if side == "L" else 1
    return z, mirror * add, mirror * rot


def zxy(z, x, y):
    return Rotation.from_euler("ZXY", [z, x, y], degrees=True).as_matrix()


def pose(t):
    """Every segment's rotation (3x3, columns the axes in the lab) and origin (mm) at time t."""
    yaw = math.radians(4 * math.sin(2 * math.pi * t))
    up = Rotation.from_euler("z", yaw).as_matrix()
    pelvis = up @ PELVIS0
    centre = np.array([SPEED * t, 0.0, 950.0 + 15 * math.cos(4 * math.pi * t)])
    out = {"Pelvis": (pelvis, centre)}
    for side in ("R", "L"):
        a = clinical(t, side)
        z_side = 1 if side == "R" else -1  # the right hip lies along the pelvis's +Z
        hjc = centre + pelvis @ (MID_ASIS + harrington(z_side))
        thigh = pelvis @ zxy(*cardan(a["hip"], "hip", side))
        knee = hjc + thigh @ np.array([0.0, -420.0, 0.0])
        shank = thigh @ zxy(*cardan(a["knee"], "knee", side))
        ankle = knee + shank @ np.array([0.0, -400.0, 0.0])
        foot = shank @ zxy(*cardan(a["ankle"], "ankle", side))
        out[side + "Thigh"] = (thigh, hjc)
        out[side + "Shank"] = (shank, ankle)
        out[side + "Foot"] = (foot, ankle)
    return out


def markers(segments):
    """The markers, lab mm: each on its segment at fixed local coordinates."""
    pelvis, centre = segments["Pelvis"]
    m = {}
    at = lambda seg, origin, local: origin + segments[seg][0] @ np.array(local, dtype=float)
    for name, local in {"RASI": (60, 0, 120), "LASI": (60, 0, -120), "RPSI": (-110, 0, 45), "LPSI": (-110, 0, -45)}.items():
        m[name] = centre + pelvis @ np.array(local, dtype=float)
    for side in ("R", "L"):
        z = 1 if side == "R" else -1  # lateral is +Z on the right, -Z on the left
        thigh, hjc = segments[side + "Thigh"]
        shank, ankle = segments[side + "Shank"]
        foot, _ = segments[side + "Foot"]
        knee = hjc + thigh @ np.array([0.0, -420.0, 0.0])
        m[side + "HJC"] = hjc
        m[side + "KNE"] = at(side + "Thigh", knee, (0, 0, 50 * z))  # lateral epicondyle
        m[side + "KNM"] = at(side + "Thigh", knee, (0, 0, -50 * z))  # medial
        m[side + "THI"] = at(side + "Thigh", hjc, (40, -200, 60 * z))  # a thigh wand (unused by the definitions)
        m[side + "ANK"] = at(side + "Shank", ankle, (0, 0, 38 * z))  # lateral malleolus
        m[side + "MED"] = at(side + "Shank", ankle, (0, 0, -38 * z))  # medial malleolus
        m[side + "HEE"] = at(side + "Foot", ankle, (-60, -50, 0))
        m[side + "TOE"] = at(side + "Foot", ankle, (140, -50, 0))
        m[side + "MT1"] = at(side + "Foot", ankle, (110, -55, -35 * z))
        m[side + "MT5"] = at(side + "Foot", ankle, (110, -55, 35 * z))
    return m


def definitions():
    d = ["Pelvis=LASI+RASI;z:LASI>RASI;x:LPSI+RPSI>LASI+RASI"]
    for side in ("R", "L"):
        med_to_lat = lambda med, lat: f"{med}>{lat}" if side == "R" else f"{lat}>{med}"  # towards the right
        s = side
        d.append(f"{s}Thigh={s}HJC;y:{s}KNE+{s}KNM>{s}HJC;z:{med_to_lat(s + 'KNM', s + 'KNE')}")
        d.append(f"{s}Shank={s}ANK+{s}MED;y:{s}ANK+{s}MED>{s}KNE+{s}KNM;z:{med_to_lat(s + 'MED', s + 'ANK')}")
        d.append(f"{s}Foot={s}ANK+{s}MED;x:{s}HEE>{s}TOE;z:{med_to_lat(s + 'MT1', s + 'MT5')}")
    return d


JOINTS = [("hip", "Pelvis", "Thigh"), ("knee", "Thigh", "Shank"), ("ankle", "Shank", "Foot")]


def main():
    times = [i / FREQ for i in range(FRAMES)]
    frames = [pose(t) for t in times]
    marks = [markers(f) for f in frames]
    names = list(marks[0].keys())
    truth = {}
    for side in ("R", "L"):
        for joint, prox, dist in JOINTS:
            p = "Pelvis" if prox == "Pelvis" else side + prox
            spec = f"joint:{p}:{side}{dist}"
            rows = []
            for f, t in zip(frames, times):
                given = clinical(t, side)[joint]
                rel = Rotation.from_matrix(f[p][0].T @ f[side + dist][0])
                z, x, y = rel.as_euler("ZXY", degrees=True)
                back = (-z if joint == "knee" else z, x * (-1 if side == "L" else 1), y * (-1 if side == "L" else 1))
                assert max(abs(a - b) for a, b in zip(back, given)) < 1e-9, (spec, t, back, given)
                rows.append(list(given))
            truth[spec] = rows
    rot = {name: [list(f[name][0].flatten(order="F")) for f in frames] for name in frames[0]}
    lines = [
        f"NO_OF_FRAMES\t{FRAMES}",
        "NO_OF_CAMERAS\t10",
        f"NO_OF_MARKERS\t{len(names)}",
        f"FREQUENCY\t{FREQ}",
        "NO_OF_ANALOG\t0",
        "ANALOG_FREQUENCY\t0",
        "DESCRIPTION\t--",
        "TIME_STAMP\t2026-12-25, 08:00:00.000\t1000.00000000",
        "DATA_INCLUDED\t3D",
        "MARKER_NAMES\t" + "\t".join(names),
        "TRAJECTORY_TYPES\t" + "\t".join(["Measured"] * len(names)),
        "Frame\tTime\t" + "\t".join(f"{n} X\t{n} Y\t{n} Z" for n in names),
    ]
    for i, (t, m) in enumerate(zip(times, marks)):
        values = "\t".join(f"{v:.3f}" for n in names for v in m[n])
        lines.append(f"{i + 1}\t{t:.5f}\t{values}")
    with open(os.path.join(HERE, "walker.tsv"), "w", newline="") as f:
        f.write("\r\n".join(lines) + "\r\n")
    with open(os.path.join(HERE, "expected.json"), "w") as f:
        json.dump({"frames": FRAMES, "frequency": FREQ, "segments": definitions(), "joints": truth, "rotations": rot}, f, indent=None)
        f.write("\n")


if __name__ == "__main__":
    main()
