// The C3D reader: c3d.org's binary motion-capture format, beside the QTM TSV reader (reader.h).
//
//   if (sixdof::is_c3d(data, size)) {
//     sixdof::C3dResult r = sixdof::parse_c3d(data, size);
//     if (r.error) report(r.error);
//     for (const sixdof::C3dPart& part : r.c3d.parts()) show(part.suffix, *part.capture);
//   }
//
// One C3D holds what QTM writes as several TSV exports of one measurement, so it is read into the
// Captures those exports give (capture.h): markers (name.tsv), ROTATION segments as rigid bodies
// (name_6D.tsv), analog channels at their own rate (name_a.tsv) and one force capture per plate
// (name_f_<n>.tsv) with its ForcePlate, force, moment and centre of pressure computed from its
// channels as the format defines for plate types 1 to 4. Units are the model's: millimetres
// (POINT:UNITS m and cm are converted; the C3D_POINT_UNITS key says so), N, Nm, seconds.
// Every parameter is kept in each capture's Metadata::keys as "GROUP:NAME" with its values as text.
//
// Bytes in, no I/O: the whole file at once, since the parameter section says where the data is
// (POINT:DATA_START, ROTATION:DATA_START). Intel, DEC (VAX floats) and MIPS (big-endian) files,
// integer (scaled) and float storage.
//
// Safe for untrusted input: any byte sequence gives either the captures or an Error (with the byte
// offset of the problem and a sentence), never a crash, a hang or undefined behaviour. Every size
// the file states is checked against the file's length before it is used, so the arrays are
// bounded by the bytes there are; arrays larger than C3dOptions::max_bytes are refused with the
// number. The fuzzer tests/fuzz/c3d_fuzz.cpp keeps this true.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "sixdof/capture.h"
#include "sixdof/errors.h"

namespace sixdof {

struct C3dOptions {
  size_t max_warnings = 100;           // further warnings are counted, not kept
  uint64_t max_bytes = uint64_t{4} << 30;  // the arrays of all parts together
  // Centre of pressure is NaN while the plate's vertical force is below this (N): the moments
  // divided by a force near zero are noise.
  double cop_min_force = 20;
};

// A C3D by its content: byte 2 is 0x50 and byte 1 points at a parameter block inside the file
// whose fourth byte is a known processor type (84 Intel, 85 DEC, 86 MIPS).
bool is_c3d(const char* data, size_t size);

// Bytes that start like a C3D header (a parameter block number of 2 or more first, 0x50 second,
// a NUL byte in the first 512, which no text has, and not a PNG's or a PDF's signature), whether
// or not their parameter block is sound: a caller sends these to parse_c3d,
// whose error then says what is wrong, rather than to the text reader.
bool starts_like_c3d(const char* data, size_t size);

// One of the captures of a C3D, named by the suffix QTM gives the TSV export of that kind.
struct C3dPart {
  std::string suffix;  // "" (3D), "_6D", "_a", "_f_1", "_f_2", ...
  Capture* capture;
};

struct C3d {
  Capture points;               // Kind::k3D at POINT:RATE; holds the file's warnings and events
  Capture bodies;               // Kind::k6D at ROTATION:RATE; no frames without a ROTATION group
  Capture analog;               // Kind::kAnalog at ANALOG:RATE; no frames without analog channels
  std::vector<Capture> plates;  // Kind::kForce, one per plate of FORCE_PLATFORM:USED, at ANALOG:RATE

  // The parts that hold data, in that order (the points always, so a file has one part at least).
  std::vector<C3dPart> parts();
};

struct C3dResult {
  C3d c3d;
  Error error;  // code kNone on success; line and column are 0, offset is the byte
};

C3dResult parse_c3d(const char* data, size_t size, C3dOptions options = {});

}  // namespace sixdof
