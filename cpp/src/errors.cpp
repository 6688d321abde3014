#include "sixdof/errors.h"

namespace sixdof {

const char* to_string(ErrorCode code) {
  switch (code) {
    case ErrorCode::kNone: return "NONE";
    case ErrorCode::kEmptyFile: return "EMPTY_FILE";
    case ErrorCode::kBinary: return "BINARY";
    case ErrorCode::kUtf16: return "UTF16";
    case ErrorCode::kLineTooLong: return "LINE_TOO_LONG";
    case ErrorCode::kNoData: return "NO_DATA";
    case ErrorCode::kBadNumber: return "BAD_NUMBER";
    case ErrorCode::kBadHeader: return "BAD_HEADER";
    case ErrorCode::kTooManyColumns: return "TOO_MANY_COLUMNS";
    case ErrorCode::kOutOfMemory: return "OUT_OF_MEMORY";
    case ErrorCode::kCancelled: return "CANCELLED";
    case ErrorCode::kWrongFormat: return "WRONG_FORMAT";
    case ErrorCode::kCorrupt: return "CORRUPT";
    case ErrorCode::kTooLarge: return "TOO_LARGE";
  }
  return "UNKNOWN";
}

const char* to_string(WarningCode code) {
  switch (code) {
    case WarningCode::kFrameCountMismatch: return "FRAME_COUNT_MISMATCH";
    case WarningCode::kShortRow: return "SHORT_ROW";
    case WarningCode::kLongRow: return "LONG_ROW";
    case WarningCode::kTruncatedRow: return "TRUNCATED_ROW";
    case WarningCode::kUnknownKey: return "UNKNOWN_KEY";
    case WarningCode::kBadKeyValue: return "BAD_KEY_VALUE";
    case WarningCode::kNameMismatch: return "NAME_MISMATCH";
    case WarningCode::kNoTimeBase: return "NO_TIME_BASE";
    case WarningCode::kBlankLine: return "BLANK_LINE";
    case WarningCode::kEncoding: return "ENCODING";
    case WarningCode::kTimeNotIncreasing: return "TIME_NOT_INCREASING";
    case WarningCode::kFormatQuirk: return "FORMAT_QUIRK";
  }
  return "UNKNOWN";
}

}  // namespace sixdof
