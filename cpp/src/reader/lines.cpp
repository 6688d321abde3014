#include "reader/lines.h"

#include <algorithm>
#include <cstring>
#include <string_view>

namespace sixdof::reader {

namespace {

// What a file that starts with these bytes is, as the end of "Line 1: this is ...", or nullptr.
const char* other_format(const char* b, const char* e) {
  const std::string_view s(b, static_cast<size_t>(e - b));
  const auto starts = [&](std::string_view magic, size_t at = 0) { return s.size() >= at + magic.size() && s.substr(at, magic.size()) == magic; };
  if (starts("\x89PNG")) return "a PNG image";
  if (starts("\xFF\xD8\xFF")) return "a JPEG image";
  if (starts("GIF87a") || starts("GIF89a")) return "a GIF image";
  if (starts("%PDF")) return "a PDF document";
  if (starts(std::string_view("PK\x03\x04", 4))) return "a ZIP archive (an Excel workbook, .xlsx, is one)";
  if (starts("\xD0\xCF\x11\xE0")) return "an Office document (an Excel .xls workbook, perhaps)";
  if (starts("\x1F\x8B")) return "a gzip-compressed file: decompress it first";
  if (starts(std::string_view("\x02\x50", 2))) return "a C3D file, which the C3D reader reads (sixdof/c3d.h), not the TSV reader";
  if (starts("MATLAB 5.0 MAT-file")) return "a MATLAB .mat file";
  if (starts("ftyp", 4)) return "a video (MP4 or MOV)";
  if (starts("\x1A\x45\xDF\xA3")) return "a video (WebM or MKV)";
  if (starts("RIFF")) return "a RIFF media file (WAV or AVI)";
  if (starts("<?xml") || starts("<!DOCTYPE") || starts("<!doctype") || starts("<html") || starts("<HTML")) {
    return "an XML or HTML document (a web page saved instead of the file it links to?)";
  }
  return nullptr;
}

}  // namespace

uint32_t field_of(const char* b, const char* at) { return 1 + static_cast<uint32_t>(std::count(b, at, '\t')); }

const char* other_separator(const char* b, const char* e) {
  const auto commas = std::count(b, e, ',');
  const auto semicolons = std::count(b, e, ';');
  if (semicolons > 0 && semicolons >= commas) return "semicolon";
  if (commas > 0) return "comma";
  return nullptr;
}

std::vector<std::string_view> split_tabs(const char* b, const char* e) {
  std::vector<std::string_view> fields;
  const char* p = b;
  for (;;) {
    const void* hit = std::memchr(p, '\t', static_cast<size_t>(e - p));
    const char* t = hit ? static_cast<const char*>(hit) : e;
    fields.emplace_back(p, static_cast<size_t>(t - p));
    if (!hit) break;
    p = t + 1;
  }
  return fields;
}

bool LineSplitter::too_long(uint64_t offset) {
  return diag_.fail(ErrorCode::kLineTooLong, line_ + 1, 0, offset,
                    "Line " + std::to_string(line_ + 1) + " is longer than " +
                        std::to_string(max_line_bytes_ >> 20) +
                        " MiB with no line end: this is not a QTM TSV export.");
}

// Line 1: UTF-16 is refused and a UTF-8 BOM dropped. Every line: a NUL byte is refused.
bool LineSplitter::check_line(const char** line_begin, const char* e, uint64_t* offset) {
  const char* b = *line_begin;
  if (line_ == 1) {
    const size_t n = static_cast<size_t>(e - b);
    const auto u = [&](size_t i) { return static_cast<unsigned char>(b[i]); };
    const bool bom16 = n >= 2 && ((u(0) == 0xFF && u(1) == 0xFE) || (u(0) == 0xFE && u(1) == 0xFF));
    // UTF-16 without a BOM: ASCII text with every other byte NUL.
    const bool ascii16 = n >= 4 && ((u(0) != 0 && u(1) == 0 && u(2) != 0 && u(3) == 0) ||
                                    (u(0) == 0 && u(1) != 0 && u(2) == 0 && u(3) != 0));
    if (bom16 || ascii16) {
      const uint64_t at = bom16 ? 0 : (u(0) == 0 ? 0 : 1);
      return diag_.fail(ErrorCode::kUtf16, 1, 0, *offset + at,
                        "Line 1: the file is UTF-16 text; QTM writes TSV exports as 8-bit text. "
                        "Re-save it as UTF-8 (or export it again from QTM) and open it again.");
    }
    if (const char* what = other_format(b, e)) {
      return diag_.fail(ErrorCode::kWrongFormat, 1, 0, *offset,
                        std::string("Line 1: this is ") + what +
                            ", not a QTM TSV export. In QTM, export the measurement as TSV (File > Export > To TSV) "
                            "and open that file.");
    }
    if (n >= 3 && u(0) == 0xEF && u(1) == 0xBB && u(2) == 0xBF) {
      b += 3;
      *offset += 3;
      *line_begin = b;
    }
  }
  if (const char* at = text::find_byte(b, e, '\0'); at != e) {
    const uint32_t column = field_of(b, at);
    return diag_.fail(ErrorCode::kBinary, line_, column, *offset + static_cast<uint64_t>(at - b),
                      where(line_, column) + "found a NUL byte: this is a binary file, not a QTM TSV text export.");
  }
  return true;
}

bool check_control_bytes(const char* b, const char* e, uint64_t line, uint64_t offset, Diagnostics& diag) {
  for (const char* p = b; p != e; ++p) {
    const unsigned char c = static_cast<unsigned char>(*p);
    if ((c < 0x20 && c != '\t') || c == 0x7F) {
      const uint32_t col = field_of(b, p);
      const uint64_t at = offset + static_cast<uint64_t>(p - b);
      if (c == '\r') {
        return diag.fail(ErrorCode::kBinary, line, col, at,
                         where(line, col) + "found a carriage return (CR) inside the line: the file "
                                            "mixes line endings, so it was changed after QTM wrote it.");
      }
      return diag.fail(ErrorCode::kBinary, line, col, at,
                       where(line, col) + "found the control byte 0x" + text::hex(c) +
                           ": this is a binary file, not a QTM TSV text export.");
    }
  }
  return true;
}

}  // namespace sixdof::reader
