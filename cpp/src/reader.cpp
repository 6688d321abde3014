// The streaming QTM TSV reader (sixdof/reader.h): the stages in reader/ put together. Bytes ->
// lines (lines.h) -> the key block (keys.h) -> a column layout (layout.h) -> rows written into the
// column store (rows.h, column_store.h) -> the capture (build.h). Format notes: docs/qtm-tsv.md.

#include "sixdof/reader.h"

#include <string_view>
#include <utility>
#include <vector>

#include "numbers.h"
#include "reader/build.h"
#include "reader/column_store.h"
#include "reader/diagnostics.h"
#include "reader/keys.h"
#include "reader/layout.h"
#include "reader/lines.h"
#include "reader/rows.h"

namespace sixdof {

using reader::Diagnostics;

struct Reader::Impl {
  explicit Impl(ReaderOptions o)
      : options(o),
        diag(o.max_warnings),
        lines(o.max_line_bytes, diag),
        rows(layout, store, diag, capture, options),
        builder(layout, store, diag) {}

  // Every piece of state, the stages first, in the order the bytes meet them.
  ReaderOptions options;
  Diagnostics diag;
  reader::LineSplitter lines;
  Capture capture;          // the key block, events and kind as read; the arrays at finish()
  reader::Header header;    // the column header, where there is one
  reader::Layout layout;    // what each field of a row holds; ready once known
  reader::ColumnStore store;
  reader::RowParser rows;
  reader::LayoutBuilder builder;
  bool in_data = false;     // past the key block and header
  bool finished = false;

  bool feed(const char* data, size_t size) {
    if (diag || finished) return false;
    return lines.feed(data, size, *this);
  }

  // LineSplitter's sink: each line, checked, without its ending.
  bool on_line(const char* b, const char* e, uint64_t offset) {
    if (in_data) return rows.parse(b, e, lines.line(), offset, lines.last_line_unterminated());
    return on_header_line(b, e, offset);
  }

  // The key block, the column header, or (with no header) the first data row.
  bool on_header_line(const char* b, const char* e, uint64_t offset) {
    if (reader::is_blank(b, e)) return true;
    const uint64_t line = lines.line();
    if (!reader::check_control_bytes(b, e, line, offset, diag)) return false;
    const std::vector<std::string_view> fields = reader::split_tabs(b, e);
    if (fields.size() > options.max_columns) {
      return diag.too_many_columns(line, fields.size(), options.max_columns, offset);
    }
    if (fields.size() == 1 && capture.metadata.keys.empty() && capture.events.empty() && !header.seen) {
      if (const char* sep = reader::other_separator(b, e)) return wrong_separator(sep, line, offset, std::string_view(b, e - b));
    }
    const std::string_view first = fields[0];
    const bool sample_header = first == "SAMPLE" && fields.size() > 1 && fields[1] == "TIME";
    if (!header.seen && reader::is_key(first) && !sample_header) {
      reader::read_key_line(fields, line, &capture, diag);
      return true;
    }
    double ignored;
    if (detail::parse_double(first.data(), first.data() + first.size(), &ignored) || (header.seen && first.empty())) {
      // A data row: the layout comes from the header, or from the key block and this row.
      in_data = true;
      if (!layout.ready) {
        if (!header.seen) capture.kind = reader::decide_kind(capture.metadata, nullptr);
        if (!builder.infer(fields, capture.kind, capture.metadata, header, options.max_columns, line, offset)) {
          return false;
        }
      }
      return on_line(b, e, offset);
    }
    if (header.seen) {
      return diag.fail(ErrorCode::kBadNumber, line, 1, offset,
                       reader::where(line, 1) + "expected a data row after the column header on line " +
                           std::to_string(header.line) + ", found '" + text::quote(first) + "'.");
    }
    header.line = line;
    header.fields = fields.size();
    capture.kind = reader::decide_kind(capture.metadata, &fields);
    return builder.from_header(fields, capture.kind, capture.metadata, &header, offset);
  }

  // The first line of a comma- or semicolon-separated file.
  // A CSV that starts "frame,time" (lower case: QTM's and so Excel's say Frame) is one the viewer's
  // Export, `sixdof convert` or `sixdof derive` wrote.
  bool wrong_separator(const char* sep, uint64_t line, uint64_t offset, std::string_view text) {
    const bool ours = text.substr(0, 11) == "frame,time,";
    return diag.fail(ErrorCode::kWrongFormat, line, 0, offset,
                     reader::where(line, 0) + "this looks like a " + sep +
                         "-separated file; QTM TSV exports are tab-separated. " +
                         (ours ? "It looks like a CSV that Sixdof Viewer's Export or sixdof derive wrote: open the "
                                 "QTM TSV export it was made from."
                               : "Export the measurement from QTM as TSV again, or save the sheet as \"Text (Tab "
                                 "delimited)\" and open that file."));
  }

  // No data row. One line of text without a tab (and no key) is not an export that has no rows.
  bool no_rows() {
    if (capture.metadata.keys.empty() && capture.events.empty() && header.fields == 1) {
      return diag.fail(ErrorCode::kWrongFormat, header.line, 0, lines.bytes(),
                       reader::where(header.line, 0) +
                           "this is not a QTM TSV export: it has no tab-separated columns, no header keys "
                           "(NO_OF_FRAMES, FREQUENCY, ...) and no data rows. Export the measurement from QTM as "
                           "TSV and open that file.");
    }
    return diag.no_data(lines.line(), lines.bytes());
  }

  bool finish() {
    if (finished) return !diag;
    finished = true;
    if (diag) return false;
    if (!lines.finish(*this)) return false;
    if (!lines.saw_bytes()) return diag.fail(ErrorCode::kEmptyFile, 0, 0, 0, "The file is empty.");
    if (!in_data && !layout.ready) {
      if (capture.metadata.keys.empty() && capture.events.empty() && !header.seen) {
        return diag.fail(ErrorCode::kEmptyFile, 0, 0, 0, "The file holds only blank lines.");
      }
      return no_rows();
    }
    if (store.total_rows() == 0) return no_rows();
    reader::summary_warnings(layout, rows.counts(), capture.metadata, store.total_rows(), diag);
    reader::build_arrays(layout, store, rows, capture, &capture, true);
    reader::describe_capture(diag, &capture);
    capture.warnings = diag.take_warnings();
    return true;
  }

  Capture take_rows() {
    Capture block;
    block.kind = capture.kind;
    if (layout.ready && !diag && !finished) reader::build_arrays(layout, store, rows, capture, &block, false);
    return block;
  }
};

Reader::Reader(ReaderOptions options) : impl_(std::make_unique<Impl>(options)) {}
Reader::~Reader() = default;

bool Reader::feed(const char* data, size_t size) { return impl_->feed(data, size); }
bool Reader::finish() { return impl_->finish(); }
const Error& Reader::error() const { return impl_->diag.error(); }
uint64_t Reader::bytes_read() const { return impl_->lines.bytes(); }
uint64_t Reader::rows_read() const { return impl_->store.total_rows(); }
double Reader::estimated_rows(uint64_t size) const {
  return impl_->rows.estimate_rows(size, impl_->store.total_rows(), impl_->lines.bytes());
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
