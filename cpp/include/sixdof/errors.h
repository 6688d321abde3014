// Errors and warnings are values, never exceptions.
//
// Every error carries the 1-based line, the 1-based column (the tab-separated field, as a
// spreadsheet numbers it; 0 where the problem is not in one field), the byte offset of the
// problem from the start of the file, and one full sentence that quotes what was found.
#pragma once

#include <cstdint>
#include <string>

namespace sixdof {

enum class ErrorCode : uint8_t {
  kNone = 0,
  kEmptyFile,      // no bytes, or only blank lines
  kBinary,         // NUL bytes or other control bytes: not a text file
  kUtf16,          // UTF-16 (a BOM or NUL-interleaved ASCII)
  kLineTooLong,    // a line longer than ReaderOptions::max_line_bytes
  kNoData,         // a header but no data rows
  kBadNumber,      // a field that must be a number is not
  kBadHeader,      // a column header that cannot be matched to the key block
  kTooManyColumns, // more columns than ReaderOptions::max_columns
  kOutOfMemory,    // the arrays do not fit in the memory there is
  kCancelled,      // the caller stopped the parse
  kWrongFormat,    // another kind of file: an image, a PDF, a spreadsheet, comma-separated text
  kCorrupt,        // a binary file (C3D) whose structure points outside itself or contradicts itself
  kTooLarge,       // a file whose arrays would be larger than the reader is allowed to allocate
};

enum class WarningCode : uint8_t {
  kFrameCountMismatch,  // NO_OF_FRAMES differs from the rows read
  kShortRow,            // a row with fewer fields than the header: the rest are missing
  kLongRow,             // a row with more non-empty fields than the header: extras ignored
  kTruncatedRow,        // the file ends inside its last row
  kUnknownKey,          // a key the reader does not know: kept as raw text
  kBadKeyValue,         // a known key whose value could not be read: kept as raw text
  kNameMismatch,        // the header's names differ from the key block's
  kNoTimeBase,          // no Time column and no FREQUENCY: time is the frame index
  kBlankLine,           // blank lines inside the data, skipped
  kEncoding,            // names that are not UTF-8 were read as Latin-1
  kTimeNotIncreasing,   // the Time column (else the frame numbers) goes back or stands still
  kFormatQuirk,         // a C3D that departs from the format in a known way: read as the warning says
};

// Stable upper-case names ("BAD_NUMBER", "SHORT_ROW"), used by the CLI and the JS API.
const char* to_string(ErrorCode code);
const char* to_string(WarningCode code);

struct Error {
  ErrorCode code = ErrorCode::kNone;
  uint64_t line = 0;
  uint32_t column = 0;
  uint64_t offset = 0;
  std::string message;

  explicit operator bool() const { return code != ErrorCode::kNone; }
};

struct Warning {
  WarningCode code;
  uint64_t line;  // 0 where it concerns the whole file
  std::string message;
};

}  // namespace sixdof
