#!/usr/bin/env python3
"""Writes the small files the viewer's e2e tests (tests/e2e/honest.test.mjs) open: files that
are not QTM TSV exports, a take whose Time column goes back, and a body that is never tracked;
and a drone's export set (drone_01.tsv: 3D, five markers on the drone; drone_01_6D.tsv: 6D, the
body Drone made from them), which opens as one measurement (tests/web/plotted-defaults.test.js,
tests/e2e/compare.test.mjs).
Run from anywhere: python3 tests/data/viewer/make_viewer_fixtures.py"""
import math
import os
import struct
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))


def write(name, data):
    with open(os.path.join(HERE, name), 'wb') as f:
        f.write(data if isinstance(data, bytes) else data.encode('ascii'))


def png_1x1():
    def chunk(kind, body):
        return struct.pack('>I', len(body)) + kind + body + struct.pack('>I', zlib.crc32(kind + body) & 0xFFFFFFFF)
    ihdr = struct.pack('>IIBBBBB', 1, 1, 8, 2, 0, 0, 0)
    return b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', ihdr) + chunk(b'IDAT', zlib.compress(b'\x00\xff\x00\x00')) + chunk(b'IEND', b'')


def header_6d(frames, names):
    n = len(names)
    keys = [
        ('NO_OF_FRAMES', frames), ('NO_OF_CAMERAS', 8), ('NO_OF_BODIES', n), ('FREQUENCY', 100),
        ('NO_OF_ANALOG', 0), ('ANALOG_FREQUENCY', 0), ('DESCRIPTION', '--'), ('DATA_INCLUDED', '6D'),
    ]
    lines = [f'{k}\t{v}' for k, v in keys]
    lines.append('BODY_NAMES\t' + '\t'.join(names))
    cols = ['Frame', 'Time']
    for name in names:
        cols += [f'{name} X', 'Y', 'Z', 'Roll', 'Pitch', 'Yaw', 'Residual'] + [f'Rot[{k}]' for k in range(9)] + ['']
    lines.append('\t'.join(cols))
    return lines


def pose(k, yaw_deg):
    """A body at k mm along X, rotated yaw_deg about Z: 16 fields (rotation matrix column-major)."""
    c, s = math.cos(math.radians(yaw_deg)), math.sin(math.radians(yaw_deg))
    rot = [c, s, 0, -s, c, 0, 0, 0, 1]
    vals = [10.0 * k, 100.0, 1000.0, 0.0, 0.0, yaw_deg, 0.5] + rot
    return '\t'.join(f'{v:.5f}' for v in vals) + '\t'


def untracked_fields():
    return '\t'.join(['NaN'] * 16) + '\t'


def time_backwards():
    # 40 frames: frames 1-20 at 0.00 .. 0.19 s, then frames 21-40 of another take at 0.00 .. 0.19 s.
    lines = header_6d(40, ['Drone'])
    for i in range(40):
        t = (i % 20) / 100
        lines.append(f'{i + 1}\t{t:.5f}\t' + pose(i, 2.0 * i))
    return '\r\n'.join(lines) + '\r\n'


def never_tracked():
    # 20 frames of two bodies: "Ghost" (first in the file) never tracked, "Drone" tracked throughout.
    lines = header_6d(20, ['Ghost', 'Drone'])
    for i in range(20):
        lines.append(f'{i + 1}\t{i / 100:.5f}\t' + untracked_fields() + '\t' + pose(i, 3.0 * i))
    return '\r\n'.join(lines) + '\r\n'


DRONE_MARKERS = ['Drone - 1', 'Drone - 2', 'Drone - 3', 'Drone - 4', 'Drone - 5']
DRONE_STAMP = 'TIME_STAMP\t2026-05-04, 11:00:00.000\t2000.00000000'


def drone_pose(i):
    """Frame i of 100 at 100 Hz: the drone circles 400 mm round (0, 0) at 1200 mm, turning to
    face its way (yaw = angle + 90 deg). Returns (position, yaw in degrees)."""
    a = 2 * math.pi * i / 100
    return [400 * math.cos(a), 400 * math.sin(a), 1200.0], math.degrees(a) + 90


def drone_markers(pos, yaw):
    """The four arm ends (150 mm out, at 45 deg) and one on top, in the lab."""
    c, s = math.cos(math.radians(yaw)), math.sin(math.radians(yaw))
    local = [(106.066, 106.066, 0), (-106.066, 106.066, 0), (-106.066, -106.066, 0), (106.066, -106.066, 0), (0, 0, 40)]
    return [[pos[0] + c * x - s * y, pos[1] + s * x + c * y, pos[2] + z] for x, y, z in local]


def drone_3d():
    n = len(DRONE_MARKERS)
    lines = ['FILE_VERSION\t2.0.0', 'NO_OF_FRAMES\t100', 'NO_OF_CAMERAS\t8', f'NO_OF_MARKERS\t{n}', 'FREQUENCY\t100',
             'NO_OF_ANALOG\t0', 'ANALOG_FREQUENCY\t0', 'DESCRIPTION\t--', DRONE_STAMP, 'DATA_INCLUDED\t3D',
             'MARKER_NAMES\t' + '\t'.join(DRONE_MARKERS), 'TRAJECTORY_TYPES\t' + '\t'.join(['Measured'] * n),
             '\t'.join(['Frame', 'Time'] + [f'{m} {a}' for m in DRONE_MARKERS for a in 'XYZ']) + '\t']
    for i in range(100):
        pts = drone_markers(*drone_pose(i))
        lines.append(f'{i + 1}\t{i / 100:.5f}\t' + '\t'.join(f'{v:.3f}' for p in pts for v in p))
    return '\r\n'.join(lines) + '\r\n'


def drone_6d():
    lines = ['FILE_VERSION\t2.0.0', 'NO_OF_FRAMES\t100', 'NO_OF_CAMERAS\t8', 'NO_OF_BODIES\t1', 'FREQUENCY\t100',
             'NO_OF_ANALOG\t0', 'ANALOG_FREQUENCY\t0', 'DESCRIPTION\t--', DRONE_STAMP, 'DATA_INCLUDED\t6D',
             'BODY_NAMES\tDrone', 'TRANSLATION_ORIGIN\tGlobal\t', 'ROTATION_ORIGIN\tGlobal\t',
             '\t'.join(['Frame', 'Time', 'Drone X', 'Y', 'Z', 'Roll', 'Pitch', 'Yaw', 'Residual'] + [f'Rot[{k}]' for k in range(9)]) + '\t']
    for i in range(100):
        pos, yaw = drone_pose(i)
        c, s = math.cos(math.radians(yaw)), math.sin(math.radians(yaw))
        vals = pos + [0.0, 0.0, (yaw + 180) % 360 - 180, 0.8] + [c, s, 0, -s, c, 0, 0, 0, 1]
        lines.append(f'{i + 1}\t{i / 100:.5f}\t' + '\t'.join(f'{v:.5f}' for v in vals) + '\t')
    return '\r\n'.join(lines) + '\r\n'


write('image.png', png_1x1())
write('excel-comma.csv', 'Frame,Time,Drone X,Drone Y,Drone Z\r\n1,0.000,1.0,2.0,3.0\r\n2,0.010,1.1,2.1,3.1\r\n')
write('excel-semicolon.csv', 'Frame;Time;Drone X;Drone Y;Drone Z\r\n1;0,000;1,0;2,0;3,0\r\n2;0,010;1,1;2,1;3,1\r\n')
write('6d-time-backwards.tsv', time_backwards())
write('6d-never-tracked.tsv', never_tracked())
write('drone_01.tsv', drone_3d())
write('drone_01_6D.tsv', drone_6d())
