// The first stage of the C3D reader: the 512-byte header (block 1) and the parameter section,
// read into plain values. Nothing here trusts a size before checking it against the file.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "c3d/bytes.h"
#include "reader/diagnostics.h"

namespace sixdof::c3d {

// Block 1, as the header's 16-bit words give it (c3d.org numbers them from 1).
struct Header {
  uint8_t parameter_block = 0;   // byte 1: the 1-based block of the parameter section
  uint16_t points = 0;           // word 2
  uint16_t analog_per_frame = 0; // word 3: analog values per frame, all channels
  uint16_t first_frame = 0;      // word 4
  uint16_t last_frame = 0;       // word 5
  double scale = 0;              // words 7-8: POINT:SCALE (< 0: float storage)
  uint16_t data_block = 0;       // word 9: the 1-based block of the data
  uint16_t analog_samples = 0;   // word 10: samples per channel per frame
  double rate = 0;               // words 11-12: frames per second
  // Words 150-234: up to 18 events (where word 150 is 12345).
  struct Event {
    std::string label;
    double time = 0;
  };
  std::vector<Event> events;
};

// One parameter. Values are decoded: numbers (byte, int16 and float types) as doubles, text
// (char type) as one string per row of the first dimension, trailing blanks removed.
struct Parameter {
  std::string group;             // upper case, as the file writes it
  std::string name;
  int8_t type = 0;               // -1 char, 1 byte, 2 int16, 4 float
  std::vector<uint8_t> dims;
  std::vector<double> numbers;
  std::vector<std::string> strings;
  std::string description;
  uint64_t offset = 0;           // of the record in the file

  // The i-th number where there is one; int16 read as unsigned (counts past 32,767), else fallback.
  double number(size_t i, double fallback) const;
  double count(size_t i, double fallback) const;
};

struct Parameters {
  Processor processor = Processor::kIntel;
  std::vector<Parameter> list;  // in file order

  const Parameter* find(std::string_view group, std::string_view name) const;
  double number(std::string_view group, std::string_view name, double fallback) const;
  // GROUP:NAME then GROUP:NAME2, NAME3, ... (LABELS past 255), joined.
  std::vector<std::string> strings(std::string_view group, std::string_view name) const;
  std::vector<double> numbers(std::string_view group, std::string_view name) const;
};

// The processor type byte of the parameter section (84, 85, 86), or -1 where bytes are not a C3D
// (byte 2 not 0x50, or the parameter block outside the file).
int processor_byte(const uint8_t* data, size_t size);

// Reads the header and the parameter section. False (with the error in diag) where the file is
// not a C3D or its parameter section lies outside it; a chain of parameters that breaks off is a
// warning, with the parameters read before it kept.
bool read_header_and_parameters(const Bytes& bytes, reader::Diagnostics& diag, Header* header, Parameters* params);

}  // namespace sixdof::c3d
