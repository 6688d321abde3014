#!/usr/bin/python3
"""Writes the SciPy golden data the analysis tests read (tests/data/golden/analysis/).

Run once with Debian's SciPy (apt-get install -y python3-scipy): /usr/bin/python3 scripts/make-analysis-golden.py
euler.json: rotation matrices (column-major, as Rot[] holds them) and Rotation.as_euler(seq,
degrees=True) for all 24 sequences. butter.json: butter(2, fc, fs=fs, output='sos') and
sosfiltfilt(sos, x, padlen=...) with the padding analysis::filter_pad gives (two periods of the
cutoff, at least 9, at most n - 1; scipy's own default of 9 leaves the filter's start-up at each
end) on test signals. stats.json: series with gaps (null = NaN)
on a time base with dropped frames, ranges [begin, end), and NumPy's statistics of each.
fill.json: a point and a rotation through time with gaps, on a time base with dropped frames,
and their gaps filled as analysis::fill_point/fill_rotations promise: cubic = CubicSpline (its
default not-a-knot end conditions, which on four points give the one cubic through them) on two
samples each side, linear (np.interp) where a side has only one, SLERP = scipy's Slerp between
the edge rotations; gaps of more than 10 frames are left.
angvel.json: a body turning with noise, tracked in stretches, on a time base at 100 Hz; its
angular velocity as analysis::angular_velocity defines it (Rotation: (R_k+1 R_k-1^T).as_rotvec()
/ (t_k+1 - t_k-1) global, (R_k-1^T R_k+1) local, in deg/s) and that low-passed per stretch of
defined frames by sosfiltfilt as the 'angvel:BODY:HZ' SPEC does (a stretch of at most 9 frames
left as it is).
events.json: a plate's vertical force at 1000 Hz with an offset (-55 N unloaded) and loads read
negative, noise, a 20 ms spike and a 30 ms dip, and its contacts found plainly (above 20 N of
load for 50 ms or more, unloaded spells under 50 ms joined); a series over cycles and each cycle
at 101 points by numpy.interp, with the mean and the sample SD across cycles.
"""
import json
import os

import numpy as np
import scipy
from scipy.interpolate import CubicSpline
from scipy.signal import butter, sosfiltfilt
from scipy.spatial.transform import Rotation, Slerp

OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "data", "golden", "analysis")
SEQS = ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"]
SEQS += [s.lower() for s in SEQS]


def rotations():
    """(label, Rotation) pairs: random rotations, then edge cases."""
    rng = np.random.default_rng(20261216)
    out = [("random", r) for r in Rotation.random(200, random_state=rng)]
    out.append(("identity", Rotation.identity()))
    for axis in "xyz":
        for deg in (90, -90, 180, 179.999, 45):
            out.append((f"{axis}{deg}", Rotation.from_euler(axis, deg, degrees=True)))
    # Near and at gimbal lock of every sequence: the middle angle at its singularity and just off it.
    for seq in SEQS:
        proper = seq[0].lower() == seq[2].lower()
        for sing in ((0.0, 180.0) if proper else (90.0, -90.0)):
            for off in (0.0, 1e-3, 0.5, 2.0):
                mid = sing + off if sing <= 0 else sing - off
                if proper and sing == 0.0:
                    mid = off
                ang = [rng.uniform(-170, 170), mid, rng.uniform(-170, 170)]
                out.append((f"{seq} middle {mid}", Rotation.from_euler(seq, ang, degrees=True)))
    return out


def euler():
    rows = rotations()
    matrices = [r.as_matrix().flatten(order="F").tolist() for _, r in rows]
    angles = {}
    import warnings
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # SciPy warns at gimbal lock; the tests skip those frames
        for seq in SEQS:
            angles[seq] = [Rotation.from_matrix(r.as_matrix()).as_euler(seq, degrees=True).tolist() for _, r in rows]
    return {"scipy": scipy.__version__, "labels": [l for l, _ in rows], "matrices": matrices, "angles": angles}


def padlen(fc, fs, n):
    """analysis::filter_pad(fc, fs), at most n - 1 as analysis::filtfilt takes it."""
    return min(max(9, int(np.ceil(2 * fs / fc))), n - 1)


def butter_cases():
    rng = np.random.default_rng(7)
    cases = []
    for fc, fs, n in ((6.0, 100.0, 200), (10.0, 300.0, 57), (20.0, 100.0, 10), (45.0, 100.0, 31), (1.0, 120.0, 500)):
        t = np.arange(n) / fs
        x = 100 * np.sin(2 * np.pi * 2.0 * t) + 30 * t + rng.normal(0, 3, n)
        sos = butter(2, fc, fs=fs, output="sos")
        y = sosfiltfilt(sos, x, padlen=padlen(fc, fs, n))
        cases.append({"fc": fc, "fs": fs, "pad": padlen(fc, fs, n), "sos": sos[0].tolist(), "x": x.tolist(), "y": y.tolist()})
    # One capture with gaps: stretches of 120, 9 (too short to filter: left as is) and 40 frames,
    # each filtered on its own; x, y, z are the same signal scaled by 1, -2, 0.5.
    fs, fc = 100.0, 6.0
    sos = butter(2, fc, fs=fs, output="sos")
    stretches = []
    for n in (120, 9, 40):
        t = np.arange(n) / fs
        x = 50 * np.cos(2 * np.pi * 1.5 * t) + rng.normal(0, 2, n)
        y = sosfiltfilt(sos, x, padlen=padlen(fc, fs, n)) if n > 9 else x
        stretches.append({"x": x.tolist(), "y": y.tolist()})
    return {"scipy": scipy.__version__, "cases": cases,
            "gapped": {"fc": fc, "fs": fs, "gap": 5, "stretches": stretches}}


def stats_of(x, t, begin, end):
    """NumPy's numbers for the contract of analysis::statistics (analysis.h)."""
    v, tt = x[begin:end], t[begin:end]
    ok = np.isfinite(v)
    out = {"count": int(ok.sum()), "trackedShare": float(ok.mean()) if len(v) else 0.0}
    # Runs of missing values: the longest, and its span from the last defined time before it
    # to the first defined after it (the range's first or last time where there is none).
    best, best_s, k = 0, 0.0, 0
    while k < len(v):
        if ok[k]:
            k += 1
            continue
        j = k
        while j < len(v) and not ok[j]:
            j += 1
        if j - k > best:
            before = tt[k - 1] if k > 0 else tt[0]
            after = tt[j] if j < len(v) else tt[-1]
            best, best_s = j - k, float(after - before)
        k = j
    out["longestGap"], out["longestGapSeconds"] = best, best_s
    if not ok.any():
        return out
    d = v[ok]
    out.update({"min": float(d.min()), "max": float(d.max()), "range": float(d.max() - d.min()),
                "mean": float(np.mean(d)), "sd": float(np.std(d, ddof=1)) if len(d) > 1 else 0.0,
                "rms": float(np.sqrt(np.mean(d * d))),
                "timeOfMin": float(tt[np.nanargmin(v)]), "timeOfMax": float(tt[np.nanargmax(v)])})
    return out


def stats_cases():
    rng = np.random.default_rng(12)
    n = 1000
    t = np.cumsum(np.where(rng.random(n) < 0.02, 2, 1)) / 200.0  # 200 Hz, 2% of frames dropped
    a = 40 * np.sin(2 * np.pi * 0.7 * t) + rng.normal(0, 1, n) + 1e4  # an offset: SD by two passes
    a[100:137] = np.nan
    a[500:503] = np.nan
    b = rng.normal(-3, 5, n)
    b[:20] = np.nan  # a gap at the start and one at the end
    b[-7:] = np.nan
    c = np.full(n, np.nan)
    c[400] = 2.5  # one defined value
    series = {"a": a, "b": b, "c": c}
    ranges = [(0, n), (90, 140), (120, 130), (0, 1), (400, 401), (950, 1000), (333, 777)]
    cases = [{"series": name, "begin": b0, "end": e0, "stats": stats_of(x, t, b0, e0)}
             for name, x in series.items() for b0, e0 in ranges]
    js = lambda x: [None if not np.isfinite(v) else float(v) for v in x]
    return {"numpy": np.__version__, "time": t.tolist(), "series": {k: js(x) for k, x in series.items()}, "cases": cases}


def fill_cases():
    rng = np.random.default_rng(31)
    n = 130
    t = 2.0 + np.cumsum(np.where(rng.random(n) < 0.05, 2, 1)) / 100.0  # 100 Hz, 5% of frames dropped
    p = np.stack([300 * np.sin(2 * np.pi * 0.9 * t) + 40 * t,
                  -150 * np.cos(2 * np.pi * 0.6 * t) + 20 * t * t,
                  800 + 60 * np.sin(2 * np.pi * 1.3 * t + 0.4)], axis=1)
    rot = Rotation.from_euler("XYZ", np.stack([40 * np.sin(1.1 * t), 25 * np.cos(0.7 * t), 90 * t], axis=1), degrees=True)
    # Gaps: at the start, of 2, 5, 9 and 15 frames, two with one sample between them, at the end.
    gaps = [(0, 3), (20, 22), (40, 45), (70, 79), (95, 110), (114, 117), (118, 121), (127, 130)]
    max_gap = 10
    missing = np.zeros(n, bool)
    for a, b in gaps:
        missing[a:b] = True
    cubic = np.full((n, 3), np.nan)
    linear = np.full((n, 3), np.nan)
    cubic[~missing] = linear[~missing] = p[~missing]
    slerp = [None if m else r.as_matrix().flatten(order="F").tolist() for m, r in zip(missing, rot)]
    filled = []
    for a, b in gaps:
        k0, k1 = a - 1, b  # the defined edges
        if k0 < 0 or k1 >= n or b - a > max_gap:
            continue
        filled.append([a, b])
        tt = t[a:b]
        four = k0 >= 1 and k1 + 1 < n and not missing[k0 - 1] and not missing[k1 + 1]
        idx = [k0 - 1, k0, k1, k1 + 1]
        for c in range(3):
            linear[a:b, c] = np.interp(tt, t[[k0, k1]], p[[k0, k1], c])
            if four:
                cs = CubicSpline(t[idx], p[idx, c])
                assert np.allclose(cs(tt), np.polyval(np.polyfit(t[idx], p[idx, c], 3), tt), rtol=0, atol=1e-6)
                cubic[a:b, c] = cs(tt)
            else:
                cubic[a:b, c] = linear[a:b, c]
        between = Slerp(t[[k0, k1]], rot[[k0, k1]])(tt)
        for k, r in zip(range(a, b), between):
            slerp[k] = r.as_matrix().flatten(order="F").tolist()
    js = lambda x: [None if not np.isfinite(v) else float(v) for v in x]
    return {"scipy": scipy.__version__, "frequency": 100.0, "max_gap_seconds": 0.1, "time": t.tolist(),
            "p": [js(np.where(missing, np.nan, p[:, c])) for c in range(3)],
            "rotation": [None if m else r.as_matrix().flatten(order="F").tolist() for m, r in zip(missing, rot)],
            "filled_gaps": filled,
            "cubic": [js(cubic[:, c]) for c in range(3)], "linear": [js(linear[:, c]) for c in range(3)],
            "slerp": slerp}


def angvel_cases():
    rng = np.random.default_rng(31)
    fs, fc, n = 100.0, 6.0, 300
    t = np.arange(n) / fs
    yaw = 200 * np.sin(2 * np.pi * 0.4 * t) + rng.normal(0, 0.8, n)  # through +-180: the sign flip
    pitch = 25 * np.sin(2 * np.pi * 1.1 * t) + rng.normal(0, 0.8, n)
    roll = 10 * t + rng.normal(0, 0.8, n)
    rot = Rotation.from_euler("ZYX", np.stack([yaw, pitch, roll], axis=1), degrees=True)
    tracked = np.ones(n, bool)
    tracked[120:126] = False  # stretches of 120 and 154 frames,
    tracked[280:283] = False  # then two of 7, too short to filter (5 defined frames each)
    tracked[290:293] = False
    sos = butter(2, fc, fs=fs, output="sos")
    out = {"scipy": scipy.__version__, "fs": fs, "fc": fc, "time": t.tolist(), "tracked": tracked.astype(int).tolist(),
           "matrices": [m.flatten(order="F").tolist() for m in rot.as_matrix()]}
    for frame in ("global", "local"):
        w = np.full((n, 3), np.nan)
        for k in range(1, n - 1):
            if tracked[k - 1] and tracked[k] and tracked[k + 1]:
                d = rot[k + 1] * rot[k - 1].inv() if frame == "global" else rot[k - 1].inv() * rot[k + 1]
                w[k] = np.degrees(d.as_rotvec()) / (t[k + 1] - t[k - 1])
        raw = w.copy()
        ok = np.isfinite(w[:, 0])
        k = 0
        while k < n:
            if not ok[k]:
                k += 1
                continue
            e = k
            while e < n and ok[e]:
                e += 1
            if e - k > 9:
                for c in range(3):
                    w[k:e, c] = sosfiltfilt(sos, w[k:e, c], padlen=padlen(fc, fs, e - k))
            k = e
        js = lambda a: [None if not np.isfinite(v) else float(v) for v in a]
        out[frame] = {"raw": [js(raw[:, c]) for c in range(3)], "filtered": [js(w[:, c]) for c in range(3)]}
    return out


def events_cases():
    rng = np.random.default_rng(27)
    fs, n, offset = 1000.0, 4000, -55.0
    t = np.arange(n) / fs
    load = np.zeros(n)
    for on, off in ((300, 900), (1500, 2100), (2700, 3300)):  # stance: a half sine of 800 N
        k = np.arange(on, off)
        load[on:off] = 800 * np.sin(np.pi * (k - on) / (off - on))
    load[1200:1220] = 300  # a 20 ms spike: noise, not a contact
    load[1800:1830] = 0    # a 30 ms dip inside a contact: not a flight
    f = offset - load + rng.normal(0, 2, n)  # a load reads negative
    loaded = -(f - offset) > 20
    runs = []
    k = 0
    while k < n:
        if not loaded[k]:
            k += 1
            continue
        e = k
        while e < n and loaded[e]:
            e += 1
        runs.append([k, e])
        k = e
    joined = []
    for r in runs:
        if joined and t[r[0]] - t[joined[-1][1]] < 0.05:
            joined[-1][1] = r[1]
        else:
            joined.append(r)
    contacts = [r for r in joined if t[min(r[1], n - 1)] - t[r[0]] >= 0.05]
    # A series over three cycles (strike to strike) on an uneven time base, each at 101 points.
    ts = np.cumsum(rng.uniform(0.008, 0.012, 600))
    v = 30 * np.sin(2 * np.pi * ts / 1.2) + ts * 5
    strikes = [0.5, 1.7, 2.9, 4.1]
    curves = [np.interp(np.linspace(a, b, 101), ts, v) for a, b in zip(strikes[:-1], strikes[1:])]
    c = np.array(curves)
    return {"fs": fs, "offset": offset, "force": f.tolist(), "contacts": contacts,
            "series": {"time": ts.tolist(), "values": v.tolist(), "strikes": strikes, "curves": c.tolist(),
                       "mean": c.mean(axis=0).tolist(), "sd": c.std(axis=0, ddof=1).tolist()}}


def main():
    os.makedirs(OUT, exist_ok=True)
    for name, data in (("euler.json", euler()), ("butter.json", butter_cases()), ("stats.json", stats_cases()),
                       ("fill.json", fill_cases()), ("angvel.json", angvel_cases()), ("events.json", events_cases())):
        with open(os.path.join(OUT, name), "w") as f:
            json.dump(data, f)
            f.write("\n")
        print("wrote", os.path.join(OUT, name))


if __name__ == "__main__":
    main()
