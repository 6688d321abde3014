#include "c3d/parameters.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <utility>

#include "text.h"

namespace sixdof::c3d {

namespace {

constexpr size_t kBlock = 512;

std::string trimmed(const uint8_t* p, size_t n) {
  while (n > 0 && (p[n - 1] == ' ' || p[n - 1] == '\0')) --n;
  return std::string(reinterpret_cast<const char*>(p), n);
}

std::string upper(std::string s) {
  for (char& c : s) {
    if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
  }
  return s;
}

// A float parameter as the shortest decimal that reads back as that float (0.0833333 rather than
// 0.083333335816860199), the number its writer meant.
double decimal(double f) {
  if (!std::isfinite(f)) return f;
  const float want = static_cast<float>(f);
  char buf[32];
  for (int digits = 6; digits < 9; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, f);
    if (std::strtof(buf, nullptr) == want) return std::strtod(buf, nullptr);
  }
  return f;  // nine digits: the float itself
}

std::string at(uint64_t offset) { return "At byte " + std::to_string(offset) + ": "; }

// The values of a parameter whose data ([data, data + bytes)) has been checked to be in the file.
void decode_values(const Bytes& b, size_t data, uint64_t elements, Parameter* p, reader::Diagnostics& diag) {
  if (p->type == -1) {
    const size_t row = p->dims.empty() ? 1 : p->dims[0];
    const uint64_t rows = row == 0 ? 0 : elements / row;
    p->strings.reserve(rows);
    for (uint64_t r = 0; r < rows; ++r) {
      p->strings.push_back(diag.user_text(trimmed(b.data + data + r * row, row), 0));
    }
    return;
  }
  p->numbers.resize(elements);
  const size_t width = static_cast<size_t>(std::abs(p->type));
  for (uint64_t i = 0; i < elements; ++i) {
    const size_t o = data + i * width;
    p->numbers[i] = p->type == 1 ? b.i8(o) : p->type == 2 ? b.i16(o) : decimal(b.f32(o));
  }
}

}  // namespace

double Parameter::number(size_t i, double fallback) const { return i < numbers.size() ? numbers[i] : fallback; }

double Parameter::count(size_t i, double fallback) const {
  const double v = number(i, fallback);
  return type == 2 && v < 0 ? v + 65536 : v;
}

const Parameter* Parameters::find(std::string_view group, std::string_view name) const {
  for (const Parameter& p : list) {
    if (p.group == group && p.name == name) return &p;
  }
  return nullptr;
}

double Parameters::number(std::string_view group, std::string_view name, double fallback) const {
  const Parameter* p = find(group, name);
  return p ? p->number(0, fallback) : fallback;
}

std::vector<std::string> Parameters::strings(std::string_view group, std::string_view name) const {
  std::vector<std::string> out;
  for (int k = 1;; ++k) {
    const std::string key = k == 1 ? std::string(name) : std::string(name) + std::to_string(k);
    const Parameter* p = find(group, key);
    if (!p) break;
    out.insert(out.end(), p->strings.begin(), p->strings.end());
  }
  return out;
}

std::vector<double> Parameters::numbers(std::string_view group, std::string_view name) const {
  std::vector<double> out;
  for (int k = 1;; ++k) {
    const std::string key = k == 1 ? std::string(name) : std::string(name) + std::to_string(k);
    const Parameter* p = find(group, key);
    if (!p) break;
    out.insert(out.end(), p->numbers.begin(), p->numbers.end());
  }
  return out;
}

int processor_byte(const uint8_t* data, size_t size) {
  if (size < kBlock || data[1] != 0x50 || data[0] == 0) return -1;
  const uint64_t start = (uint64_t{data[0]} - 1) * kBlock;
  if (start + 4 > size) return -1;
  const int p = data[start + 3];
  return p >= 84 && p <= 86 ? p : -1;
}

bool read_header_and_parameters(const Bytes& in, reader::Diagnostics& diag, Header* h, Parameters* params) {
  if (in.size < kBlock) {
    return diag.fail(ErrorCode::kCorrupt, 0, 0, 0,
                     "The file is " + std::to_string(in.size) +
                         " bytes long: a C3D starts with a 512-byte header, so this one is cut short.");
  }
  if (in.data[1] != 0x50) {
    return diag.fail(ErrorCode::kWrongFormat, 0, 0, 1,
                     "At byte 1: expected 0x50, the mark of a C3D header, found 0x" + text::hex(in.data[1]) +
                         "; this is not a C3D file.");
  }
  h->parameter_block = in.data[0];
  const uint64_t start = (uint64_t{h->parameter_block} - 1) * kBlock;
  if (h->parameter_block == 0 || start + 4 > in.size) {
    return diag.fail(ErrorCode::kCorrupt, 0, 0, 0,
                     "At byte 0: the header puts the parameter section at block " +
                         std::to_string(h->parameter_block) + ", outside the file of " + std::to_string(in.size) +
                         " bytes (" + std::to_string(in.size / kBlock) + " blocks).");
  }
  const int type = in.data[start + 3];
  if (type < 84 || type > 86) {
    return diag.fail(ErrorCode::kCorrupt, 0, 0, start + 3,
                     at(start + 3) + "the processor type is " + std::to_string(type) +
                         "; a C3D says 84 (Intel), 85 (DEC) or 86 (MIPS).");
  }
  Bytes b = in;
  b.processor = type == 84 ? Processor::kIntel : type == 85 ? Processor::kDec : Processor::kMips;
  params->processor = b.processor;

  h->points = b.u16(2);
  h->analog_per_frame = b.u16(4);
  h->first_frame = b.u16(6);
  h->last_frame = b.u16(8);
  h->scale = decimal(b.f32(12));
  h->data_block = b.u16(16);
  h->analog_samples = b.u16(18);
  h->rate = decimal(b.f32(20));
  if (b.u16(298) == 12345) {
    const size_t n = b.u16(300) <= 18 ? b.u16(300) : 18;
    for (size_t i = 0; i < n; ++i) {
      h->events.push_back({trimmed(b.data + 396 + 4 * i, 4), decimal(b.f32(304 + 4 * i))});
    }
  }

  // Groups and parameters, each linked to the next by a 16-bit offset from that offset's own
  // position. The chain only moves forward, so it ends.
  const uint64_t blocks = b.u8(start + 2);
  if (blocks == 0 || start + blocks * kBlock > b.size) {
    diag.warn(WarningCode::kFormatQuirk, 0,
              at(start + 2) + "the parameter section claims " + std::to_string(blocks) +
                  " blocks; it was read up to its last parameter within the file.");
  }
  std::vector<std::pair<int, std::string>> groups;
  std::vector<int> group_of;
  uint64_t pos = start + 4;
  const auto broken = [&](uint64_t where, const std::string& what) {
    diag.warn(WarningCode::kFormatQuirk, 0,
              at(where) + what + "; the parameters after it were not read (" + std::to_string(params->list.size()) +
                  " were).");
  };
  while (true) {
    if (!b.fits(pos, 2)) {
      broken(pos, "the parameter section runs off the end of the file");
      break;
    }
    const int length = std::abs(b.i8(pos));
    const int id = b.i8(pos + 1);
    if (length == 0 || id == 0) break;
    const uint64_t link = pos + 2 + length;
    if (!b.fits(pos + 2, length + 2)) {
      broken(pos, "a parameter name runs off the end of the file");
      break;
    }
    const std::string name = upper(trimmed(b.data + pos + 2, length));
    const int next = b.i16(link);
    uint64_t q = link + 2;
    if (id < 0) {
      groups.emplace_back(-id, name);
    } else {
      Parameter p;
      p.name = name;
      p.offset = pos;
      if (!b.fits(q, 2)) {
        broken(pos, "parameter '" + name + "' runs off the end of the file");
        break;
      }
      p.type = b.i8(q);
      const int ndims = b.u8(q + 1);
      q += 2;
      if ((p.type != -1 && p.type != 1 && p.type != 2 && p.type != 4) || ndims > 7 || !b.fits(q, ndims)) {
        broken(pos, "parameter '" + name + "' has type " + std::to_string(p.type) + " and " + std::to_string(ndims) +
                        " dimensions (a C3D has types -1, 1, 2, 4 and up to 7 dimensions)");
        break;
      }
      uint64_t elements = 1;
      for (int d = 0; d < ndims; ++d) {
        p.dims.push_back(b.u8(q + d));
        elements *= p.dims.back();
      }
      q += ndims;
      const uint64_t width = static_cast<uint64_t>(std::abs(p.type));
      if (!b.fits(q, elements * width)) {
        broken(pos, "parameter '" + name + "' claims " + std::to_string(elements * width) + " bytes of values, past the end of the file");
        break;
      }
      decode_values(b, q, elements, &p, diag);
      q += elements * width;
      if (b.fits(q, 1) && b.fits(q + 1, b.u8(q))) p.description = diag.user_text(trimmed(b.data + q + 1, b.u8(q)), 0);
      params->list.push_back(std::move(p));
      group_of.push_back(id);
    }
    if (next == 0) break;
    if (next < 0) {
      broken(link, "the link to the next parameter points backwards (" + std::to_string(next) + ")");
      break;
    }
    pos = link + static_cast<uint64_t>(next);
  }
  for (size_t i = 0; i < params->list.size(); ++i) {
    for (const auto& g : groups) {
      if (g.first == group_of[i]) params->list[i].group = g.second;
    }
    if (params->list[i].group.empty()) params->list[i].group = "GROUP" + std::to_string(group_of[i]);
  }
  return true;
}

}  // namespace sixdof::c3d
