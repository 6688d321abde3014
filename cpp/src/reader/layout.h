// The column layout: what each field of a data row holds, from the column header (one function
// per kind) or, without one, inferred from the key block and the width of the first row.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "reader/column_store.h"
#include "reader/diagnostics.h"
#include "sixdof/capture.h"

namespace sixdof::reader {

constexpr int kBodyFields = 16;  // X Y Z, three angles, Residual, Rot[0..8]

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

// A field that holds a number, written to its slot.
constexpr bool is_numeric(Role r) { return r != Role::kIgnore && r != Role::kType; }
// A measured value, to which the missing-data rules apply (a number, but not Frame or Time).
constexpr bool is_value(Role r) { return r == Role::kBody || r == Role::kMarker || r == Role::kChannel; }

struct ColumnSpec {
  Role role = Role::kIgnore;
  uint32_t slot = 0;   // index in the ColumnStore
  uint32_t group = 0;  // body or marker index; for a channel, its index in Layout::channel_slots
};

struct GroupSpec {
  std::string name;
  uint32_t first_slot = 0;
  uint32_t first_field = 0;  // 0-based field of its X
  std::array<std::string, 3> angle_names;
  bool has_type = false;
  uint32_t type_slot = 0;
};

// A skeleton segment: the channels of its X Y Z QX QY QZ QW, indices into Layout::channel_names.
struct SegmentSpec {
  std::string name;
  std::array<uint32_t, 7> channels{};
};

struct Layout {
  std::vector<ColumnSpec> columns;          // per field
  std::vector<std::string> column_names;    // per field, for messages
  std::vector<GroupSpec> groups;            // bodies or markers
  std::vector<std::string> channel_names;   // per channel
  std::vector<uint32_t> channel_slots;      // per channel
  std::vector<SegmentSpec> segments;        // skeleton segments with all seven channels
  int frame_field = -1, time_field = -1;
  uint32_t frame_slot = 0, time_slot = 0;
  size_t needed_fields = 0;                 // fields a full row has (trailing empties excluded)
  std::vector<ColumnSpec> columns_by_slot;  // the column of each slot
  bool ready = false;
};

// The column header, where the file has one.
struct Header {
  bool seen = false;
  uint64_t line = 0;
  size_t fields = 0;  // in the header row
  // 2010 6D: one body's field names with a leading space and nothing else. The layout is then
  // inferred from the first row; the header gives the angle names.
  bool one_body_2010 = false;
  std::array<std::string, 3> angles_2010;
};

// Builds a Layout and its slots in a ColumnStore. Every function returns false with the error
// in diag.
class LayoutBuilder {
 public:
  LayoutBuilder(Layout& layout, ColumnStore& store, Diagnostics& diag) : layout_(layout), store_(store), diag_(diag) {}

  // From the column header on header->line (header->seen is set). A 2010 one-body header only
  // fills header's angles: the layout is left for infer().
  bool from_header(const std::vector<std::string_view>& fields, Kind kind, const Metadata& m, Header* header,
                   uint64_t offset);

  // From the key block and the first data row, on `line`.
  bool infer(const std::vector<std::string_view>& row, Kind kind, const Metadata& m, const Header& header,
             size_t max_columns, uint64_t line, uint64_t offset);

 private:
  size_t leading_columns(const std::vector<std::string_view>& fields, Kind kind);
  bool header_bodies(const std::vector<std::string_view>& fields, size_t f, const Metadata& m, uint64_t offset);
  bool header_markers(const std::vector<std::string_view>& fields, size_t f, const Metadata& m, uint64_t offset);
  void header_channels(const std::vector<std::string_view>& fields, size_t f, Kind kind);
  bool infer_groups(size_t width, size_t full_width, bool first_is_frame, Kind kind, const Metadata& m,
                    const Header& header, size_t max_columns, uint64_t line, uint64_t offset);
  void infer_channels(size_t width, bool first_is_frame, const Metadata& m);

  uint32_t add_slot();
  void set_field(size_t field, Role role, uint32_t slot, uint32_t group, std::string name);
  void add_frame_time(size_t field, bool frame);
  void add_body(size_t field, std::string name, const std::array<std::string, 3>& angles);
  void add_marker(size_t field, std::string name, bool with_type);
  void add_channel(size_t field, std::string name);
  void finish();
  bool header_error(uint32_t field, uint64_t offset, std::string sentence);
  std::string key_block_name(std::string from_header, const std::vector<std::string>& names, size_t index,
                             size_t field, const char* what, const char* key);

  Layout& layout_;
  ColumnStore& store_;
  Diagnostics& diag_;
  uint64_t header_line_ = 0;
};

}  // namespace sixdof::reader
