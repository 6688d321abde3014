#!/usr/bin/python3
"""Writes the numpy golden data the force-plate tests read (tests/data/golden/analysis/plates.json)
and the synthetic plate they open (tests/data/plates/synthetic-local-plate_f_1.tsv).

Run once with Debian's numpy: /usr/bin/python3 scripts/make-plates-golden.py
The figures are computed here from plates.h's definitions, written afresh with numpy (lstsq,
trapz, searchsorted, interpolation), not from our C++:
- baseline: the unloaded level (the median of the samples in the densest window 20 N wide, or
  the threshold where lower, from at most 65,536 samples strided through the file), the longest
  run of samples within that of it less a tenth at each end, each force and moment channel's mean
  there;
- contacts: load = sign * (Force_Z - baseline) above 20 N, runs joined over spells under 50 ms,
  runs under 50 ms dropped, peaks under 100 N dropped;
- per contact: start, end, duration, peak, time to peak, impulse (trapezoid from start to end),
  first peak, average and instantaneous loading rate between 20 % and 80 % of the first peak;
- free moment: the point the moments are taken about by least squares (numpy.linalg.lstsq, over
  the samples loaded above the threshold and a tenth of the plate's highest load), then
  Tz = Mz - (cx - ox) Fy + (cy - oy) Fx on the zeroed force and moment, as the reaction on the
  foot about the upward vertical;
- resultant of the plates: force (reaction, lab) and the load-weighted COP.
On the real running trial (tests/data/samples/qtm-running-JDX_S999_run_0021_f_1.tsv and _f_2.tsv,
two plates in lab coordinates, z up) and on a synthetic plate in local coordinates (z down,
its y axis along the lab's -y) with a known load, COP path and free moment on the foot, which the
C++ must give back with their signs; its first 0.6 s stand still at 700 N (a body weight).
"""
import json
import math
import os

import numpy as np

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
OUT = os.path.join(ROOT, "tests", "data", "golden", "analysis")
SAMPLES = os.path.join(ROOT, "tests", "data", "samples")
SYNTH = os.path.join(ROOT, "tests", "data", "plates", "synthetic-local-plate_f_1.tsv")
THRESHOLD, MIN_CONTACT, MIN_FLIGHT, MIN_PEAK = 20.0, 0.05, 0.05, 100.0
G = 9.80665
EVERY = 10  # series in the golden data: every 10th sample


def nums(a):
    return [None if not np.isfinite(v) else float(v) for v in np.asarray(a, dtype=float)]


def read_force(path):
    """The plate's keys and its columns by name (QTM's force export)."""
    keys, header = {}, None
    with open(path) as f:
        for i, line in enumerate(f):
            parts = line.rstrip("\n").rstrip("\t").split("\t")
            if parts[0] == "SAMPLE":
                header, skip = parts, i + 1
                break
            keys[parts[0]] = parts[1:]
    data = np.loadtxt(path, skiprows=skip, usecols=range(len(header)), ndmin=2)
    return keys, {name: data[:, i] for i, name in enumerate(header)}


def unloaded_level(v, width):
    stride = -(-len(v) // 65536)
    s = np.sort(v[::stride][np.isfinite(v[::stride])])
    j = np.searchsorted(s, s + width, side="right")
    best = int(np.argmax(j - np.arange(len(s))))
    return s[best + (j[best] - best) // 2]


def runs(mask):
    """[on, off) of each run of True."""
    m = np.concatenate([[False], mask, [False]]).astype(int)
    d = np.diff(m)
    return list(zip(np.flatnonzero(d == 1), np.flatnonzero(d == -1)))


def baseline(cols):
    fz = cols["Force_Z"]
    band = min(THRESHOLD, 20.0)
    level = unloaded_level(fz, band)
    quiet = np.abs(fz - level) <= band
    on, off = max(runs(quiet), key=lambda r: (r[1] - r[0], -r[0]))
    trim = (off - on) // 10
    first, last = int(on + trim), int(off - trim)
    mean = lambda c: float(np.nanmean(cols[c][first:last]))
    return {"first": first, "last": last, "force": [mean("Force_" + a) for a in "XYZ"],
            "moment": [mean("Moment_" + a) for a in "XYZ"]}


def sign_of(fz, level):
    band = min(THRESHOLD, 20.0)
    d = fz - level
    return -1 if np.sum(-d[-d > band]) > np.sum(d[d > band]) else 1


def crossing(load, t, lo, hi, level):
    """The first sample in [lo, hi] at or above level, and the interpolated crossing time."""
    ks = lo + np.flatnonzero(load[lo:hi + 1] >= level)
    if not len(ks):
        return None, None
    k = int(ks[0])
    if k > 0 and load[k - 1] < level:
        return k, float(np.interp(level, [load[k - 1], load[k]], [t[k - 1], t[k]]))
    return k, float(t[k])


def figures(load, t, on, off, weight):
    n = len(load)
    end = min(off, n - 1)
    peak = on + int(np.argmax(load[on:off]))
    c = {"on": int(on), "off": int(off), "start": float(t[on]), "end": float(t[end]), "duration": float(t[end] - t[on]),
         "peak": float(load[peak]), "time_to_peak": float(t[peak] - t[on]),
         "impulse": float(np.trapz(load[on:end + 1], t[on:end + 1]))}
    first = peak
    w = int(0.01 / (t[1] - t[0])) + 3  # more samples than 10 ms holds
    for k in range(on, peak):
        j = np.arange(max(on, k - w), min(off, k + w + 1))
        near = j[np.abs(t[j] - t[k]) <= 0.01]
        if load[k] >= 0.25 * load[peak] and load[k] >= load[near].max():
            first = k
            break
    fp = load[first]
    c["first_peak"], c["first_peak_time"] = float(fp), float(t[first] - t[on])
    i20, t20 = crossing(load, t, on, first, 0.2 * fp)
    i80, t80 = crossing(load, t, i20, first, 0.8 * fp) if i20 is not None else (None, None)
    if i80 is not None and t80 > t20:
        k = np.arange(max(i20 - 1, 0), i80)
        c["loading_rate"] = float(0.6 * fp / (t80 - t20))
        c["loading_rate_max"] = float(np.max((load[k + 1] - load[k]) / (t[k + 1] - t[k])))
    else:
        c["loading_rate"] = c["loading_rate_max"] = None
    if weight:
        c["peak_bw"] = c["peak"] / weight
        c["loading_rate_bw"] = None if c["loading_rate"] is None else c["loading_rate"] / weight
        c["loading_rate_max_bw"] = None if c["loading_rate_max"] is None else c["loading_rate_max"] / weight
    return c


def analyse(cols, weight=None):
    t, fz = cols["TIME"], cols["Force_Z"]
    b = baseline(cols)
    sign = sign_of(fz, b["force"][2])
    load = sign * (fz - b["force"][2])
    joined = []
    for on, off in runs(load > THRESHOLD):
        if joined and t[on] - t[joined[-1][1]] < MIN_FLIGHT:
            joined[-1][1] = off
        else:
            joined.append([on, off])
    contacts = []
    for on, off in joined:
        if t[min(off, len(t) - 1)] - t[on] < MIN_CONTACT:
            continue
        c = figures(load, t, on, off, weight)
        if c["peak"] >= MIN_PEAK:
            contacts.append(c)
    return {"baseline": b, "sign": sign, "highest": float(max(load.max(), 0)), "contacts": contacts}, load


def up_of(keys):
    """+1 where the columns' z points up in the lab (lab data), -1 where down (local, corners)."""
    if "lab" in " ".join(keys.get("DESCRIPTION", [])).lower() or "world" in " ".join(keys.get("DESCRIPTION", [])).lower():
        return 1
    x, y = plate_axes(keys)[1:]
    return 1 if np.cross(x, y)[2] >= 0 else -1


def plate_axes(keys):
    c = [np.array([float(keys["FORCE_PLATE_CORNER_%s_%s" % (p, a)][0]) for a in "XYZ"])
         for p in ("POSX_POSY", "NEGX_POSY", "NEGX_NEGY", "POSX_NEGY")]
    x, y = c[0] + c[3] - c[1] - c[2], c[0] + c[1] - c[2] - c[3]
    return sum(c) / 4, x / np.linalg.norm(x), y / np.linalg.norm(y)


def free_moment(keys, cols, a):
    b, sign = a["baseline"], a["sign"]
    F = np.array([cols["Force_" + k] for k in "XYZ"])
    M = np.array([cols["Moment_" + k] for k in "XYZ"])
    C = np.array([cols["COP_" + k] for k in "XYZ"]) / 1000
    load = sign * (F[2] - b["force"][2])
    loaded = load > THRESHOLD
    fit = load > max(THRESHOLD, 0.1 * a["highest"])  # a low load's COP is the file's least sure
    f, m, c = F[:, fit], M[:, fit], C[:, fit]
    z = np.zeros(f.shape[1])
    A = np.concatenate([np.stack([z, -f[2], f[1]], 1), np.stack([f[2], z, -f[0]], 1)])
    rhs = np.concatenate([m[0] - c[1] * f[2] + c[2] * f[1], m[1] - c[2] * f[0] + c[0] * f[2]])
    o, *_ = np.linalg.lstsq(A, rhs, rcond=None)
    Fc = F - np.array(b["force"])[:, None]
    Mc = M - np.array(b["moment"])[:, None]
    up = up_of(keys)
    turn = (-1 if sign * up < 0 else 1) * up
    tz = turn * (Mc[2] - (C[0] - o[0]) * Fc[1] + (C[1] - o[1]) * Fc[0])
    tz[~loaded] = np.nan
    return {"origin": (o * 1000).tolist(), "tz": nums(tz[::EVERY])}, tz


def resultant(plates):
    n = len(plates[0][1]["TIME"])
    force, cop, weight = np.zeros((3, n)), np.zeros((2, n)), np.zeros(n)
    for keys, cols, a in plates:
        b, sign = a["baseline"], a["sign"]
        up = up_of(keys)
        react = -1 if sign * up < 0 else 1
        F = react * (np.array([cols["Force_" + k] for k in "XYZ"]) - np.array(b["force"])[:, None])
        u, v = cols["COP_X"], cols["COP_Y"]
        if up == 1:  # lab data
            R, xy = np.eye(3), np.array([u, v])
        else:
            o, x, y = plate_axes(keys)
            R = np.stack([x, y, np.cross(x, y)], 1)
            xy = o[:2, None] + np.outer(x[:2], u) + np.outer(y[:2], v)
        force += R @ F
        load = sign * (cols["Force_Z"] - b["force"][2])
        on = load > THRESHOLD
        cop[:, on] += load[on] * xy[:, on]
        weight[on] += load[on]
    with np.errstate(invalid="ignore"):
        cop = np.where(weight > 0, cop / np.where(weight > 0, weight, 1), np.nan)
    return {"force": [nums(f[::EVERY]) for f in force], "cop": [nums(c[::EVERY]) for c in cop]}


def synthetic():
    """A local plate (z down, y along the lab's -y): stand at 700 N for 0.6 s, then two contacts."""
    fs, n = 1000.0, 4000
    t = np.arange(n) / fs
    centre = np.array([550.0, 1000.0, 0.0])
    x, y = np.array([1.0, 0, 0]), np.array([0, -1.0, 0])
    z = np.cross(x, y)  # down
    grf = np.zeros((3, n))  # the plate's reaction on the foot, lab
    tz = np.zeros(n)        # the free moment on the foot about the upward vertical
    cop_lab = np.tile(centre[:, None], n)
    grf[2, t < 0.6] = 700.0
    for on, dur, impact in ((1.5, 0.3, 900.0), (2.4, 0.3, 0.0)):
        k = (t >= on) & (t < on + dur)
        s = (t[k] - on) / dur
        grf[2, k] = 1800 * np.sin(np.pi * s) + impact * np.exp(-(((t[k] - on) - 0.03) / 0.008) ** 2)
        grf[0, k] = 150 * np.sin(2 * np.pi * s)
        grf[1, k] = 40 * np.sin(np.pi * s)
        tz[k] = 6 * np.sin(2 * np.pi * s)
        cop_lab[0, k] = 480 + 140 * s
        cop_lab[1, k] = 1000 + 20 * s
    R = np.stack([x, y, z], 1)  # the plate's axes in the lab (columns)
    f_local = R.T @ -grf        # the force on the plate, in its own axes
    cop_local = R.T @ (cop_lab - centre[:, None])
    origin = np.array([10.0, -5.0, 42.0])  # mm: where the moments are taken about (below the top)
    arm = (cop_local - origin[:, None]) / 1000
    m_local = np.cross(arm.T, f_local.T).T
    m_local[2] += tz  # on the plate about its z (down) = on the foot about up
    corners = {"POSX_POSY": centre + 200 * x + 300 * y, "NEGX_POSY": centre - 200 * x + 300 * y,
               "NEGX_NEGY": centre - 200 * x - 300 * y, "POSX_NEGY": centre + 200 * x - 300 * y}
    lines = ["NO_OF_SAMPLES\t%d" % n, "FREQUENCY\t%d" % fs, "TIME_STAMP\t2026-12-25, 10:00:00.000\t100.00000000",
             "FIRST_SAMPLE\t1", "DESCRIPTION\tForce data in local (force plate) coordinates", "DATA_INCLUDED\tForce",
             "FORCE_PLATE_TYPE\tSynthetic", "FORCE_PLATE_MODEL\tTest", "FORCE_PLATE_NAME\tLocal"]
    for name, c in corners.items():
        lines += ["FORCE_PLATE_CORNER_%s_%s\t%.6f" % (name, a, c[i]) for i, a in enumerate("XYZ")]
    lines += ["FORCE_PLATE_OFFSET_X\t0.000000", "FORCE_PLATE_OFFSET_Y\t0.000000", "FORCE_PLATE_OFFSET_Z\t42.000000",
              "FORCE_PLATE_LENGTH\t400.000000", "FORCE_PLATE_WIDTH\t600.000000",
              "SAMPLE\tTIME\tForce_X\tForce_Y\tForce_Z\tMoment_X\tMoment_Y\tMoment_Z\tCOP_X\tCOP_Y\tCOP_Z"]
    for k in range(n):
        vals = list(f_local[:, k]) + list(m_local[:, k]) + list(cop_local[:, k])
        lines.append("%d\t%.5f\t" % (k + 1, t[k]) + "\t".join("%.9f" % v for v in vals) + "\t")
    os.makedirs(os.path.dirname(SYNTH), exist_ok=True)
    with open(SYNTH, "w") as f:
        f.write("\n".join(lines) + "\n")
    print("wrote", SYNTH)
    return {"grf": [nums(g[::EVERY]) for g in grf], "tz": nums(tz[::EVERY]), "cop": [nums(c[::EVERY]) for c in cop_lab[:2]],
            "origin": origin.tolist(), "standing": [0.1, 0.5], "weight": 700.0}


def case(paths, standing=None, weight=None):
    plates = [read_force(p) for p in paths]
    if standing:
        first = [analyse(cols)[0] for _, cols in plates]
        weight = 0.0
        for (keys, cols), a in zip(plates, first):
            k = (cols["TIME"] >= standing[0]) & (cols["TIME"] < standing[1])
            weight += a["sign"] * (cols["Force_Z"][k].mean() - a["baseline"]["force"][2])
    out = {"files": [os.path.basename(p) for p in paths], "weight": weight, "plates": []}
    analysed = []
    for keys, cols in plates:
        a, _ = analyse(cols, weight)
        fm, _ = free_moment(keys, cols, a)
        a["free_moment"] = fm
        a["name"] = keys["FORCE_PLATE_NAME"][0]
        out["plates"].append(a)
        analysed.append((keys, cols, a))
    out["resultant"] = resultant(analysed)
    return out


def main():
    truth = synthetic()
    running = [os.path.join(SAMPLES, "qtm-running-JDX_S999_run_0021_f_%d.tsv" % i) for i in (1, 2)]
    data = {"every": EVERY, "threshold": THRESHOLD, "gravity": G,
            "running": case(running, weight=70 * G),
            "synthetic": dict(case([SYNTH], standing=truth["standing"]), truth=truth)}
    path = os.path.join(OUT, "plates.json")
    with open(path, "w") as f:
        json.dump(data, f)
        f.write("\n")
    print("wrote", path)
    for name in ("running", "synthetic"):
        for p in data[name]["plates"]:
            print(name, p["name"], "baseline Fz %.2f" % p["baseline"]["force"][2], "sign", p["sign"], "contacts", len(p["contacts"]),
                  "origin", np.round(p["free_moment"]["origin"], 3))
            for c in p["contacts"][:3]:
                print("   %.3f-%.3f peak %.0f N first %.0f N LR %s N/s max %s" % (c["start"], c["end"], c["peak"], c["first_peak"],
                                                                          c["loading_rate"], c["loading_rate_max"]))


if __name__ == "__main__":
    main()
