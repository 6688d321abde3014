// The streaming QTM TSV reader. See sixdof/reader.h for the contract and
// ../shared/docs/qtm-tsv.md (in the project's docs) for the file shapes it reads.
//
// Structure: bytes -> lines (split_lines, carrying a partial line across chunks) -> the key
// block (on_key_line) -> a column layout (from the header, or inferred from the key block and
// the first row's width) -> data rows (on_data_line) written straight into per-column blocks
// (ColumnStore) -> at finish(), one contiguous array per channel.

#include "sixdof/reader.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <memory>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "numbers.h"
#include "text.h"

namespace sixdof {

const KeyValue* Metadata::find(std::string_view key) const {
  for (const KeyValue& kv : keys) {
    if (kv.key == key) return &kv;
  }
  return nullptr;
}

namespace {

using detail::parse_double;
using detail::parse_int64;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr int kBodyFields = 16;  // X Y Z, three angles, Residual, Rot[0..8]

// The arrays a data row is written into. Each slot (one field's value) lives in an array at an
// offset with a stride: 1 for a plain channel, 9 for the nine Rot[] slots of a body, which share
// one interleaved array. All arrays grow together by doubling their capacity (Array::try_reserve,
// realloc), so the arrays being filled are the capture's arrays: nothing is gathered at the end.
class ColumnStore {
 public:
  uint32_t add_array(uint32_t stride) {
    arrays_.emplace_back();
    strides_.push_back(stride);
    return static_cast<uint32_t>(arrays_.size() - 1);
  }
  uint32_t add_slot(uint32_t array, uint32_t offset) {
    slot_array_.push_back(array);
    slot_offset_.push_back(offset);
    slot_stride_.push_back(strides_[array]);
    row_.push_back(nullptr);
    row_stale_ = true;
    return static_cast<uint32_t>(row_.size() - 1);
  }
  size_t slots() const { return row_.size(); }
  size_t rows() const { return rows_; }

  // Pointers to this row's value of every slot, or nullptr when memory ran out.
  double* const* begin_row() {
    if (rows_ == capacity_) {
      // The first rows are few where the columns are many, so a row with a million fields
      // does not allocate pages for each: memory follows the bytes read.
      const size_t first = std::max<size_t>(1, 4096 / std::max<size_t>(1, row_.size()));
      const size_t next = capacity_ == 0 ? first : capacity_ * 2;
      for (size_t a = 0; a < arrays_.size(); ++a) {
        if (!arrays_[a].try_reserve(next * strides_[a])) return nullptr;
      }
      capacity_ = next;
      row_stale_ = true;
    }
    if (row_stale_ || rows_ != row_at_ + 1) {
      for (size_t s = 0; s < row_.size(); ++s) {
        const uint32_t a = slot_array_[s];
        row_[s] = arrays_[a].data() + rows_ * strides_[a] + slot_offset_[s];
      }
      row_stale_ = false;
    } else {
      // The arrays have not moved since the last row: each pointer steps by its stride.
      double** row = row_.data();
      const size_t* stride = slot_stride_.data();
      for (size_t s = 0, n = row_.size(); s < n; ++s) row[s] += stride[s];
    }
    row_at_ = rows_;
    return row_.data();
  }
  void end_row() { ++rows_; }

  // Capacity for rows rows in every array; false when memory runs out (nothing changes then).
  bool reserve(size_t rows) {
    if (rows <= capacity_) return true;
    for (size_t a = 0; a < arrays_.size(); ++a) {
      if (!arrays_[a].try_reserve(rows * strides_[a])) return false;
    }
    capacity_ = rows;
    row_stale_ = true;
    return true;
  }

  // The array, rows long, moved out; its spare capacity given back unless more rows follow.
  Array<double> take(uint32_t array, bool shrink) {
    Array<double> out;
    out.swap(arrays_[array]);
    out.set_size(rows_ * strides_[array]);
    if (shrink) out.shrink_to_fit();
    return out;
  }
  uint32_t array_of(uint32_t slot) const { return slot_array_[slot]; }

  // After every array was taken: empty again; with more_rows, with capacity for as many rows as
  // before (or, when memory runs out, none: begin_row then reports it).
  void restart(bool more_rows) {
    const size_t rows = capacity_;
    rows_ = 0;
    capacity_ = 0;
    if (more_rows) reserve(rows);
  }

 private:
  std::vector<Array<double>> arrays_;
  std::vector<uint32_t> strides_;
  std::vector<uint32_t> slot_array_, slot_offset_;
  std::vector<size_t> slot_stride_;
  std::vector<double*> row_;
  // row_ holds the pointers of row row_at_, unless arrays were added or moved since (a row
  // count that restarts at 0 rebuilds them too).
  bool row_stale_ = true;
  size_t row_at_ = 0;
  size_t rows_ = 0;
  size_t capacity_ = 0;
};

// What one tab-separated field of a data row holds.
enum class Role : uint8_t {
  kFrame,    // the Frame column
  kTime,     // the Time column
  kIgnore,   // a timecode column, a text column, an empty separator
  kBody,     // one of a body's 16 fields (slot, group)
  kMarker,   // a marker's X, Y or Z
  kType,     // a marker's Type word
  kChannel,  // a named numeric channel
};

struct ColumnSpec {
  Role role = Role::kIgnore;
  uint32_t slot = 0;   // index in the ColumnStore
  uint32_t group = 0;  // body or marker index
};

struct GroupSpec {
  std::string name;
  uint32_t first_slot = 0;
  uint32_t first_field = 0;  // 0-based field of its X
  std::array<std::string, 3> angle_names;
  bool has_type = false;
  uint32_t type_slot = 0;
};

// A field's state in the current row.
enum FieldState : uint8_t { kNumber = 0, kNull = 1, kToken = 2 };

bool is_key(std::string_view field) {
  if (field.empty() || field[0] < 'A' || field[0] > 'Z') return false;
  for (char c : field) {
    if (!((c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_')) return false;
  }
  return true;
}

// The words users pick as QTM's "null data string", and what other tools write for "missing".
bool is_null_word(std::string_view t) {
  static const char* const kWords[] = {"-", "--", "NULL", "null", "Null", "NaN", "nan", "NAN",
                                       "-nan", "-NaN", "N/A", "n/a", "NA", "na", "None", "none"};
  if (t.empty()) return true;
  for (const char* w : kWords) {
    if (t == w) return true;
  }
  return false;
}

std::string_view trim_spaces(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\r')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

bool ends_with(std::string_view s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}

// "<name> X" -> true and name; also " X" and "X" (no name).
bool split_axis(std::string_view field, char axis, std::string_view* name) {
  std::string_view t = field;
  while (!t.empty() && t.back() == ' ') t.remove_suffix(1);
  if (t.empty() || t.back() != axis) return false;
  t.remove_suffix(1);
  if (t.empty()) {
    *name = t;
    return true;
  }
  if (t.back() != ' ') return false;
  t.remove_suffix(1);
  while (!t.empty() && t.front() == ' ') t.remove_prefix(1);
  *name = t;
  return true;
}

bool split_suffix(std::string_view field, std::string_view word, std::string_view* name) {
  std::string_view t = trim_spaces(field);
  if (t == word) {
    *name = {};
    return true;
  }
  if (t.size() > word.size() && ends_with(t, word) && t[t.size() - word.size() - 1] == ' ') {
    *name = trim_spaces(t.substr(0, t.size() - word.size() - 1));
    return true;
  }
  return false;
}

Kind kind_from_data_included(std::string_view d) {
  std::string lower(d);
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (lower == "6d") return Kind::k6D;
  if (lower == "3d") return Kind::k3D;
  if (lower.find("skeleton") != std::string::npos) return Kind::kSkeleton;
  if (lower.find("analog") != std::string::npos) return Kind::kAnalog;
  if (lower.find("force") != std::string::npos) return Kind::kForce;
  if (lower.find("eye") != std::string::npos || lower.find("gaze") != std::string::npos) {
    return Kind::kEye;
  }
  if (lower.find("angle") != std::string::npos || lower.find("analysis") != std::string::npos) {
    return Kind::kAnalysis;
  }
  return Kind::kUnknown;
}

}  // namespace

struct Reader::Impl {
  explicit Impl(ReaderOptions o) : options(o) {}

  ReaderOptions options;
  Error error;
  bool finished = false;

  // Line splitting.
  enum class Endings : uint8_t { kUnknown, kLf, kCr };
  Endings endings = Endings::kUnknown;
  bool cr_pending = false;  // the last chunk ended in CR before the endings were known
  std::string carry;        // a line that started in an earlier chunk
  uint64_t carry_offset = 0;
  uint64_t offset = 0;      // bytes fed before the current chunk
  uint64_t line = 0;        // number of the line being read (1-based)
  bool saw_bytes = false;
  bool last_line_unterminated = false;

  // Key block.
  Capture capture;
  bool in_data = false;
  bool have_header = false;
  bool header_2010 = false;   // " X  Y  Z  Yaw ..." for one body: angle names only
  std::array<std::string, 3> header_2010_angles;
  uint64_t header_line = 0;
  bool warned_encoding = false;

  // Layout.
  bool layout_ready = false;
  std::vector<ColumnSpec> columns;          // per field
  std::vector<std::string> column_names;    // per field, for messages
  std::vector<GroupSpec> groups;            // bodies or markers
  std::vector<std::string> channel_names;   // per channel slot
  std::vector<uint32_t> channel_slots;
  int frame_field = -1, time_field = -1;
  uint32_t frame_slot = 0, time_slot = 0;
  size_t needed_fields = 0;                 // fields a full row has (trailing empties excluded)
  ColumnStore store;
  std::vector<ColumnSpec> columns_by_slot;  // the column of each slot
  std::vector<uint8_t> group_seen;          // scratch for finish_groups
  std::unordered_map<std::string, uint8_t> type_index;
  bool text_columns_checked = false;

  // Counts for warnings beyond max_warnings.
  size_t warnings_dropped = 0;
  uint64_t short_rows = 0, long_rows = 0, blank_lines = 0;

  // ---- errors and warnings ----

  bool fail(ErrorCode code, uint64_t at_line, uint32_t column, uint64_t at_offset,
            std::string message) {
    if (!error) {
      error.code = code;
      error.line = at_line;
      error.column = column;
      error.offset = at_offset;
      error.message = std::move(message);
    }
    return false;
  }

  void warn(WarningCode code, uint64_t at_line, std::string message) {
    if (capture.warnings.size() >= options.max_warnings) {
      ++warnings_dropped;
      return;
    }
    capture.warnings.push_back(Warning{code, at_line, std::move(message)});
  }

  std::string where(uint64_t at_line, uint32_t column) const {
    std::string s = "Line " + std::to_string(at_line);
    if (column) s += ", column " + std::to_string(column);
    return s + ": ";
  }

  std::string user_text(std::string_view raw) {
    if (text::is_utf8(raw)) return std::string(raw);
    if (!warned_encoding) {
      warned_encoding = true;
      warn(WarningCode::kEncoding, line,
           where(line, 0) + "text that is not UTF-8 was read as Latin-1.");
    }
    return text::latin1_to_utf8(raw);
  }

  // ---- line splitting ----

  bool feed(const char* data, size_t size) {
    if (error || finished) return false;
    const char* p = data;
    const char* end = data + size;
    if (size) saw_bytes = true;
    if (cr_pending && p != end) {
      cr_pending = false;
      if (*p == '\n') {
        endings = Endings::kLf;
        ++p;
      } else {
        endings = Endings::kCr;
      }
    }
    while (p != end) {
      const char* eol = find_eol(p, end);
      if (eol == end) {
        // No line end in the rest of this chunk: carry it.
        if (carry.empty()) carry_offset = offset + static_cast<uint64_t>(p - data);
        if (carry.size() + static_cast<size_t>(end - p) > options.max_line_bytes) {
          return too_long(carry_offset);
        }
        carry.append(p, end);
        break;
      }
      const char* next = eol + 1;
      if (endings == Endings::kUnknown) {
        if (*eol == '\n') {
          endings = Endings::kLf;
        } else if (next == end) {
          cr_pending = true;
        } else if (*next == '\n') {
          endings = Endings::kLf;
          ++next;
        } else {
          endings = Endings::kCr;
        }
      }
      // In LF mode a line ends at LF, and one CR before it (CRLF) is not part of the line. That
      // CR may be the last byte of the carried part.
      const char* line_end = eol;
      const bool crlf = endings == Endings::kLf && *eol == '\n';
      if (crlf && line_end != p && line_end[-1] == '\r') --line_end;
      bool ok;
      if (carry.empty()) {
        if (static_cast<size_t>(line_end - p) > options.max_line_bytes) {
          return too_long(offset + static_cast<uint64_t>(p - data));
        }
        ok = on_line(p, line_end, offset + static_cast<uint64_t>(p - data));
      } else {
        if (carry.size() + static_cast<size_t>(line_end - p) > options.max_line_bytes) {
          return too_long(carry_offset);
        }
        const bool stripped = line_end != eol;
        carry.append(p, line_end);
        if (crlf && !stripped && eol == p && carry.back() == '\r') carry.pop_back();
        ok = on_line(carry.data(), carry.data() + carry.size(), carry_offset);
        carry.clear();
      }
      if (!ok) return false;
      p = next;
    }
    offset += size;
    return true;
  }

  const char* find_eol(const char* p, const char* end) const {
    if (endings == Endings::kLf) return text::find_byte(p, end, '\n');
    if (endings == Endings::kCr) return text::find_byte(p, end, '\r');
    for (; p != end; ++p) {
      if (*p == '\n' || *p == '\r') return p;
    }
    return end;
  }

  bool too_long(uint64_t at_offset) {
    return fail(ErrorCode::kLineTooLong, line + 1, 0, at_offset,
                "Line " + std::to_string(line + 1) + " is longer than " +
                    std::to_string(options.max_line_bytes >> 20) +
                    " MiB with no line end: this is not a QTM TSV export.");
  }

  bool finish() {
    if (finished) return !error;
    finished = true;
    if (error) return false;
    if (!carry.empty()) {
      last_line_unterminated = true;
      std::string last;
      last.swap(carry);
      if (!on_line(last.data(), last.data() + last.size(), carry_offset)) return false;
    }
    if (!saw_bytes) {
      return fail(ErrorCode::kEmptyFile, 0, 0, 0, "The file is empty.");
    }
    if (!in_data && !layout_ready) {
      if (capture.metadata.keys.empty() && capture.events.empty() && !have_header) {
        return fail(ErrorCode::kEmptyFile, 0, 0, 0, "The file holds only blank lines.");
      }
      return no_data();
    }
    if (total_rows() == 0) return no_data();
    build_capture();
    return true;
  }

  bool no_data() {
    return fail(ErrorCode::kNoData, line, 0, offset,
                where(line, 0) + "the file ends after its header: it has no data rows.");
  }

  // ---- lines ----

  bool on_line(const char* b, const char* e, uint64_t at_offset) {
    ++line;
    if (line == 1) {
      if (!check_first_line(b, e, at_offset)) return false;
      if (e - b >= 3 && static_cast<unsigned char>(b[0]) == 0xEF &&
          static_cast<unsigned char>(b[1]) == 0xBB && static_cast<unsigned char>(b[2]) == 0xBF) {
        b += 3;
        at_offset += 3;
      }
    }
    if (const char* at = text::find_byte(b, e, '\0'); at != e) {
      return fail(ErrorCode::kBinary, line, field_of(b, at), at_offset + static_cast<uint64_t>(at - b),
                  where(line, field_of(b, at)) +
                      "found a NUL byte: this is a binary file, not a QTM TSV text export.");
    }
    if (in_data) return on_data_line(b, e, at_offset);
    return on_header_line(b, e, at_offset);
  }

  static uint32_t field_of(const char* b, const char* at) {
    return 1 + static_cast<uint32_t>(std::count(b, at, '\t'));
  }

  bool check_first_line(const char* b, const char* e, uint64_t at_offset) {
    const size_t n = static_cast<size_t>(e - b);
    const auto u = [&](size_t i) { return static_cast<unsigned char>(b[i]); };
    const bool bom16 = n >= 2 && ((u(0) == 0xFF && u(1) == 0xFE) || (u(0) == 0xFE && u(1) == 0xFF));
    // UTF-16 without a BOM: ASCII text with every other byte NUL.
    const bool ascii16 = n >= 4 && ((u(0) != 0 && u(1) == 0 && u(2) != 0 && u(3) == 0) ||
                                    (u(0) == 0 && u(1) != 0 && u(2) == 0 && u(3) != 0));
    if (bom16 || ascii16) {
      const uint64_t at = bom16 ? 0 : (u(0) == 0 ? 0 : 1);
      return fail(ErrorCode::kUtf16, 1, 0, at_offset + at,
                  "Line 1: the file is UTF-16 text; QTM writes TSV exports as 8-bit text. "
                  "Re-save it as UTF-8 (or export it again from QTM) and open it again.");
    }
    return true;
  }

  static bool is_blank(const char* b, const char* e) {
    for (const char* p = b; p != e; ++p) {
      if (*p != '\t' && *p != ' ') return false;
    }
    return true;
  }

  static std::vector<std::string_view> split_tabs(const char* b, const char* e) {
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

  bool check_control_bytes(const char* b, const char* e, uint64_t at_offset) {
    for (const char* p = b; p != e; ++p) {
      const unsigned char c = static_cast<unsigned char>(*p);
      if ((c < 0x20 && c != '\t') || c == 0x7F) {
        const uint32_t col = field_of(b, p);
        if (c == '\r') {
          return fail(ErrorCode::kBinary, line, col, at_offset + static_cast<uint64_t>(p - b),
                      where(line, col) + "found a carriage return (CR) inside the line: the file "
                                         "mixes line endings, so it was changed after QTM wrote it.");
        }
        return fail(ErrorCode::kBinary, line, col, at_offset + static_cast<uint64_t>(p - b),
                    where(line, col) + "found the control byte 0x" + text::hex(c) +
                        ": this is a binary file, not a QTM TSV text export.");
      }
    }
    return true;
  }

  // The key block, the column header, or (with no header) the first data row.
  bool on_header_line(const char* b, const char* e, uint64_t at_offset) {
    if (is_blank(b, e)) return true;
    if (!check_control_bytes(b, e, at_offset)) return false;
    std::vector<std::string_view> fields = split_tabs(b, e);
    if (fields.size() > options.max_columns) return too_many_columns(fields.size(), at_offset);
    const std::string_view first = fields[0];
    const bool sample_header = first == "SAMPLE" && fields.size() > 1 && fields[1] == "TIME";
    if (!have_header && is_key(first) && !sample_header) return on_key_line(fields);
    double ignored;
    if (parse_double(first.data(), first.data() + first.size(), &ignored) ||
        (have_header && first.empty())) {
      // A data row: the layout comes from the header, or from the key block and this row.
      in_data = true;
      if (!layout_ready && !infer_layout(fields, at_offset)) return false;
      return on_data_line(b, e, at_offset);
    }
    if (have_header) {
      const uint32_t col = 1;
      return fail(ErrorCode::kBadNumber, line, col, at_offset,
                  where(line, col) + "expected a data row after the column header on line " +
                      std::to_string(header_line) + ", found '" + text::quote(first) + "'.");
    }
    have_header = true;
    header_line = line;
    return on_column_header(fields, at_offset);
  }

  bool too_many_columns(size_t n, uint64_t at_offset) {
    const uint32_t column = static_cast<uint32_t>(options.max_columns + 1);
    return fail(ErrorCode::kTooManyColumns, line, column, at_offset,
                where(line, column) + "found " + std::to_string(n) + " columns; at most " +
                    std::to_string(options.max_columns) + " are supported.");
  }

  bool on_key_line(const std::vector<std::string_view>& fields) {
    KeyValue kv;
    kv.key = std::string(fields[0]);
    kv.line = line;
    size_t n = fields.size();
    while (n > 1 && fields[n - 1].empty()) --n;
    for (size_t i = 1; i < n; ++i) kv.values.push_back(user_text(fields[i]));
    if (kv.key == "EVENT") {
      Event ev;
      ev.name = kv.values.size() > 0 ? kv.values[0] : std::string();
      bool ok = kv.values.size() >= 3;
      if (ok) {
        const std::string& f = kv.values[1];
        const std::string& t = kv.values[2];
        ok = parse_int64(f.data(), f.data() + f.size(), &ev.frame) &&
             parse_double(t.data(), t.data() + t.size(), &ev.time);
      }
      if (!ok) {
        warn(WarningCode::kBadKeyValue, line,
             where(line, 0) + "an EVENT line needs a name, a frame and a time; it was kept as text.");
        capture.metadata.keys.push_back(std::move(kv));
      } else {
        capture.events.push_back(std::move(ev));
      }
      return true;
    }
    type_key(kv);
    capture.metadata.keys.push_back(std::move(kv));
    return true;
  }

  void type_key(const KeyValue& kv) {
    Metadata& m = capture.metadata;
    const std::string& k = kv.key;
    const std::string first = kv.values.empty() ? std::string() : kv.values[0];
    auto as_int = [&](int64_t* out) {
      int64_t v;
      if (parse_int64(first.data(), first.data() + first.size(), &v)) {
        *out = v;
        if (v < 0) {
          warn(WarningCode::kBadKeyValue, kv.line,
               where(kv.line, 2) + k + " is " + first + ", which is negative; it was ignored.");
          *out = -1;
        }
      } else {
        warn(WarningCode::kBadKeyValue, kv.line,
             where(kv.line, 2) + "expected a whole number for " + k + ", found '" +
                 text::quote(first) + "'; it was kept as text.");
      }
    };
    auto as_double = [&](double* out) {
      double v;
      if (parse_double(first.data(), first.data() + first.size(), &v) && v >= 0 && std::isfinite(v)) {
        *out = v;
      } else {
        warn(WarningCode::kBadKeyValue, kv.line,
             where(kv.line, 2) + "expected a frequency in Hz for " + k + ", found '" +
                 text::quote(first) + "'; it was kept as text.");
      }
    };
    if (k == "FILE_VERSION") m.file_version = first;
    else if (k == "NO_OF_FRAMES") as_int(&m.frames);
    else if (k == "NO_OF_CAMERAS") as_int(&m.cameras);
    else if (k == "NO_OF_BODIES") as_int(&m.bodies);
    else if (k == "NO_OF_MARKERS") as_int(&m.markers);
    else if (k == "NO_OF_ANALOG") as_int(&m.analog);
    else if (k == "FREQUENCY") as_double(&m.frequency);
    else if (k == "ANALOG_FREQUENCY") as_double(&m.analog_frequency);
    else if (k == "DESCRIPTION") m.description = join(kv.values);
    else if (k == "TIME_STAMP") {
      m.time_stamp.date_time = first;
      if (kv.values.size() > 1) {
        const std::string& s = kv.values[1];
        double v;
        if (parse_double(s.data(), s.data() + s.size(), &v)) m.time_stamp.seconds_since_boot = v;
      }
    } else if (k == "DATA_INCLUDED") m.data_included = first;
    else if (k == "BODY_NAMES") m.body_names = kv.values;
    else if (k == "BODY_FILTERS") m.body_filters = kv.values;
    else if (k == "MARKER_NAMES") m.marker_names = kv.values;
    else if (k == "TRAJECTORY_TYPES") m.trajectory_types = kv.values;
    else if (k == "TRANSLATION_ORIGIN") m.translation_origin = kv.values;
    else if (k == "ROTATION_ORIGIN") m.rotation_origin = kv.values;
    else if (!text::is_known_key(k)) {
      warn(WarningCode::kUnknownKey, kv.line,
           where(kv.line, 1) + "unknown key '" + text::quote(k) + "' was kept as text.");
    }
  }

  static std::string join(const std::vector<std::string>& values) {
    std::string s;
    for (size_t i = 0; i < values.size(); ++i) {
      if (i) s += '\t';
      s += values[i];
    }
    return s;
  }

  Kind decide_kind(const std::vector<std::string_view>* header) const {
    const Metadata& m = capture.metadata;
    Kind k = kind_from_data_included(m.data_included);
    if (k != Kind::kUnknown) return k;
    if (m.bodies >= 0 || !m.body_names.empty()) return Kind::k6D;
    if (m.markers >= 0 || !m.marker_names.empty()) return Kind::k3D;
    if (m.find("SOLVER") || m.find("REFERENCE") || m.find("SCALE")) return Kind::kSkeleton;
    if (m.find("GAZE_VECTOR_NAME") || m.find("EYE_TRACKER_NAMES") || m.find("GAZE_VECTOR_NAMES")) {
      return Kind::kEye;
    }
    if (m.find("NO_OF_DATA_TYPES") || m.find("DATA_TYPES")) return Kind::kAnalysis;
    if (m.find("FORCE_PLATE_TYPE") || m.find("FORCE_PLATE_MODEL") || m.find("FORCE_PLATE_NAME")) {
      return Kind::kForce;
    }
    if (m.find("CHANNEL_NAMES") || m.find("NO_OF_SAMPLES") || m.find("NO_OF_CHANNELS")) {
      return Kind::kAnalog;
    }
    if (header) {
      bool rot = false, axis = false;
      for (std::string_view f : *header) {
        if (trim_spaces(f) == "Rot[0]") rot = true;
        std::string_view name;
        if (split_axis(f, 'X', &name)) axis = true;
      }
      if (rot) return Kind::k6D;
      if (axis) return Kind::k3D;
    }
    return Kind::kUnknown;
  }

  // ---- layout ----

  // A slot with an array of its own.
  uint32_t add_slot() { return store.add_slot(store.add_array(1), 0); }

  void set_field(size_t field, Role role, uint32_t slot, uint32_t group, std::string name) {
    if (columns.size() <= field) {
      columns.resize(field + 1);
      column_names.resize(field + 1);
    }
    columns[field] = ColumnSpec{role, slot, group};
    column_names[field] = std::move(name);
  }

  void add_frame_time(size_t field, bool frame) {
    if (frame) {
      frame_field = static_cast<int>(field);
      frame_slot = add_slot();
      set_field(field, Role::kFrame, frame_slot, 0, "Frame");
    } else {
      time_field = static_cast<int>(field);
      time_slot = add_slot();
      set_field(field, Role::kTime, time_slot, 0, "Time");
    }
  }

  void add_body(size_t field, std::string name, const std::array<std::string, 3>& angles) {
    GroupSpec g;
    g.name = std::move(name);
    g.angle_names = angles;
    g.first_field = static_cast<uint32_t>(field);
    g.first_slot = static_cast<uint32_t>(store.slots());
    for (int i = 0; i < 7; ++i) add_slot();
    const uint32_t rotation = store.add_array(9);
    for (uint32_t k = 0; k < 9; ++k) store.add_slot(rotation, k);
    static const char* const kFieldNames[kBodyFields] = {
        "X", "Y", "Z", nullptr, nullptr, nullptr, "Residual", "Rot[0]", "Rot[1]",
        "Rot[2]", "Rot[3]", "Rot[4]", "Rot[5]", "Rot[6]", "Rot[7]", "Rot[8]"};
    const uint32_t index = static_cast<uint32_t>(groups.size());
    for (int i = 0; i < kBodyFields; ++i) {
      const std::string part = kFieldNames[i] ? kFieldNames[i] : g.angle_names[i - 3];
      set_field(field + i, Role::kBody, g.first_slot + i, index, label(g.name, part));
    }
    groups.push_back(std::move(g));
  }

  void add_marker(size_t field, std::string name, bool with_type) {
    GroupSpec g;
    g.name = std::move(name);
    g.first_field = static_cast<uint32_t>(field);
    g.first_slot = static_cast<uint32_t>(store.slots());
    for (int i = 0; i < 3; ++i) add_slot();
    const uint32_t index = static_cast<uint32_t>(groups.size());
    static const char* const kAxes[3] = {"X", "Y", "Z"};
    for (int i = 0; i < 3; ++i) {
      set_field(field + i, Role::kMarker, g.first_slot + i, index, label(g.name, kAxes[i]));
    }
    if (with_type) {
      g.has_type = true;
      g.type_slot = add_slot();
      set_field(field + 3, Role::kType, g.type_slot, index, label(g.name, "Type"));
    }
    groups.push_back(std::move(g));
  }

  static std::string label(const std::string& name, const std::string& part) {
    return name.empty() ? part : name + " " + part;
  }

  std::string name_from_list(const std::vector<std::string>& names, size_t i, const char* what) {
    if (i < names.size()) return names[i];
    return std::string(what) + " " + std::to_string(i + 1);
  }

  bool header_error(uint32_t field, uint64_t at_offset, std::string sentence) {
    return fail(ErrorCode::kBadHeader, header_line, field + 1, at_offset,
                where(header_line, field + 1) + sentence);
  }

  // The name of item `index` as the key block gives it (BODY_NAMES, MARKER_NAMES), else the
  // header's; a header that names it differently gets a warning.
  std::string key_block_name(std::string from_header, const std::vector<std::string>& names, size_t index,
                             size_t field, const char* what, const char* key) {
    if (index >= names.size() || names[index] == from_header) return from_header;
    if (!from_header.empty()) {
      warn(WarningCode::kNameMismatch, header_line,
           where(header_line, static_cast<uint32_t>(field + 1)) + "the header names " + what + " " +
               std::to_string(index + 1) + " '" + from_header + "', " + key + " says '" + names[index] +
               "'; the " + key + " name is used.");
    }
    return names[index];
  }

  bool on_column_header(const std::vector<std::string_view>& fields, uint64_t at_offset) {
    Kind kind = decide_kind(&fields);
    capture.kind = kind;
    // 2010 6D: one body's field names with a leading space and nothing else. The layout is
    // inferred from the first row; the header gives the angle names.
    if (kind == Kind::k6D && fields.size() >= kBodyFields && trim_spaces(fields[0]) == "X" &&
        fields[0] != "X") {
      header_2010 = true;
      for (int i = 0; i < 3; ++i) header_2010_angles[i] = user_text(trim_spaces(fields[3 + i]));
      return true;
    }
    size_t f = 0;
    auto lead = [&](size_t i) {
      const std::string_view t = trim_spaces(fields[i]);
      std::string_view ignored;
      if ((t == "Frame" || t == "SAMPLE" || t == "Sample") && frame_field < 0 && time_field < 0) {
        add_frame_time(i, true);
        return true;
      }
      if ((t == "Time" || t == "TIME") && time_field < 0) {
        add_frame_time(i, false);
        return true;
      }
      if (kind == Kind::k6D || kind == Kind::k3D) {
        if (split_axis(fields[i], 'X', &ignored)) return false;
        // A timecode (SMPTE, IRIG, camera time) or other leading column.
        set_field(i, Role::kIgnore, 0, 0, std::string(t));
        return true;
      }
      return false;
    };
    while (f < fields.size() && lead(f)) ++f;

    if (kind == Kind::k6D) {
      const auto& names = capture.metadata.body_names;
      while (f < fields.size()) {
        if (trim_spaces(fields[f]).empty()) {
          ++f;
          continue;
        }
        std::string_view name;
        if (!split_axis(fields[f], 'X', &name)) {
          return header_error(static_cast<uint32_t>(f), at_offset,
                              "expected the X column of a body (\"<name> X\"), found '" +
                                  text::quote(fields[f]) + "'.");
        }
        if (f + kBodyFields > fields.size()) {
          return header_error(static_cast<uint32_t>(f), at_offset,
                              "the body '" + text::quote(name) + "' has " +
                                  std::to_string(fields.size() - f) + " of its 16 columns.");
        }
        static const char* const kExpect[kBodyFields] = {
            nullptr, "Y", "Z", nullptr, nullptr, nullptr, "Residual", "Rot[0]", "Rot[1]",
            "Rot[2]", "Rot[3]", "Rot[4]", "Rot[5]", "Rot[6]", "Rot[7]", "Rot[8]"};
        for (int i = 1; i < kBodyFields; ++i) {
          if (!kExpect[i]) continue;
          const std::string_view got = trim_spaces(fields[f + i]);
          std::string_view ignored;
          if (got != kExpect[i] && !split_suffix(got, kExpect[i], &ignored)) {
            return header_error(static_cast<uint32_t>(f + i), at_offset,
                                "expected '" + std::string(kExpect[i]) + "' for the body '" +
                                    text::quote(name) + "', found '" + text::quote(got) + "'.");
          }
        }
        std::array<std::string, 3> angles;
        for (int i = 0; i < 3; ++i) angles[i] = user_text(trim_spaces(fields[f + 3 + i]));
        const size_t index = groups.size();
        std::string body = key_block_name(user_text(name), names, index, f, "body", "BODY_NAMES");
        if (body.empty()) body = name_from_list(names, index, "Body");
        add_body(f, body, angles);
        f += kBodyFields;
      }
    } else if (kind == Kind::k3D) {
      const auto& names = capture.metadata.marker_names;
      while (f < fields.size()) {
        if (fields[f].empty()) {
          ++f;
          continue;
        }
        std::string_view name, ny, nz, nt;
        if (!split_axis(fields[f], 'X', &name)) {
          return header_error(static_cast<uint32_t>(f), at_offset,
                              "expected the X column of a marker (\"<name> X\"), found '" +
                                  text::quote(fields[f]) + "'.");
        }
        if (f + 3 > fields.size() || !split_axis(fields[f + 1], 'Y', &ny) ||
            !split_axis(fields[f + 2], 'Z', &nz)) {
          const uint32_t bad = static_cast<uint32_t>(std::min(f + 1, fields.size() - 1));
          return header_error(bad, at_offset,
                              "expected the Y and Z columns of the marker '" +
                                  text::quote(name) + "' after its X column.");
        }
        const bool with_type = f + 3 < fields.size() && split_suffix(fields[f + 3], "Type", &nt) &&
                               nt == name;
        const size_t index = groups.size();
        std::string marker = key_block_name(user_text(name), names, index, f, "marker", "MARKER_NAMES");
        add_marker(f, marker, with_type);
        f += with_type ? 4 : 3;
      }
    } else {
      // Other kinds: every named column is a channel. Text columns are found on the first row.
      // Skeletons name a segment in a column of its own, then its components: "<segment> QX".
      std::string segment;
      for (; f < fields.size(); ++f) {
        const std::string_view t = trim_spaces(fields[f]);
        if (t.empty()) continue;
        if (kind == Kind::kSkeleton) {
          static const char* const kParts[] = {"X", "Y", "Z", "QX", "QY", "QZ", "QW",
                                               "Roll", "Pitch", "Yaw", "Residual"};
          bool part = false;
          for (const char* k : kParts) part = part || t == k;
          if (!part) {
            segment = user_text(t);
            set_field(f, Role::kIgnore, 0, 0, segment);
            continue;
          }
          add_channel(f, segment.empty() ? user_text(t) : segment + " " + user_text(t));
          continue;
        }
        add_channel(f, user_text(t));
      }
    }
    finish_layout();
    return true;
  }

  void add_channel(size_t field, std::string name) {
    const uint32_t slot = add_slot();
    set_field(field, Role::kChannel, slot, static_cast<uint32_t>(channel_slots.size()), name);
    channel_slots.push_back(slot);
    channel_names.push_back(std::move(name));
  }

  void finish_layout() {
    needed_fields = 0;
    for (size_t i = 0; i < columns.size(); ++i) {
      if (columns[i].role != Role::kIgnore || !column_names[i].empty()) needed_fields = i + 1;
    }
    columns_by_slot.assign(store.slots(), ColumnSpec{});
    for (const ColumnSpec& c : columns) {
      if (c.role != Role::kIgnore) columns_by_slot[c.slot] = c;
    }
    group_seen.assign(groups.size() + 1, 0);
    layout_ready = true;
  }

  // No column header (or the 2010 one-body header): the layout comes from the key block and
  // the width of the first row.
  bool infer_layout(const std::vector<std::string_view>& row, uint64_t at_offset) {
    if (!header_2010 && !have_header) capture.kind = decide_kind(nullptr);
    const Kind kind = capture.kind;
    size_t width = row.size();
    const size_t full_width = width;
    while (width > 0 && row[width - 1].empty()) --width;
    const Metadata& m = capture.metadata;
    // Leading Frame (and Time) columns are only considered where the first field is a frame number.
    int64_t frame_number = 0;
    const bool first_is_frame =
        !row.empty() && parse_int64(row[0].data(), row[0].data() + row[0].size(), &frame_number);
    if (kind == Kind::k6D || kind == Kind::k3D) {
      const bool six = kind == Kind::k6D;
      const auto& names = six ? m.body_names : m.marker_names;
      const int64_t claimed = six ? m.bodies : m.markers;
      const size_t n = claimed >= 0 ? static_cast<size_t>(claimed) : names.size();
      if (n > options.max_columns) return too_many_columns(n, at_offset);
      // Candidate layouts: leading Frame/Time columns, separators between bodies, Type words.
      struct Candidate {
        size_t lead;
        size_t per;
        size_t sep;
      };
      std::vector<Candidate> candidates;
      for (size_t lead : {2, 0, 1, 3}) {
        if (six) {
          for (size_t sep : {1, 0}) candidates.push_back({lead, kBodyFields, sep});
        } else {
          for (size_t per : {3, 4}) candidates.push_back({lead, per, 0});
        }
      }
      // Exact width first (trailing empty fields dropped), then the width with them (a last
      // body with empty fields), then anything in between. Leading columns must be frames.
      const Candidate* chosen = nullptr;
      for (int pass = 0; pass < 3 && !chosen; ++pass) {
        for (const Candidate& c : candidates) {
          if (c.lead >= 1 && !first_is_frame) continue;
          const size_t w = c.lead + n * c.per + (n ? (n - 1) * c.sep : 0);
          const bool fits = pass == 0   ? w == width
                            : pass == 1 ? w == full_width
                                        : w > width && w <= full_width;
          if (n > 0 && fits) {
            chosen = &c;
            break;
          }
        }
      }
      if (!chosen) {
        return fail(ErrorCode::kBadHeader, line, 0, at_offset,
                    where(line, 0) + "the file has no column header and its first row has " +
                        std::to_string(width) + " fields, which fits no layout for " +
                        std::to_string(n) + (six ? " bodies" : " markers") +
                        " (from the key block).");
      }
      size_t f = 0;
      if (chosen->lead >= 1) add_frame_time(f++, true);
      if (chosen->lead >= 2) add_frame_time(f++, false);
      if (chosen->lead >= 3) set_field(f++, Role::kIgnore, 0, 0, "Timecode");
      std::array<std::string, 3> angles = {"Roll", "Pitch", "Yaw"};
      if (header_2010) angles = header_2010_angles;
      for (size_t i = 0; i < n; ++i) {
        if (six) {
          add_body(f, name_from_list(names, i, "Body"), angles);
          f += kBodyFields;
          if (i + 1 < n) f += chosen->sep;
        } else {
          std::string name = i < names.size() ? names[i] : "Marker " + std::to_string(i + 1);
          add_marker(f, name, chosen->per == 4);
          f += chosen->per;
        }
      }
    } else {
      // Channel names from the key block where it has them (DATA_TYPES, CHANNEL_NAMES), after
      // as many leading Frame and Time columns as the width leaves; else numbered channels.
      const std::vector<std::string>* names = nullptr;
      for (const char* key : {"DATA_TYPES", "CHANNEL_NAMES", "SEGMENT_NAMES"}) {
        if (const KeyValue* kv = m.find(key)) {
          names = &kv->values;
          break;
        }
      }
      size_t f = 0;
      if (names && !names->empty() && width >= names->size() && width - names->size() <= 2 &&
          (width == names->size() || first_is_frame)) {
        const size_t lead = width - names->size();
        if (lead >= 1) add_frame_time(f++, true);
        if (lead >= 2) add_frame_time(f++, false);
        for (const std::string& name : *names) add_channel(f++, name);
      } else {
        for (; f < width; ++f) add_channel(f, "Column " + std::to_string(f + 1));
      }
    }
    finish_layout();
    return true;
  }

  // ---- data rows ----

  bool number_error(uint32_t field, const char* b, const char* tb, const char* te,
                    uint64_t at_offset) {
    const std::string_view token(tb, static_cast<size_t>(te - tb));
    std::string message = where(line, field + 1) + "expected a number for '" +
                          (field < column_names.size() ? column_names[field] : std::string("?")) +
                          "', found '" + text::quote(token) + "'";
    if (text::looks_like_decimal_comma(token)) {
      message += "; QTM writes '.' as the decimal separator, so the file was probably re-saved "
                 "with a decimal comma";
    }
    message += ".";
    return fail(ErrorCode::kBadNumber, line, field + 1, at_offset + static_cast<uint64_t>(tb - b),
                std::move(message));
  }

  // A data row. The hot path: every field is read in one pass (digits straight into the
  // mantissa, stopping at the tab), values go straight into the column blocks, and only fields
  // that are not plain numbers are remembered (anomalies) for the per-body decisions after.
  //
  // *e is always readable and never a digit, '.' or tab: it is the line's CR or LF inside the
  // chunk, or the NUL after the carried line. The digit loops rely on it as a sentinel.
  bool on_data_line(const char* b, const char* e, uint64_t at_offset) {
    if (b == e || is_blank(b, e)) {
      if (e - b == 0 || needed_fields > static_cast<size_t>(std::count(b, e, '\t')) + 1) {
        if (blank_lines++ == 0) blank_line_at = line;
        return true;
      }
    }
    if (total_rows() == 0) first_row_offset = at_offset;
    if (total_rows() == kRowsForEstimate && options.size_hint > at_offset) {
      // Rows to come, from the bytes per row so far, with 3% to spare; if it falls short, the
      // columns grow by doubling from there.
      const double rows = estimate_rows(options.size_hint, kRowsForEstimate, at_offset);
      store.reserve(static_cast<size_t>(rows * 1.03) + 16);  // a failure here is not an error yet
    }
    double* const* out = store.begin_row();
    if (!out) {
      return fail(ErrorCode::kOutOfMemory, line, 0, at_offset,
                  where(line, 0) + "the capture does not fit in the memory available after " +
                      std::to_string(store.rows()) + " rows.");
    }
    const ColumnSpec* spec = columns.data();
    const size_t ncols = columns.size();
    if (number_run.size() != ncols) find_number_runs();
    const char* p = b;
    size_t field = 0;
    for (;; ++field) {
      if (field < ncols && number_run[field]) {
        // A run of number fields, in consecutive slots: the fast path while it applies. It stops
        // at a field it does not take, which the code below then reads.
#ifdef SIXDOF_SSE2_FIELDS
        // While its reads, p[-8] .. p[16], stay inside the line and *e.
        if (p - b >= 8 && e - p >= 16) {
          field += detail::parse_fields_sse2(&p, e - 16, out + spec[field].slot, number_run[field]);
        }
#endif
      }
      const char* fs = p;
      if (field < ncols) {
        const ColumnSpec& c = spec[field];
        if (c.role >= Role::kBody && c.role != Role::kType) {
          // Numbers: the fast paths for the short decimals QTM writes.
          const char* q = p;
          const bool negative = *q == '-';
          q += negative;
          uint64_t w = 0;
          const char* digits = q;
          for (uint64_t d; (d = static_cast<unsigned char>(*q) - uint64_t{'0'}) < 10; ++q) w = w * 10 + d;
          size_t count = static_cast<size_t>(q - digits), fraction = 0;
          if (*q == '.') {
            const char* f0 = ++q;
            for (uint64_t d; (d = static_cast<unsigned char>(*q) - uint64_t{'0'}) < 10; ++q) w = w * 10 + d;
            fraction = static_cast<size_t>(q - f0);
            count += fraction;
          }
          if ((q == e || *q == '\t') && count - 1 < 19 && w <= (uint64_t{1} << 53)) {
            const double v = static_cast<double>(w) / detail::kPow10[fraction];
            *out[c.slot] = negative ? -v : v;
            p = q;
          } else {
            p = field_end(q, e);
            slow_field(c, field, fs, p, out);
          }
        } else {
          p = field_end(p, e);
          if (c.role == Role::kType) {
            *out[c.slot] = type_code(std::string_view(fs, static_cast<size_t>(p - fs)));
          } else if (c.role != Role::kIgnore) {  // Frame, Time
            double v;
            if (fs == p || !parse_double(fs, p, &v)) {
              if (fs != p && !is_null_word(std::string_view(fs, static_cast<size_t>(p - fs)))) {
                return number_error(static_cast<uint32_t>(field), b, fs, p, at_offset);
              }
              v = kNaN;
            }
            *out[c.slot] = v;
          }
        }
      } else {
        p = field_end(p, e);
        if (fs != p) {
          if (long_rows++ == 0) {
            warn(WarningCode::kLongRow, line,
                 where(line, static_cast<uint32_t>(field + 1)) + "the row has more fields than the " +
                     std::to_string(needed_fields) +
                     " the header names; the extra fields were ignored.");
          }
          break;
        }
        if (field > options.max_columns) return too_many_columns(field, at_offset);
      }
      if (p == e) break;
      ++p;  // the tab
    }
    const size_t got = field + 1;
    if (got < needed_fields) {
      for (size_t f = got; f < ncols; ++f) {
        const ColumnSpec& c = spec[f];
        if (c.role == Role::kIgnore) continue;
        *out[c.slot] = kNaN;
        if (c.role != Role::kFrame && c.role != Role::kTime) mark(c.slot, kNull, 0, nullptr, nullptr);
      }
      if (last_line_unterminated) {
        warn(WarningCode::kTruncatedRow, line,
             where(line, 0) + "the file ends inside this row (" + std::to_string(got) + " of " +
                 std::to_string(needed_fields) + " fields); the missing values are empty.");
      } else if (short_rows++ == 0) {
        warn(WarningCode::kShortRow, line,
             where(line, 0) + "the row has " + std::to_string(got) + " of the " +
                 std::to_string(needed_fields) +
                 " fields the header names; the missing values are empty.");
      }
    }
    if (!text_columns_checked) drop_text_columns();
    if (!finish_groups(out, b, at_offset)) return false;
    store.end_row();
    return true;
  }

  // number_run[f]: how many fields from f on are numbers (a Frame, Time, body, marker or
  // channel value) whose slots follow each other. Rebuilt when the columns change.
  std::vector<uint32_t> number_run;
  void find_number_runs() {
    const size_t n = columns.size();
    number_run.assign(n, 0);
    for (size_t f = n; f-- > 0;) {
      const ColumnSpec& c = columns[f];
      if (c.role == Role::kIgnore || c.role == Role::kType) continue;
      const bool next = f + 1 < n && number_run[f + 1] && columns[f + 1].slot == c.slot + 1;
      number_run[f] = next ? number_run[f + 1] + 1 : 1;
    }
  }

  static const char* field_end(const char* p, const char* e) {
    if (p != e && *p == '\t') return p;  // an empty field: the separator between bodies
    const void* hit = std::memchr(p, '\t', static_cast<size_t>(e - p));
    return hit ? static_cast<const char*>(hit) : e;
  }

  // A numeric field off the fast path: exponents, long mantissas, empty, null words, tokens.
  // A "nan" that parses is missing data like a null word.
  void slow_field(const ColumnSpec& c, size_t field, const char* fs, const char* fe, double* const* out) {
    double v;
    const bool number = fs != fe && parse_double(fs, fe, &v);
    if (number && !std::isnan(v)) {
      *out[c.slot] = v;
      return;
    }
    *out[c.slot] = kNaN;
    if (number || fs == fe || is_null_word(std::string_view(fs, static_cast<size_t>(fe - fs)))) {
      mark(c.slot, kNull, 0, nullptr, nullptr);
    } else {
      mark(c.slot, kToken, static_cast<uint32_t>(field), fs, fe);
    }
  }

  // Fields of this row that are not plain numbers; reset after the row.
  struct Anomaly {
    uint32_t slot;
    uint8_t state;
    uint32_t field;
    const char* b;
    const char* e;
  };
  std::vector<Anomaly> anomalies;

  void mark(uint32_t slot, uint8_t st, uint32_t field, const char* tb, const char* te) {
    anomalies.push_back(Anomaly{slot, st, field, tb, te});
  }

  uint64_t blank_line_at = 0;
  uint64_t first_row_offset = 0;

  // The rows an input of `size` bytes holds, from the bytes per row of the first `rows` rows,
  // which end at byte `at`; 0 without a row to go by. An estimate: rows vary in length.
  double estimate_rows(uint64_t size, uint64_t rows, uint64_t at) const {
    if (rows == 0 || at <= first_row_offset || size <= first_row_offset) return 0;
    const double per_row = std::max(static_cast<double>(at - first_row_offset) / static_cast<double>(rows), 1.0);
    return static_cast<double>(size - first_row_offset) / per_row;
  }
  static constexpr size_t kRowsForEstimate = 256;

  double type_code(std::string_view word) {
    auto it = type_index.find(std::string(word));
    if (it != type_index.end()) return it->second;
    if (capture.type_names.size() >= 255) return 255;
    const uint8_t code = static_cast<uint8_t>(capture.type_names.size());
    capture.type_names.push_back(user_text(word));
    type_index.emplace(std::string(word), code);
    return code;
  }

  // Slots per group: 16 for a body, 3 for a marker (its Type is not a value).
  uint32_t group_slots() const { return capture.kind == Kind::k6D ? kBodyFields : 3; }

  // Decides which bodies and markers are tracked in this row, and blanks the ones that are not.
  bool finish_groups(double* const* out, const char* b, uint64_t at_offset) {
    const uint32_t n = group_slots();
    if (!anomalies.empty()) {
      // Which groups have missing fields, and whether their words are one null data string.
      for (size_t i = 0; i < anomalies.size(); ++i) {
        const Anomaly& a = anomalies[i];
        const ColumnSpec& c = columns_by_slot[a.slot];
        if (c.role == Role::kChannel) {
          if (a.state == kToken) return number_error(a.field, b, a.b, a.e, at_offset);
          continue;
        }
        if (c.role != Role::kBody && c.role != Role::kMarker) continue;
        const uint32_t g = c.group;
        if (group_seen[g]) continue;
        group_seen[g] = 1;
        // All anomalies of this group: tokens must be one word filling the whole group.
        uint32_t tokens = 0;
        const Anomaly* first = nullptr;
        bool same = true;
        // Anomalies are in field order and a group's fields are adjacent: its run ends at the
        // first anomaly of another group.
        for (size_t j = i; j < anomalies.size(); ++j) {
          const Anomaly& o = anomalies[j];
          if (columns_by_slot[o.slot].group != g || columns_by_slot[o.slot].role != c.role) break;
          if (o.state != kToken) continue;
          if (!first) first = &o;
          else if (std::string_view(o.b, o.e - o.b) != std::string_view(first->b, first->e - first->b)) same = false;
          ++tokens;
        }
        if (tokens && !(same && tokens == n)) {
          return number_error(first->field, b, first->b, first->e, at_offset);
        }
        const uint32_t s0 = groups[g].first_slot;
        for (uint32_t k = 0; k < n; ++k) *out[s0 + k] = kNaN;
      }
      for (const Anomaly& a : anomalies) {
        const ColumnSpec& c = columns_by_slot[a.slot];
        if (c.role == Role::kBody || c.role == Role::kMarker) group_seen[c.group] = 0;
      }
      anomalies.clear();
    }
    if (capture.kind == Kind::k6D) {
      for (const GroupSpec& g : groups) {
        const uint32_t s = g.first_slot;
        if (std::isnan(*out[s])) continue;
        // Rot[0..8] are next to each other in the body's interleaved array (add_body). All
        // are 0 or -0.0 when no bit but the sign is set in any of them.
        const double* rot = out[s + 7];
        uint64_t bits = 0;
        for (int k = 0; k < 9; ++k) {
          uint64_t b;
          std::memcpy(&b, rot + k, sizeof b);
          bits |= b;
        }
        const bool zero = (bits << 1) == 0;
        if (zero || *out[s + 6] < 0) {
          for (uint32_t k = 0; k < n; ++k) *out[s + k] = kNaN;
        }
      }
    } else if (capture.kind == Kind::k3D) {
      for (const GroupSpec& g : groups) {
        const uint32_t s = g.first_slot;
        if (*out[s] == 0 && *out[s + 1] == 0 && *out[s + 2] == 0) {
          *out[s] = *out[s + 1] = *out[s + 2] = kNaN;
        }
      }
    }
    return true;
  }

  // ---- the capture ----

  // Rows already moved out by take_rows(), and the ones in the store: every row read.
  uint64_t rows_taken = 0;
  uint64_t total_rows() const { return rows_taken + store.rows(); }

  void build_capture() {
    Capture& c = capture;
    const uint64_t rows = total_rows();
    const Metadata& m = c.metadata;
    if (blank_lines) {
      warn(WarningCode::kBlankLine, blank_line_at,
           where(blank_line_at, 0) + std::to_string(blank_lines) +
               (blank_lines == 1 ? " blank line" : " blank lines") +
               " inside the data were skipped.");
    }
    if (short_rows > 1) {
      warn(WarningCode::kShortRow, 0,
           std::to_string(short_rows) + " rows in all had fewer fields than the header names.");
    }
    if (long_rows > 1) {
      warn(WarningCode::kLongRow, 0,
           std::to_string(long_rows) + " rows in all had more fields than the header names.");
    }
    if (m.frames >= 0 && static_cast<uint64_t>(m.frames) != rows) {
      const KeyValue* kv = m.find("NO_OF_FRAMES");
      warn(WarningCode::kFrameCountMismatch, kv ? kv->line : 0,
           (kv ? where(kv->line, 2) : std::string()) + "NO_OF_FRAMES says " +
               std::to_string(m.frames) + ", the file has " + std::to_string(rows) +
               " data rows; the rows are what was read.");
    }
    if (time_field < 0 && !(m.frequency > 0)) {
      warn(WarningCode::kNoTimeBase, 0,
           "The file has no Time column and no FREQUENCY: time is the frame number minus one.");
    }
    build_arrays(c, true);
    if (warnings_dropped) {
      c.warnings.push_back(Warning{c.warnings.back().code, 0,
                                   std::to_string(warnings_dropped) + " more warnings were not kept."});
    }
  }

  Capture take_rows() {
    Capture block;
    block.kind = capture.kind;
    if (layout_ready && !error && !finished) build_arrays(block, false);
    return block;
  }

  Array<double> take(uint32_t slot, bool last) { return store.take(store.array_of(slot), last); }

  // Moves the rows in the store into c's arrays (frame, time, bodies or markers, channels) and
  // empties the store. last: no rows follow, so spare capacity is given back.
  void build_arrays(Capture& c, bool last) {
    const size_t rows = store.rows();
    const uint64_t first = rows_taken;  // the index of the store's first row in the whole file
    const Metadata& m = capture.metadata;
    // Frame numbers.
    if (frame_field >= 0) {
      const Array<double> f = take(frame_slot, last);
      c.frame.resize(rows);
      for (size_t i = 0; i < rows; ++i) {
        const double v = f[i];
        c.frame[i] = std::isfinite(v) && v >= INT32_MIN && v <= INT32_MAX
                         ? static_cast<int32_t>(v)
                         : static_cast<int32_t>(first + i + 1);
      }
    } else {
      c.frame.resize(rows);
      for (size_t i = 0; i < rows; ++i) c.frame[i] = static_cast<int32_t>(first + i + 1);
    }
    // Time: from the file, or frame / frequency.
    if (time_field >= 0) {
      c.time = take(time_slot, last);
    } else {
      c.time.resize(rows);
      const double hz = m.frequency;
      for (size_t i = 0; i < rows; ++i) {
        const double frames = static_cast<double>(c.frame[i]) - 1.0;
        c.time[i] = hz > 0 ? frames / hz : frames;
      }
    }
    if (c.kind == Kind::k6D) {
      for (const GroupSpec& g : groups) {
        Body body;
        body.name = g.name;
        body.angle_names = g.angle_names;
        const uint32_t s = g.first_slot;
        body.x = take(s, last);
        body.y = take(s + 1, last);
        body.z = take(s + 2, last);
        for (uint32_t k = 0; k < 3; ++k) body.angles[k] = take(s + 3 + k, last);
        body.residual = take(s + 6, last);
        body.rotation = take(s + 7, last);
        body.tracked.resize(rows);
        for (size_t i = 0; i < rows; ++i) body.tracked[i] = !std::isnan(body.x[i]);
        c.bodies.push_back(std::move(body));
      }
    } else if (c.kind == Kind::k3D) {
      for (const GroupSpec& g : groups) {
        Marker marker;
        marker.name = g.name;
        const uint32_t s = g.first_slot;
        marker.x = take(s, last);
        marker.y = take(s + 1, last);
        marker.z = take(s + 2, last);
        marker.tracked.resize(rows);
        for (size_t i = 0; i < rows; ++i) marker.tracked[i] = !std::isnan(marker.x[i]);
        if (g.has_type) {
          marker.has_type = true;
          const Array<double> t = take(g.type_slot, last);
          marker.type.resize(rows);
          for (size_t i = 0; i < rows; ++i) {
            marker.type[i] = std::isnan(t[i]) ? static_cast<uint8_t>(type_code("")) : static_cast<uint8_t>(t[i]);
          }
        }
        c.markers.push_back(std::move(marker));
      }
    }
    for (size_t i = 0; i < channel_slots.size(); ++i) {
      if (dropped_channel(i)) continue;
      c.channels.push_back(Channel{channel_names[i], take(channel_slots[i], last)});
    }
    rows_taken += rows;
    store.restart(!last);
  }

  // Other kinds can have text columns (a segment name in skeleton exports): a channel whose
  // first value is a word is not a channel.
  std::vector<uint8_t> dropped;
  void drop_text_columns() {
    text_columns_checked = true;
    dropped.assign(channel_slots.size(), 0);
    std::vector<Anomaly> kept;
    for (const Anomaly& a : anomalies) {
      const ColumnSpec& c = columns_by_slot[a.slot];
      if (c.role == Role::kChannel && a.state == kToken) {
        dropped[c.group] = 1;
        columns[a.field].role = Role::kIgnore;
        number_run.clear();
      } else {
        kept.push_back(a);
      }
    }
    anomalies.swap(kept);
  }
  bool dropped_channel(size_t i) const { return i < dropped.size() && dropped[i]; }
};

Reader::Reader(ReaderOptions options) : impl_(std::make_unique<Impl>(options)) {}
Reader::~Reader() = default;

bool Reader::feed(const char* data, size_t size) { return impl_->feed(data, size); }
bool Reader::finish() { return impl_->finish(); }
const Error& Reader::error() const { return impl_->error; }
uint64_t Reader::bytes_read() const { return impl_->offset; }
uint64_t Reader::rows_read() const { return impl_->total_rows(); }
double Reader::estimated_rows(uint64_t size) const {
  return impl_->estimate_rows(size, impl_->total_rows(), impl_->offset);
}
Capture Reader::take_rows() { return impl_->take_rows(); }

Capture Reader::take() {
  Capture out = std::move(impl_->capture);
  impl_->capture = Capture();
  return out;
}

ParseResult parse(const char* data, size_t size, ReaderOptions options) {
  // The whole input is here: its size is known for certain, so the columns are reserved once
  // from it instead of grown by doubling (each doubling copies every array).
  if (options.size_hint == 0) options.size_hint = size;
  ParseResult result;
  Reader reader(options);
  if (reader.feed(data, size) && reader.finish()) {
    result.capture = reader.take();
  } else {
    result.error = reader.error();
  }
  return result;
}

}  // namespace sixdof
