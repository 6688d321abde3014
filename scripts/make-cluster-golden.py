#!/usr/bin/python3
"""Writes the cluster-fit golden data (issue 30): segments from clusters of markers fitted by
least squares, computed plainly with NumPy and SciPy's Rotation.align_vectors.

Run once with Debian's NumPy and SciPy (apt-get install -y python3-scipy):
    /usr/bin/python3 scripts/make-cluster-golden.py

It reads tests/data/joints/walker.tsv (make_joints.py: a walker with known frames) and writes in
tests/data/joints/:
  cluster.tsv   the walker with 0.5 mm of noise (seeded) on the right thigh's markers (RHJC, RKNE,
                RKNM, RTHI: rigid on the thigh), RKNM missing on frames 60-89, RTHI on 120-129, and
                both on 150-152 (two markers left: no pose);
  static.tsv    a static trial: the walker's first frame held for 10 frames, 0.2 mm of noise;
  cluster.json  per definition (and for the static trial's reference): the reference shape, and
                per frame the pose (rotation column-major as Rot[], origin mm) and the RMS residual
                (mm), null where there is no pose; and "lowpass": the walker's given joint angles
                (expected.json) low-passed as the SPEC joint:PROXIMAL:DISTAL:HZ does it, by SciPy's
                butter(2) and sosfiltfilt padded as analysis::filter_pad.

The fit, as the C++ does it (marker_segments.h): the reference shape is the first frame with every
marker, centred, and each such frame carried onto it by its best rotation and averaged; the frame
of a definition with axes is built from that shape (Gram-Schmidt, as a segment's); each frame's
pose is the shape's best fit (Kabsch / Soederkvist & Wedin: align_vectors on the centred points)
to the markers present, three or more.
"""
import json
import os

import numpy as np
from scipy.signal import butter, sosfiltfilt
from scipy.spatial.transform import Rotation

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
DATA = os.path.join(ROOT, "tests", "data", "joints")
CLUSTER = ["RHJC", "RKNE", "RKNM", "RTHI"]
GAPS = {"RKNM": [range(60, 90), range(150, 153)], "RTHI": [range(120, 130), range(150, 153)]}
DEFINITIONS = {
    # The thigh's anatomical frame carried by its cluster: as walker.tsv's RThigh, when all are there.
    "RThighFit": "RThighFit=fit:RHJC,RKNE,RKNM,RTHI;RHJC;y:RKNE+RKNM>RHJC;z:RKNM>RKNE",
    # No axes: the lab's, at the reference's first frame with every marker.
    "RThighLab": "RThighLab=fit:RHJC,RKNE,RKNM,RTHI",
}


def read_tsv(path):
    with open(path, newline="") as f:
        lines = f.read().split("\r\n")
    header = [l for l in lines if l.startswith("MARKER_NAMES")][0].split("\t")[1:]
    start = [i for i, l in enumerate(lines) if l.startswith("Frame\t")][0]
    rows = [l.split("\t") for l in lines[start + 1 :] if l]
    return lines[:start + 1], header, rows


def write_tsv(path, head, rows):
    with open(path, "w", newline="") as f:
        f.write("\r\n".join(head + ["\t".join(r) for r in rows]) + "\r\n")


def positions(names, rows):
    """name -> (frames, 3) array, NaN where a cell is empty."""
    out = {}
    for k, n in enumerate(names):
        cols = [[float(r[2 + 3 * k + j]) if r[2 + 3 * k + j] else np.nan for j in range(3)] for r in rows]
        out[n] = np.array(cols)
    return out


def fit(q, p):
    """R, t with p ~ R q + t for the rows of q and p (least squares)."""
    qc, pc = q.mean(axis=0), p.mean(axis=0)
    r, _ = Rotation.align_vectors(p - pc, q - qc)
    m = r.as_matrix()
    return m, pc - m @ qc


def reference_shape(markers):
    """The cluster's mean shape (k, 3) over the frames with every marker."""
    stack = np.stack([markers[n] for n in CLUSTER], axis=1)  # frames, k, 3
    complete = [i for i in range(stack.shape[0]) if np.isfinite(stack[i]).all()]
    first = stack[complete[0]] - stack[complete[0]].mean(axis=0)
    total = np.zeros_like(first)
    for i in complete:
        r, t = fit(first, stack[i])
        total += (stack[i] - t) @ r  # r^T (p - t), row-wise
    return total / len(complete)


def frame_of(shape, definition):
    """The origin and axes (columns) a definition's ';'-fields give from the shape, or the lab's."""
    fields = definition.split("=", 1)[1].split(";")
    if len(fields) == 1:
        return np.zeros(3), np.eye(3)
    at = lambda text: np.mean([shape[CLUSTER.index(n)] for n in text.split("+")], axis=0)
    origin = at(fields[1])
    axes = [None, None, None]
    (a, ends_a), (s, ends_s) = [(f[0], f[2:].split(">")) for f in fields[2:]]
    ia, is_ = "xyz".index(a), "xyz".index(s)
    u = at(ends_a[1]) - at(ends_a[0])
    w = at(ends_s[1]) - at(ends_s[0])
    axes[ia] = u / np.linalg.norm(u)
    perp = w - axes[ia] * (w @ axes[ia])
    axes[is_] = perp / np.linalg.norm(perp)
    third = 3 - ia - is_
    axes[third] = np.cross(axes[ia], axes[is_]) if (ia + 1) % 3 == is_ else np.cross(axes[is_], axes[ia])
    return origin, np.column_stack(axes)


def poses(markers, shape, definition):
    origin, local = frame_of(shape, definition)
    frames = len(markers[CLUSTER[0]])
    out = {"rotation": [], "origin": [], "residual": []}
    for i in range(frames):
        present = [j for j, n in enumerate(CLUSTER) if np.isfinite(markers[n][i]).all()]
        if len(present) < 3:
            for key in out:
                out[key].append(None)
            continue
        q = shape[present]
        p = np.array([markers[CLUSTER[j]][i] for j in present])
        r, t = fit(q, p)
        out["rotation"].append(list((r @ local).flatten(order="F")))
        out["origin"].append(list(r @ origin + t))
        out["residual"].append(float(np.sqrt(np.mean(np.sum((q @ r.T + t - p) ** 2, axis=1)))))
    return out


def main():
    rng = np.random.default_rng(30)
    head, names, rows = read_tsv(os.path.join(DATA, "walker.tsv"))
    static_rows = []
    for i in range(10):
        row = [str(i + 1), f"{i / 100:.5f}"]
        for k in range(len(names)):
            row += [f"{float(v) + rng.normal(0, 0.2):.3f}" for v in rows[0][2 + 3 * k : 5 + 3 * k]]
        static_rows.append(row)
    static_head = [l.replace("NO_OF_FRAMES\t200", "NO_OF_FRAMES\t10") for l in head]
    write_tsv(os.path.join(DATA, "static.tsv"), static_head, static_rows)
    for i, r in enumerate(rows):
        for n in CLUSTER:
            k = names.index(n)
            cells = range(2 + 3 * k, 5 + 3 * k)
            if any(i in g for g in GAPS.get(n, [])):
                for c in cells:
                    r[c] = ""
            else:
                for c in cells:
                    r[c] = f"{float(r[c]) + rng.normal(0, 0.5):.3f}"
    write_tsv(os.path.join(DATA, "cluster.tsv"), head, rows)
    # The fits, from the files as written (3 decimals), as the C++ reads them.
    _, _, crows = read_tsv(os.path.join(DATA, "cluster.tsv"))
    _, _, srows = read_tsv(os.path.join(DATA, "static.tsv"))
    trial, static = positions(names, crows), positions(names, srows)
    shape = reference_shape(trial)
    static_shape = reference_shape(static)
    out = {"cluster": CLUSTER, "gaps": {n: [[g.start, g.stop] for g in gs] for n, gs in GAPS.items()}, "fits": {}}
    for name, definition in DEFINITIONS.items():
        out["fits"][name] = {"definition": definition, "shape": shape.tolist(), **poses(trial, shape, definition)}
        out["fits"][name + "Static"] = {"definition": definition, "shape": static_shape.tolist(), **poses(trial, static_shape, definition)}
    # The joint low-pass: 2 Hz on 100 Hz, the walker's 1 Hz stride kept at 94 % (a 30 degree knee
    # swing loses 2 degrees), padded by two periods of the cutoff as the C++ pads.
    with open(os.path.join(DATA, "expected.json")) as f:
        truth = json.load(f)["joints"]
    fc, fs = 2.0, 100.0
    sos = butter(2, fc / (fs / 2), output="sos")
    out["lowpass"] = {}
    for spec in ("joint:RThigh:RShank", "joint:Pelvis:LThigh"):
        x = np.array(truth[spec])
        pad = min(max(9, int(np.ceil(2 * fs / fc))), len(x) - 1)
        out["lowpass"][spec + ":2"] = sosfiltfilt(sos, x, axis=0, padlen=pad).tolist()
    with open(os.path.join(DATA, "cluster.json"), "w") as f:
        json.dump(out, f)
        f.write("\n")


if __name__ == "__main__":
    main()
