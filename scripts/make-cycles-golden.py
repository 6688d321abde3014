#!/usr/bin/python3
"""Writes the numpy golden data the viewer's cycle tests read (tests/data/golden/analysis/cycles-viewer.json).

Run once: /usr/bin/python3 scripts/make-cycles-golden.py
A left and a right series (a knee's flexion each) on one time base at 100 Hz with dropped frames
and a gap (NaN) in each, and each side's strides with their events: the foot strike, the
opposite foot off, the opposite foot strike and the foot off. Written here plainly:
- at_events: each series at each event of its side's strides by numpy.interp on time, NaN where a
  sample either side of the event is NaN (np.interp would bridge the gap);
- left_right: the left series over the Left strides and the right over the Right strides, each
  stride at 101 points by numpy.interp (NaN where a gap lies between the samples either side), the
  mean and the sample SD (ddof=1) at each point of each side, skipping NaN;
- grand: three trials' means at 101 points (the same curve shifted and scaled), their grand mean and
  the SD across the trials' means (ddof=1).
"""
import json
import os

import numpy as np

OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "data", "golden", "analysis", "cycles-viewer.json")


def interp_gapped(x, t, v):
    """np.interp at x, NaN where a sample either side of x is NaN (an exact sample is itself)."""
    out = np.interp(x, t, v)
    for i, xi in enumerate(np.atleast_1d(x)):
        j = np.searchsorted(t, xi, side="left")
        if j < len(t) and t[j] == xi:
            np.atleast_1d(out)[i] = v[j]
            continue
        if j == 0 or j == len(t) or np.isnan(v[j]) or np.isnan(v[j - 1]):
            np.atleast_1d(out)[i] = np.nan
    return out


def curve(t, v, start, end, points=101):
    x = start + np.arange(points) * (end - start) / (points - 1)
    x[-1] = end
    return interp_gapped(x, t, v)


def ensemble(curves):
    a = np.array(curves)
    n = np.sum(~np.isnan(a), axis=0)
    mean = np.nanmean(a, axis=0)
    sd = np.array([np.std(col[~np.isnan(col)], ddof=1) if np.sum(~np.isnan(col)) > 1 else np.nan for col in a.T])
    return mean, sd, n


def nan_list(a):
    return [None if np.isnan(x) else float(x) for x in np.asarray(a, dtype=float)]


def main():
    rng = np.random.default_rng(20261225)
    t = np.arange(0, 6.0, 0.01)
    t = np.delete(t, [37, 38, 212, 401])  # dropped frames
    period = 1.1
    left = 30 + 35 * np.sin(2 * np.pi * (t - 0.2) / period) + rng.normal(0, 0.5, t.size)
    right = 28 + 38 * np.sin(2 * np.pi * (t - 0.75) / period) + rng.normal(0, 0.5, t.size)
    left[(t > 2.405) & (t < 2.47)] = np.nan
    right[(t > 4.013) & (t < 4.06)] = np.nan
    # Strikes off the samples (not on a frame), foot off at 62 % of each stride.
    rs = [0.75 + k * period + d for k, d in enumerate([0.0031, -0.0042, 0.0057, -0.0013, 0.0024])]
    ls = [0.2 + k * period + d for k, d in enumerate([0.0017, 0.0065, -0.0038, 0.0046, -0.0021, 0.0009])]
    events = []
    for side, strikes in (("Right", rs), ("Left", ls)):
        for s in strikes:
            events.append({"name": f"{side} Foot Strike", "context": side, "role": "contact", "time": s})
        for a, b in zip(strikes, strikes[1:]):
            events.append({"name": f"{side} Foot Off", "context": side, "role": "off", "time": a + 0.62 * (b - a)})
    events.sort(key=lambda e: e["time"])

    def strides(side):
        strikes = sorted(e["time"] for e in events if e["context"] == side and e["role"] == "contact")
        other = "Left" if side == "Right" else "Right"
        out = []
        for a, b in zip(strikes, strikes[1:]):
            inside = lambda ctx, role: next((e["time"] for e in events if e["context"] == ctx and e["role"] == role and a < e["time"] < b), None)
            out.append({"start": a, "end": b, "events": {"strike": a, "oppositeOff": inside(other, "off"), "oppositeStrike": inside(other, "contact"), "off": inside(side, "off")}})
        return out

    values = {"Left": left, "Right": right}
    at_events = {}
    left_right = {}
    for side in ("Left", "Right"):
        cyc = strides(side)
        at_events[side] = [{k: (None if x is None else nan_list(interp_gapped(np.array([x]), t, values[side]))[0]) for k, x in c["events"].items()} for c in cyc]
        curves = [curve(t, values[side], c["start"], c["end"]) for c in cyc]
        mean, sd, n = ensemble(curves)
        left_right[side] = {"cycles": [[c["start"], c["end"]] for c in cyc], "mean": nan_list(mean), "sd": nan_list(sd), "count": n.tolist()}

    # Three trials' means: a base curve, shifted and scaled; the grand mean and SD across them.
    p = np.linspace(0, 100, 101)
    base = 20 + 40 * np.sin(np.pi * p / 100) ** 2
    trials = [base, base * 1.05 + 2, base * 0.93 - 1.5]
    trials[2][10:14] = np.nan  # a gap in one trial's mean
    g_mean, g_sd, g_n = ensemble(trials)

    out = {
        "numpy": np.__version__,
        "time": t.tolist(),
        "left": nan_list(left),
        "right": nan_list(right),
        "events": events,
        "at_events": at_events,
        "left_right": left_right,
        "grand": {"trials": [nan_list(x) for x in trials], "mean": nan_list(g_mean), "sd": nan_list(g_sd), "count": g_n.tolist()},
    }
    with open(OUT, "w") as f:
        json.dump(out, f, indent=None, separators=(",", ":"))
        f.write("\n")


if __name__ == "__main__":
    main()
