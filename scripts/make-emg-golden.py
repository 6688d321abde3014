#!/usr/bin/python3
"""Writes the synthetic EMG recording and the SciPy golden data the EMG tests read (issue 28).

Run once with Debian's SciPy (apt-get install -y python3-scipy): /usr/bin/python3 scripts/make-emg-golden.py

tests/data/emg/emg_01_a.tsv: a QTM analog export (the key block and SAMPLE TIME columns of
tests/data/measurement/walk_01_a.tsv, CRLF, 6 decimals) at 2000 Hz for 2.5 s: 'EMG R VL' and
'EMG R BF', bursts of band-limited noise (seeded) on a quiet floor with a DC offset, and 'Sync'.
tests/data/emg/emg_02_a.tsv: one channel at 500 Hz, where the default 450 Hz edge is not below
half the rate.

tests/data/golden/analysis/emg.json, from the values as written in the files (6 decimals).
Per channel ('EMG R VL' all three, 'EMG R BF' its envelope and onsets), to 12 significant digits:
- filtered: the mean removed, then butter(2, [20, 450], 'bandpass', fs=fs, output='sos') by
  sosfiltfilt(sos, x, padlen=filter_pad(20, fs)) (analysis::filter_pad: two periods of the low edge,
  at least 9; SciPy's own default would be 3 * (2 * 2 + 1) = 15 samples, a start-up left at each end);
- envelope: |filtered| by sosfiltfilt(butter(2, 6, fs=fs, output='sos'), padlen=filter_pad(6, fs));
- rms: numpy's sqrt of the mean of filtered^2 over the 2 * floor(0.05 * fs / 2) + 1 samples centred
  on each (np.convolve 'same', divided by the count of samples in the file under the window);
- onsets of each channel's envelope: the quietest 0.5 s (windows starting every 0.05 s, lowest
  mean), mean + 3 * SD (ddof=1); runs above it of at least 25 ms (t[off] - t[on], off the first
  sample back at or below), with a sample at or below it on each side;
- welch: scipy.signal.welch(x, fs) with its defaults (hann, nperseg 256, noverlap 128, detrend
  'constant', density, one-sided, mean) over samples [1000, 3000) of 'EMG R VL', with the mean
  frequency sum(f P) / sum(P) and the median (the first f where cumsum(P) reaches half its sum);
  and over its first 200 samples (one segment of 200: nperseg = n, as SciPy does);
- low_rate: the 500 Hz file's filtered signal with the high edge lowered to 0.95 * 250 Hz.
"""
import json
import os

import numpy as np
import scipy
from scipy.signal import butter, sosfilt, sosfiltfilt, welch

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "data")
FS = 2000.0
SECONDS = 2.5
# Bursts (s): on, off; amplitude (V) of each channel's activity.
BURSTS = {"EMG R VL": ([(0.70, 1.20), (1.65, 2.05)], 0.40), "EMG R BF": ([(0.95, 1.45)], 0.25)}
FLOOR, OFFSET = 0.004, 0.015


def digits(a):
    """12 significant digits: the tests' tolerances are 1e-9 of the signal's peak."""
    return [float("%.12g" % v) for v in a]


def padlen(fc, fs, n):
    """analysis::filter_pad(fc, fs), at most n - 1 as analysis::filtfilt takes it."""
    return min(max(9, int(np.ceil(2 * fs / fc))), n - 1)


def synth(rng, n, fs, bursts, amplitude):
    """Noise band-limited to 30-300 Hz, raised to `amplitude` inside each burst (20 ms ramps)."""
    t = np.arange(n) / fs
    shape = butter(4, [30, min(300, 0.45 * fs)], "bandpass", fs=fs, output="sos")
    noise = sosfilt(shape, rng.normal(0, 1, n))
    noise /= noise.std()
    gain = np.full(n, FLOOR)
    for on, off in bursts:
        ramp = np.clip(np.minimum(t - on, off - t) / 0.02, 0, 1)
        gain = np.maximum(gain, amplitude * (0.5 - 0.5 * np.cos(np.pi * ramp)))
    return np.round(OFFSET + gain * noise, 6)


def write_tsv(path, fs, names, columns):
    n = len(columns[0])
    lines = ["FILE_VERSION\t2.0.0", "TOT_NO_OF_CHAN\t%d" % len(names), "NO_OF_CALC_CHAN\t0",
             "TIME_STAMP\t2026-05-04, 14:02:11.250\t91731.25000000", "DESCRIPTION\t--", "DATA_INCLUDED\tANALOG",
             "CHANNEL_NAMES\t" + "\t".join(names), "CHANNEL_GAIN\t" + "\t".join("1" for _ in names),
             "CHANNEL_FREQUENCIES\t" + "\t".join("%d" % fs for _ in names),
             "CHANNEL_SAMPLE_COUNTS\t" + "\t".join("%d" % n for _ in names),
             "SAMPLE\tTIME\t" + "\t".join(names)]
    for k in range(n):
        lines.append("%d\t%.5f\t" % (k + 1, k / fs) + "\t".join("%.6f" % c[k] for c in columns))
    with open(path, "w", newline="") as f:
        f.write("\r\n".join(lines) + "\r\n")
    return np.array([float("%.5f" % (k / fs)) for k in range(n)])


def chain(x, fs, high=450.0):
    """The mean removed, band-passed; its envelope; its moving RMS."""
    n = len(x)
    sos = butter(2, [20.0, high], "bandpass", fs=fs, output="sos")
    filtered = sosfiltfilt(sos, x - x.mean(), padlen=padlen(20.0, fs, n))
    envelope = sosfiltfilt(butter(2, 6.0, fs=fs, output="sos"), np.abs(filtered), padlen=padlen(6.0, fs, n))
    half = int(np.floor(0.05 * fs / 2))
    box = np.ones(2 * half + 1)
    rms = np.sqrt(np.convolve(filtered ** 2, box, "same") / np.convolve(np.ones(n), box, "same"))
    return filtered, envelope, rms


def onsets(env, t, fs):
    m = int(round(0.5 * fs))
    step = max(1, m // 10)
    starts = range(0, len(env) - m + 1, step)
    means = [env[s:s + m].mean() for s in starts]
    s = list(starts)[int(np.argmin(means))]
    base = env[s:s + m]
    threshold = base.mean() + 3 * base.std(ddof=1)
    above = env > threshold
    events = []
    k, n = 0, len(env)
    while k < n:
        if not above[k]:
            k += 1
            continue
        e = k
        while e < n and above[e]:
            e += 1
        if t[min(e, n - 1)] - t[k] >= 0.025:
            if k > 0:
                events.append(["onset", k])
            if e < n:
                events.append(["offset", e])
        k = e
    return {"baseline": [float(t[s]), float(t[s + m - 1])], "mean": base.mean(), "sd": base.std(ddof=1),
            "threshold": threshold, "events": events}


def spectrum(x, fs):
    f, p = welch(x, fs)
    c = np.cumsum(p)
    return {"frequency": f.tolist(), "power": p.tolist(), "mean": float((f * p).sum() / p.sum()),
            "median": float(f[np.argmax(c >= c[-1] / 2)])}


def main():
    rng = np.random.default_rng(2028)
    n = int(SECONDS * FS)
    names = list(BURSTS)
    columns = [synth(rng, n, FS, *BURSTS[name]) for name in names]
    sync = np.where((np.arange(n) % 20) < 10, 5.0, 0.0)  # a 100 Hz camera's pulse
    os.makedirs(os.path.join(ROOT, "emg"), exist_ok=True)
    t = write_tsv(os.path.join(ROOT, "emg", "emg_01_a.tsv"), FS, names + ["Sync"], columns + [sync])
    channels = {}
    for name, x in zip(names, columns):
        filtered, envelope, rms = chain(x, FS)
        channels[name] = {"bursts": BURSTS[name][0], "envelope": digits(envelope), "onsets": onsets(envelope, t, FS)}
        if name == names[0]:  # the other channel's envelope and onsets only: the file stays small
            channels[name].update({"filtered": digits(filtered), "rms": digits(rms)})
    vl = columns[0]
    low_fs, low_n = 500.0, 1000
    low = synth(np.random.default_rng(2029), low_n, low_fs, [(0.6, 1.4)], 0.3)
    write_tsv(os.path.join(ROOT, "emg", "emg_02_a.tsv"), low_fs, ["EMG L TA"], [low])
    low_filtered = chain(low, low_fs, high=0.95 * low_fs / 2)[0]
    data = {"scipy": scipy.__version__, "fs": FS, "channels": channels,
            "welch": {"range": [1000, 3000], **spectrum(vl[1000:3000], FS)},
            "welch_short": {"range": [0, 200], **spectrum(vl[:200], FS)},
            "low_rate": {"fs": low_fs, "high": 0.95 * low_fs / 2, "filtered": digits(low_filtered)}}
    path = os.path.join(ROOT, "golden", "analysis", "emg.json")
    with open(path, "w") as f:
        json.dump(data, f)
        f.write("\n")
    print("wrote", path, "and tests/data/emg/")


if __name__ == "__main__":
    main()
