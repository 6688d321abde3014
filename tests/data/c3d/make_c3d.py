#!/usr/bin/env python3
"""Writes the C3D fixtures in generated/ and their expectations, expected.json.

An independent generator: a small C3D writer from the format's description (c3d.org), sharing
no code with the reader. Every processor type (Intel, DEC with VAX floats, MIPS big-endian) and
both storages hold the same trial with known values:

  gen-<processor>-<int|float>.c3d  20 frames at 100 Hz; 3 markers (marker 1 a gap every tenth
      frame, residual word -1); 21 analog channels at 400 Hz (OFFSET, SCALE, GEN_SCALE 2): a
      type-2, a type-1 and a type-3 force plate and an EMG channel; EVENT group with contexts;
      ROTATION with 2 segments. Integer files in cm (POINT:SCALE 0.25), float files in m.
  gen-labels2.c3d   300 markers: POINT:LABELS holds 255, LABELS2 the rest.
  gen-long.c3d      70,000 frames of one analog channel: the header's last frame is 65535, the
      count is in TRIAL:ACTUAL_START_FIELD / ACTUAL_END_FIELD and POINT:FRAMES (float).
  walk_01.c3d       the C3D of the measurement in ../measurement (walk_01.tsv, walk_01_a.tsv,
      walk_01_f_1.tsv, walk_01_f_2.tsv), written from those TSVs as a C3D export of the same
      trial holds it (Intel, float, mm): the 23 markers (hidden ones with residual -1), the five
      analog channels then the two plates' twelve channels at 500 Hz, the plates as type 2 in
      their own axes (the TSVs' local force, moments in N.mm), the events in c3d.org's form
      (context Left, label Foot Strike). It agrees with the TSVs in frames, rates and event times.

Run from this folder: python3 make_c3d.py
"""

import json
import math
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "generated")
BLOCK = 512


class Numbers:
    """The number encodings of one processor type."""

    def __init__(self, proc):
        self.proc = proc
        self.end = ">" if proc == "mips" else "<"

    def i16(self, v):
        return struct.pack(self.end + "h", v)

    def u16(self, v):
        return struct.pack(self.end + "H", v)

    def f32(self, v):
        if self.proc != "dec":
            return struct.pack(self.end + "f", v)
        if v == 0:
            return b"\0\0\0\0"
        # VAX F = IEEE single x 4 with its two 16-bit halves swapped (each half little-endian).
        bits = struct.unpack("<I", struct.pack("<f", v * 4))[0]
        return struct.pack("<HH", bits >> 16, bits & 0xFFFF)


def param_bytes(n, name, group_id, ptype, dims, values):
    """One parameter record without its link, and the link's position in it."""
    body = struct.pack("b", ptype) + struct.pack("B", len(dims)) + bytes(dims)
    if ptype == -1:
        body += values
    else:
        for v in values:
            body += struct.pack("b", v) if ptype == 1 else n.i16(v) if ptype == 2 else n.f32(v)
    body += b"\0"  # no description
    head = struct.pack("b", len(name)) + struct.pack("b", group_id) + name.encode()
    return head, body


def chars(strings, width=None):
    width = width or max(1, max(len(s) for s in strings))
    return [width, len(strings)], b"".join(s.ljust(width).encode() for s in strings)


class C3d:
    def __init__(self, proc):
        self.n = Numbers(proc)
        self.proc = proc
        self.groups = {}  # name -> (id, [params])

    def add(self, group, name, ptype, dims, values):
        gid = self.groups.setdefault(group, (len(self.groups) + 1, []))[0]
        self.groups[group][1].append((name, ptype, dims, values))

    def floats(self, group, name, values, dims=None):
        self.add(group, name, 4, dims if dims is not None else ([len(values)] if len(values) != 1 else []), values)

    def ints(self, group, name, values, dims=None):
        self.add(group, name, 2, dims if dims is not None else ([len(values)] if len(values) != 1 else []), values)

    def text(self, group, name, strings, width=None):
        dims, data = chars(strings, width)
        self.add(group, name, -1, dims, data)

    def parameters(self, blocks):
        records = []
        for gname, (gid, params) in self.groups.items():
            records.append((struct.pack("b", len(gname)) + struct.pack("b", -gid) + gname.encode(), b"\0"))
            for name, ptype, dims, values in params:
                records.append(param_bytes(self.n, name, gid, ptype, dims, values))
        out = bytes([1, 0x50, blocks, 83 + {"intel": 1, "dec": 2, "mips": 3}[self.proc]])
        for i, (head, body) in enumerate(records):
            link = 0 if i == len(records) - 1 else len(body) + 2
            out += head + self.n.i16(link) + body
        return out + b"\0" * (blocks * BLOCK - len(out))

    def header(self, points, analog_per_frame, first, last, scale, data_block, samples, rate):
        n = self.n
        h = bytes([2, 0x50]) + n.u16(points) + n.u16(analog_per_frame) + n.u16(first) + n.u16(last)
        h += n.u16(10) + n.f32(scale) + n.u16(data_block) + n.u16(samples) + n.f32(rate)
        return h + b"\0" * (BLOCK - len(h))


def pad(b):
    return b + b"\0" * (-len(b) % BLOCK)


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


# ---- The trial ------------------------------------------------------------------------------

FRAMES, RATE, SAMPLES = 20, 100.0, 4
POINTS = 3
COUNTS_MM = 2.5  # integer files: 0.25 cm per count


def point_counts(p, f):
    """Marker p at frame f (0-based) in counts of 2.5 mm, or None where it is a gap."""
    if p == 1 and f % 10 == 3:
        return None
    return (40 + f + 100 * p, -(8 * f) + 30 * p, 200 + 3 * p - f)


# Plates: the load is the same on each, in the plate's axes (z down): F (N), COP on the surface
# relative to its centre (mm), free moment Tz (N.mm). Each plate's x axis points along the lab's
# +Y, its y along +X, so z = x cross y is the lab's -Z.
F = [10.0, 20.0, 500.0]
COP = [50.0, -30.0]
TZ = 2000.0
CENTRES = [[1000.0, 500.0, 0.0], [2000.0, 500.0, 0.0], [3000.0, 500.0, 0.0]]
HALF_X, HALF_Y = 300.0, 200.0  # plate x is lab Y, plate y is lab X
ORIGIN2 = [0.0, 0.0, -40.0]
ORIGIN3 = [120.0, 200.0, -45.0]  # type 3: sensor offsets a, b and the surface's depth az0


def corners(c):
    # 1: +x+y, 2: -x+y, 3: -x-y, 4: +x-y in plate axes; plate x = lab Y, plate y = lab X.
    out = []
    for sx, sy in ((1, 1), (-1, 1), (-1, -1), (1, -1)):
        out.append([c[0] + sy * HALF_Y, c[1] + sx * HALF_X, c[2]])
    return out


def plate_channels():
    """The 20 plate channel values (N, N.mm) and the expected lab values per plate."""
    m_surface = cross([COP[0], COP[1], 0.0], F)
    m_surface[2] += TZ
    # Type 2: moments about the plate's origin, which lies at ORIGIN from the surface's centre
    # (z < 0: below it in z-down axes): M_surface = M_origin + F x ORIGIN.
    r = cross(F, ORIGIN2)
    m_origin = [m_surface[k] - r[k] for k in range(3)]
    type2 = F + m_origin
    type1 = F + COP + [TZ]
    # Type 3 (Kistler): eight sensor forces, which give F and the moments about the sensor
    # plane's centre from the sensor offsets a, b; then to the surface, az0 above (z < 0).
    a, b, az0 = ORIGIN3
    type3 = [4.0, 6.0, 12.0, 8.0, 100.0, 150.0, 120.0, 130.0]
    fx12, fx34, fy14, fy23, fz1, fz2, fz3, fz4 = type3
    f3 = [fx12 + fx34, fy14 + fy23, fz1 + fz2 + fz3 + fz4]
    m3 = [b * (fz1 + fz2 - fz3 - fz4), a * (fz2 + fz3 - fz1 - fz4), b * (fx34 - fx12) + a * (fy14 - fy23)]
    r3 = cross(f3, [0.0, 0.0, az0])
    m3 = [m3[k] + r3[k] for k in range(3)]
    cop3 = [-m3[1] / f3[2], m3[0] / f3[2]]
    tz3 = m3[2] - (cop3[0] * f3[1] - cop3[1] * f3[0])
    loads = [(F, COP, TZ), (F, COP, TZ), (f3, cop3, tz3)]
    expected = []
    for c, (f, cop, tz) in zip(CENTRES, loads):
        # Plate x is lab Y, plate y lab X, plate z lab -Z.
        expected.append({"force": [f[1], f[0], -f[2]], "cop": [c[0] + cop[1], c[1] + cop[0], c[2]],
                         "free_moment": tz / 1000, "corners": corners(c)})
    return type2, type1, type3, expected


def build(proc, storage):
    integer = storage == "int"
    c = C3d(proc)
    type2, type1, type3, expected = plate_channels()
    plate_values = type2 + type1 + type3
    channels = len(plate_values) + 1
    # Analog: (raw - OFFSET) x SCALE x GEN_SCALE. Offsets and scales that make every value exact.
    gen = 2.0
    scale = [0.25] * 3 + [1.0] * 3 + [0.25] * 3 + [0.125, 0.125, 1.0] + [0.125] * 8 + [0.25]
    offset = [10 + ch for ch in range(channels)]

    def raw(ch, sample):
        if ch < len(plate_values):
            return plate_values[ch] / (scale[ch] * gen) + offset[ch]
        return offset[ch] + (sample % 50) - 25  # EMG: (s % 50 - 25) x 0.5

    units = "cm" if integer else "m"
    to_unit = 0.1 if integer else 0.001  # mm -> file unit
    point_scale = 0.25 if integer else -1.0
    n = c.n
    word = 2 if integer else 4
    frame_bytes = (POINTS * 4 + channels * SAMPLES) * word
    data_block = 2 + 3 + 1  # header, 3 parameter blocks, one spare block
    data_blocks = -(-FRAMES * frame_bytes // BLOCK)
    rotation_block = data_block + data_blocks

    c.ints("POINT", "USED", [POINTS])
    c.floats("POINT", "SCALE", [point_scale])
    c.floats("POINT", "RATE", [RATE])
    c.ints("POINT", "DATA_START", [data_block])
    c.ints("POINT", "FRAMES", [FRAMES])
    c.text("POINT", "UNITS", [units])
    c.text("POINT", "LABELS", ["LHEE", "RHEE", "SACR"])
    c.ints("ANALOG", "USED", [channels])
    c.floats("ANALOG", "RATE", [RATE * SAMPLES])
    c.floats("ANALOG", "GEN_SCALE", [gen])
    c.floats("ANALOG", "SCALE", scale)
    c.ints("ANALOG", "OFFSET", offset)
    labels = ["FX1", "FY1", "FZ1", "MX1", "MY1", "MZ1", "FX2", "FY2", "FZ2", "PX2", "PY2", "TZ2",
              "FX12", "FX34", "FY14", "FY23", "FZ1_3", "FZ2_3", "FZ3_3", "FZ4_3", "EMG"]
    c.text("ANALOG", "LABELS", labels)
    c.text("ANALOG", "UNITS", ["N"] * 3 + ["Nmm"] * 3 + ["N"] * 3 + ["mm", "mm", "Nmm"] + ["N"] * 8 + ["V"])
    c.ints("FORCE_PLATFORM", "USED", [3])
    c.ints("FORCE_PLATFORM", "TYPE", [2, 1, 3])
    chan = list(range(1, 7)) + [0, 0] + list(range(7, 13)) + [0, 0] + list(range(13, 21))
    c.ints("FORCE_PLATFORM", "CHANNEL", chan, dims=[8, 3])
    corner_values = [v for e in expected for k in e["corners"] for v in k]
    c.floats("FORCE_PLATFORM", "CORNERS", [v * to_unit for v in corner_values], dims=[3, 4, 3])
    c.floats("FORCE_PLATFORM", "ORIGIN", [v * to_unit for v in ORIGIN2 + [0, 0, 0] + ORIGIN3], dims=[3, 3])
    c.ints("EVENT", "USED", [3])
    c.text("EVENT", "CONTEXTS", ["Left", "Right", "General"])
    c.text("EVENT", "LABELS", ["Foot Strike", "Foot Off", "Start"])
    c.floats("EVENT", "TIMES", [0, 0.05, 0, 0.12, 0, 0.15], dims=[2, 3])
    c.ints("ROTATION", "USED", [2])
    c.ints("ROTATION", "DATA_START", [rotation_block])
    c.floats("ROTATION", "RATE", [RATE])
    c.text("ROTATION", "LABELS", ["pelvis", "thigh"])
    c.text("SUBJECTS", "NAMES", ["Test Subject"])

    data = b""
    for f in range(FRAMES):
        for p in range(POINTS):
            counts = point_counts(p, f)
            if counts is None:
                data += (n.i16(0) * 3 + n.i16(-1)) if integer else (n.f32(0) * 3 + n.f32(-1))
            elif integer:
                data += b"".join(n.i16(v) for v in counts) + n.i16(0x0203)
            else:
                data += b"".join(n.f32(v * COUNTS_MM / 1000) for v in counts) + n.f32(0x0203)
        for s in range(SAMPLES):
            for ch in range(channels):
                v = raw(ch, f * SAMPLES + s)
                data += n.i16(int(round(v))) if integer else n.f32(v)
    rotations = b""
    for f in range(FRAMES):
        for seg in range(2):
            t = math.radians(f)
            if seg == 0:  # about z by f degrees
                R = [[math.cos(t), -math.sin(t), 0], [math.sin(t), math.cos(t), 0], [0, 0, 1]]
            else:  # about x by 2f degrees
                u = 2 * t
                R = [[1, 0, 0], [0, math.cos(u), -math.sin(u)], [0, math.sin(u), math.cos(u)]]
            pos = [(100 * seg + f) * to_unit, 10 * to_unit, 50 * to_unit]  # mm 100 seg + f, 10, 50
            M = [R[0] + [pos[0]], R[1] + [pos[1]], R[2] + [pos[2]], [0, 0, 0, 1]]
            reliability = -1.0 if (seg == 1 and f == 5) else 0.5
            rotations += b"".join(n.f32(M[row][col]) for col in range(4) for row in range(4)) + n.f32(reliability)
    params = c.parameters(3)
    head = c.header(POINTS, channels * SAMPLES, 1, FRAMES, point_scale, data_block, SAMPLES, RATE)
    body = head + params + b"\0" * BLOCK + pad(data) + pad(rotations)
    return body, expected


def build_labels2():
    c = C3d("intel")
    n = c.n
    count = 300
    names = ["M%03d" % i for i in range(1, count + 1)]
    c.ints("POINT", "USED", [count])
    c.floats("POINT", "SCALE", [-1.0])
    c.floats("POINT", "RATE", [50.0])
    c.ints("POINT", "DATA_START", [5])
    c.text("POINT", "UNITS", ["mm"])
    c.text("POINT", "LABELS", names[:255])
    c.text("POINT", "LABELS2", names[255:])
    data = b""
    for f in range(2):
        for p in range(count):
            data += n.f32(p) + n.f32(f) + n.f32(1.5) + n.f32(0)
    return c.header(count, 0, 1, 2, -1.0, 5, 0, 50.0) + c.parameters(3) + pad(data)


def build_long():
    c = C3d("intel")
    n = c.n
    frames = 70000
    c.ints("POINT", "USED", [0])
    c.floats("POINT", "SCALE", [-1.0])
    c.floats("POINT", "RATE", [1000.0])
    c.ints("POINT", "DATA_START", [3])
    c.floats("POINT", "FRAMES", [float(frames)])
    c.ints("ANALOG", "USED", [1])
    c.floats("ANALOG", "RATE", [1000.0])
    c.text("ANALOG", "LABELS", ["SYNC"])
    c.ints("TRIAL", "ACTUAL_START_FIELD", [1, 0])
    c.ints("TRIAL", "ACTUAL_END_FIELD", [frames & 0xFFFF, frames >> 16])
    data = b"".join(n.f32(f % 1000) for f in range(frames))
    return c.header(0, 1, 1, 65535, -1.0, 3, 1, 1000.0) + c.parameters(1) + pad(data)


# ---- The C3D of tests/data/measurement's walk_01 -----------------------------------------------

MEASUREMENT = os.path.join(HERE, "..", "measurement")


def read_tsv(name):
    """A QTM TSV export: its key lines (name -> fields) and its data rows (floats, lead columns
    included), the header row's fields."""
    keys, header, rows = {}, None, []
    with open(os.path.join(MEASUREMENT, name), encoding="utf-8") as f:
        for line in f:
            fields = line.rstrip("\r\n").rstrip("\t").split("\t")
            if header is None and fields[0] in ("Frame", "SAMPLE"):
                header = fields
            elif header is None:
                keys.setdefault(fields[0], []).append(fields[1:])
            else:
                rows.append([float(v) for v in fields])
    return keys, header, rows


def build_walk():
    c = C3d("intel")
    n = c.n
    keys, header, frames = read_tsv("walk_01.tsv")
    names = keys["MARKER_NAMES"][0]
    rate = float(keys["FREQUENCY"][0][0])
    _, analog_names, analog = read_tsv("walk_01_a.tsv")
    analog_names = analog_names[2:]
    plates = [read_tsv("walk_01_f_%d.tsv" % k) for k in (1, 2)]
    samples = len(analog) // len(frames)
    analog_rate = rate * samples
    channels = len(analog_names) + 6 * len(plates)
    c.ints("POINT", "USED", [len(names)])
    c.floats("POINT", "SCALE", [-1.0])
    c.floats("POINT", "RATE", [rate])
    c.ints("POINT", "FRAMES", [len(frames)])
    c.text("POINT", "UNITS", ["mm"])
    c.text("POINT", "LABELS", names)
    c.ints("ANALOG", "USED", [channels])
    c.floats("ANALOG", "RATE", [analog_rate])
    c.floats("ANALOG", "GEN_SCALE", [1.0])
    c.floats("ANALOG", "SCALE", [1.0] * channels)
    c.ints("ANALOG", "OFFSET", [0] * channels)
    plate_labels = [q % k for k in (1, 2) for q in ("FX%d", "FY%d", "FZ%d", "MX%d", "MY%d", "MZ%d")]
    c.text("ANALOG", "LABELS", analog_names + plate_labels)
    c.text("ANALOG", "UNITS", ["V"] * len(analog_names) + (["N"] * 3 + ["Nmm"] * 3) * len(plates))
    c.ints("FORCE_PLATFORM", "USED", [len(plates)])
    c.ints("FORCE_PLATFORM", "TYPE", [2] * len(plates))
    first = len(analog_names) + 1
    c.ints("FORCE_PLATFORM", "CHANNEL", list(range(first, first + 6 * len(plates))), dims=[6, len(plates)])
    corners = []
    for plate_keys, _, _ in plates:
        for corner in ("POSX_POSY", "NEGX_POSY", "NEGX_NEGY", "POSX_NEGY"):
            corners += [float(plate_keys["FORCE_PLATE_CORNER_%s_%s" % (corner, a)][0][0]) for a in "XYZ"]
    c.floats("FORCE_PLATFORM", "CORNERS", corners, dims=[3, 4, len(plates)])
    c.floats("FORCE_PLATFORM", "ORIGIN", [0.0] * 3 * len(plates), dims=[3, len(plates)])
    # Events: the TSV's names (LHS, RHS) in c3d.org's form, each at its TSV time.
    events = keys.get("EVENT", [])
    sides = {"L": "Left", "R": "Right"}
    c.ints("EVENT", "USED", [len(events)])
    c.text("EVENT", "CONTEXTS", [sides[e[0][0]] for e in events])
    c.text("EVENT", "LABELS", ["Foot Strike" for _ in events])
    c.floats("EVENT", "TIMES", [v for e in events for v in (0.0, float(e[2]))], dims=[2, len(events)])
    blocks = -(-len(c.parameters(64).rstrip(b"\0")) // BLOCK) + 1
    data_block = 2 + blocks
    c.ints("POINT", "DATA_START", [data_block])

    data = b""
    for f, row in enumerate(frames):
        for p in range(len(names)):
            xyz = row[2 + 3 * p:5 + 3 * p]
            if all(v == 0 for v in xyz):  # hidden: QTM's TSV writes 0.000 triplets
                data += n.f32(0) * 3 + n.f32(-1)
            else:
                data += b"".join(n.f32(v) for v in xyz) + n.f32(0)
        for s in range(samples):
            i = f * samples + s
            values = analog[i][2:]
            for _, _, plate_rows in plates:
                force, moment = plate_rows[i][2:5], plate_rows[i][5:8]
                values = values + force + [m * 1000 for m in moment]  # N.m -> N.mm
            data += b"".join(n.f32(v) for v in values)
    head = c.header(len(names), channels * samples, 1, len(frames), -1.0, data_block, samples, rate)
    return head + c.parameters(blocks) + pad(data)


def main():
    os.makedirs(OUT, exist_ok=True)
    expected = None
    for proc in ("intel", "dec", "mips"):
        for storage in ("int", "float"):
            body, expected = build(proc, storage)
            with open(os.path.join(OUT, "gen-%s-%s.c3d" % (proc, storage)), "wb") as f:
                f.write(body)
    with open(os.path.join(OUT, "gen-labels2.c3d"), "wb") as f:
        f.write(build_labels2())
    with open(os.path.join(OUT, "gen-long.c3d"), "wb") as f:
        f.write(build_long())
    with open(os.path.join(OUT, "walk_01.c3d"), "wb") as f:
        f.write(build_walk())
    with open(os.path.join(OUT, "expected.json"), "w") as f:
        json.dump({"plates": expected}, f, indent=1)
        f.write("\n")


if __name__ == "__main__":
    main()
