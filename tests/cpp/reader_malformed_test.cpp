// Broken and hostile input: every file in tests/data/malformed gives its exact error or warning
// (expected.json), and the large cases of GENERATED.md, built in memory, stay bounded.
#include <gtest/gtest.h>

#include <chrono>

#include "test_util.h"

namespace sixdof::test {
namespace {

using nlohmann::json;

class Malformed : public ::testing::TestWithParam<json> {};

TEST_P(Malformed, GivesItsErrorOrWarning) {
  const json& e = GetParam();
  const std::string file = e["file"];
  const ParseResult r = parse_file("malformed/" + file);
  const std::string result = e["result"];
  if (result == "error") {
    ASSERT_TRUE(r.error) << file << " parsed without error";
    EXPECT_EQ(to_string(r.error.code), e["code"].get<std::string>()) << r.error.message;
    if (e.contains("line") && !e["line"].is_null() && e["line"].get<int>() > 0) EXPECT_EQ(r.error.line, e["line"].get<uint64_t>()) << r.error.message;
    if (e.contains("column") && !e["column"].is_null() && e["column"].get<int>() > 0) {
      EXPECT_EQ(r.error.column, e["column"].get<uint32_t>()) << r.error.message;
    }
    if (e.contains("offset") && !e["offset"].is_null() && e["code"] != "NO_DATA" && e["code"] != "EMPTY_FILE") {
      EXPECT_EQ(r.error.offset, e["offset"].get<uint64_t>()) << r.error.message;
    }
    // One sentence that says where.
    EXPECT_FALSE(r.error.message.empty());
    EXPECT_EQ(r.error.message.back(), '.');
    if (r.error.line) EXPECT_EQ(r.error.message.rfind("Line " + std::to_string(r.error.line), 0), 0u) << r.error.message;
    return;
  }
  ASSERT_FALSE(r.error) << file << ": " << r.error.message;
  if (e.contains("frames")) EXPECT_EQ(r.capture.frame_count(), e["frames"].get<size_t>());
  if (e.contains("code") && e["code"].is_string() && !e["code"].get<std::string>().empty()) {
    bool found = false;
    for (const Warning& w : r.capture.warnings) {
      found = found || (to_string(w.code) == e["code"].get<std::string>() &&
                        (!e.contains("line") || e["line"].is_null() || w.line == e["line"].get<uint64_t>()));
    }
    EXPECT_TRUE(found) << "no warning " << e["code"] << " on line " << e.value("line", json()).dump();
  }
  if (e.contains("tracked")) {
    for (const Marker& m : r.capture.markers) EXPECT_EQ(count_tracked(m.tracked), e["tracked"][m.name].get<size_t>()) << m.name;
    for (const Body& b : r.capture.bodies) EXPECT_EQ(count_tracked(b.tracked), e["tracked"][b.name].get<size_t>()) << b.name;
  }
}

std::vector<json> cases() {
  std::vector<json> out;
  for (const json& e : expectations("malformed")) out.push_back(e);
  return out;
}

INSTANTIATE_TEST_SUITE_P(Corpus, Malformed, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<json>& info) {
                           std::string n = info.param["file"];
                           for (char& ch : n) if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return n;
                         });

const std::string kPrefix3D =
    "NO_OF_FRAMES\t2\r\nNO_OF_CAMERAS\t7\r\nNO_OF_MARKERS\t1\r\nFREQUENCY\t100\r\nNO_OF_ANALOG\t0\r\n"
    "ANALOG_FREQUENCY\t0\r\nDESCRIPTION\t--\r\nTIME_STAMP\t2014-06-17, 08:53:44\t912.56663253\r\n"
    "DATA_INCLUDED\t3D\r\nMARKER_NAMES\tM\r\nFrame\tTime\tM X\tM Y\tM Z\r\n";

ParseResult feed_in(const std::string& text, size_t chunk, ReaderOptions options = {}) {
  return parse_chunked(text, {chunk}, options);
}

TEST(Hostile, PrefixIsWhatTheSpecSays) { ASSERT_EQ(kPrefix3D.size(), 221u); }

TEST(Hostile, TenMegabyteNumberOnOneLine) {
  std::string text = kPrefix3D + "1\t0.00000\t1.000\t2.000\t3.";
  text.append(10'000'000, '0');
  const auto t0 = std::chrono::steady_clock::now();
  const ParseResult r = feed_in(text, 64 << 10);
  ASSERT_FALSE(r.error) << r.error.message;
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 20.0);  // linear, not quadratic
  EXPECT_EQ(r.capture.markers[0].z[0], 3.0);
  ReaderOptions small;
  small.max_line_bytes = 1 << 20;
  const ParseResult limited = feed_in(text, 64 << 10, small);
  ASSERT_TRUE(limited.error);
  EXPECT_EQ(limited.error.code, ErrorCode::kLineTooLong);
  EXPECT_EQ(limited.error.line, 12u);
  EXPECT_EQ(limited.error.offset, 221u);
}

TEST(Hostile, FiftyMegabytesWithNoNewlineStopsAtTheLimit) {
  std::string text = kPrefix3D;
  text.append(50'000'000, 'A');
  for (size_t chunk : {size_t{4096}, size_t{1} << 20}) {
    Reader reader;
    size_t fed = 0;
    while (fed < text.size()) {
      const size_t n = std::min(chunk, text.size() - fed);
      if (!reader.feed(text.data() + fed, n)) break;
      fed += n;
    }
    EXPECT_LT(fed, size_t{17} << 20) << "stopped once the line passed 16 MiB";
    EXPECT_FALSE(reader.finish());
    EXPECT_EQ(reader.error().code, ErrorCode::kLineTooLong);
    EXPECT_EQ(reader.error().line, 12u);
    EXPECT_EQ(reader.error().offset, 221u);
    EXPECT_EQ(reader.error().message, "Line 12 is longer than 16 MiB with no line end: this is not a QTM TSV export.");
  }
}

TEST(Hostile, OneHundredThousandBodies) {
  std::string text =
      "NO_OF_FRAMES\t2\r\nNO_OF_CAMERAS\t4\r\nNO_OF_BODIES\t100000\r\nFREQUENCY\t100\r\nNO_OF_ANALOG\t0\r\n"
      "ANALOG_FREQUENCY\t0\r\nDESCRIPTION\t--\r\nTIME_STAMP\t2020-01-22, 17:47:17\t22107.99179716\r\n"
      "DATA_INCLUDED\t6D\r\nBODY_NAMES";
  for (int i = 0; i < 100000; ++i) text += "\tB" + std::to_string(i);
  text += "\r\nFrame\tTime";
  for (int i = 0; i < 100000; ++i) {
    text += "\tB" + std::to_string(i) + " X\tY\tZ\tRoll\tPitch\tYaw\tResidual";
    for (int k = 0; k < 9; ++k) text += "\tRot[" + std::to_string(k) + "]";
    text += "\t";
  }
  text += "\r\n";
  for (int n = 1; n <= 2; ++n) {
    text += std::to_string(n) + (n == 1 ? "\t0.00000" : "\t0.01000");
    text.append(1'700'000, '\t');
    text += "\r\n";
  }
  const ParseResult limited = parse_string(text);
  ASSERT_TRUE(limited.error);
  EXPECT_EQ(limited.error.code, ErrorCode::kTooManyColumns);
  EXPECT_EQ(limited.error.line, 11u);
  EXPECT_EQ(limited.error.column, 1048577u);
  ReaderOptions wide;
  wide.max_columns = 2 << 20;
  const ParseResult r = parse(text.data(), text.size(), wide);
  ASSERT_FALSE(r.error) << r.error.message;
  ASSERT_EQ(r.capture.bodies.size(), 100000u);
  EXPECT_EQ(r.capture.bodies[99999].name, "B99999");
  EXPECT_EQ(r.capture.frame_count(), 2u);
  for (const Body& b : r.capture.bodies) ASSERT_EQ(count_tracked(b.tracked), 0u);
}

TEST(Hostile, HugeAndUnreadableFrameCounts) {
  for (const char* claim : {"9223372036854775807", "99999999999999999999", "1e12", "-5"}) {
    std::string text = kPrefix3D;
    text.replace(text.find("NO_OF_FRAMES\t2"), 14, std::string("NO_OF_FRAMES\t") + claim);
    text += "1\t0.00000\t1.000\t2.000\t3.000\r\n2\t0.01000\t1.000\t2.000\t3.000\r\n";
    const ParseResult r = parse_string(text);
    ASSERT_FALSE(r.error) << claim << ": " << r.error.message;
    EXPECT_EQ(r.capture.frame_count(), 2u);
    ASSERT_FALSE(r.capture.warnings.empty()) << claim;
  }
}

TEST(Hostile, AFloodOfShortRowsKeepsOneWarningAndACount) {
  std::string text = kPrefix3D;
  // Time increases (i / 100 s), so that the only flood is the short rows'.
  for (int i = 1; i <= 100000; ++i) text += std::to_string(i) + "\t" + std::to_string(i / 100.0) + "\r\n";
  const ParseResult r = parse_string(text);
  ASSERT_FALSE(r.error) << r.error.message;
  EXPECT_EQ(r.capture.frame_count(), 100000u);
  EXPECT_EQ(count_tracked(r.capture.markers[0].tracked), 0u);
  EXPECT_LE(r.capture.warnings.size(), 4u);
  bool summary = false;
  for (const Warning& w : r.capture.warnings) summary = summary || w.message.find("100000 rows") == 0;
  EXPECT_TRUE(summary);
}

TEST(Hostile, EveryPrefixOfARealFileIsACaptureOrAnError) {
  // A file cut anywhere: never a crash, and an error always names a line that exists.
  const std::string text = read_file(data_path("fixtures/6d-seed-11-line.tsv"));
  for (size_t cut = 0; cut <= text.size(); cut += 7) {
    const ParseResult r = parse_string(text.substr(0, cut));
    if (r.error) {
      EXPECT_LE(r.error.offset, cut);
      EXPECT_FALSE(r.error.message.empty());
    } else {
      EXPECT_GT(r.capture.frame_count(), 0u);
    }
  }
}

TEST(Hostile, FuzzRegressions) {
  // Inputs the fuzzer once crashed on (tests/data/fuzz-regressions): two seed bytes, then the file.
  for (const char* f : {"fuzz-regressions/short-row-in-channel-kind.bin", "fuzz-regressions/cr-cr-lf-across-chunks.bin"}) {
    const std::string raw = read_file(data_path(f));
    const std::string text = raw.substr(2);
    const ParseResult whole = parse_string(text);
    for (size_t chunk : {1, 3, 17, 64}) {
      const ParseResult part = parse_chunked(text, {chunk});
      EXPECT_EQ(static_cast<bool>(part.error), static_cast<bool>(whole.error)) << f;
      EXPECT_EQ(part.error.message, whole.error.message) << f;
    }
  }
}


// Files of another kind say what they are and what to do, on line 1.
TEST(WrongFormat, ImagesDocumentsAndArchivesAreNamed) {
  const std::pair<std::string, std::string> cases[] = {
      {std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16), "a PNG image"},
      {std::string("\xFF\xD8\xFF\xE0\0\x10JFIF\0", 11), "a JPEG image"},
      {"%PDF-1.7\n%\xE2\xE3\xCF\xD3\n", "a PDF document"},
      {std::string("PK\x03\x04\x14\0\x06\0", 8), "a ZIP archive"},
      {std::string("\x02\x50\x1a\0\0\0", 6), "a C3D file"},
      {"<!DOCTYPE html>\n<html><body>404</body></html>\n", "an XML or HTML document"},
  };
  for (const auto& [bytes, what] : cases) {
    const ParseResult r = parse_string(bytes);
    ASSERT_TRUE(r.error) << what;
    EXPECT_EQ(r.error.code, ErrorCode::kWrongFormat) << what;
    EXPECT_EQ(r.error.line, 1u) << what;
    EXPECT_EQ(r.error.message.find("Line 1: this is " + what), 0u) << r.error.message;
    EXPECT_NE(r.error.message.find("export the measurement as TSV"), std::string::npos) << r.error.message;
  }
}

// A line of text and nothing else is not an export without rows: it has no columns and no keys.
TEST(WrongFormat, PlainTextIsNotAnExportWithoutRows) {
  const ParseResult text = parse_string("hello world\n");
  ASSERT_TRUE(text.error);
  EXPECT_EQ(text.error.code, ErrorCode::kWrongFormat);
  EXPECT_EQ(text.error.line, 1u);
  EXPECT_EQ(text.error.message,
            "Line 1: this is not a QTM TSV export: it has no tab-separated columns, no header keys (NO_OF_FRAMES, "
            "FREQUENCY, ...) and no data rows. Export the measurement from QTM as TSV and open that file.");
  // A column header with no rows is still an export that ends after its header.
  const ParseResult header = parse_string("Frame\tTime\tM X\tM Y\tM Z\n");
  ASSERT_TRUE(header.error);
  EXPECT_EQ(header.error.code, ErrorCode::kNoData);
}

TEST(WrongFormat, CommaAndSemicolonSeparatedFilesAreNamed) {
  const ParseResult comma = parse_string("Frame,Time,M X,M Y,M Z\r\n1,0.00,1.5,2.5,3.5\r\n");
  ASSERT_TRUE(comma.error);
  EXPECT_EQ(comma.error.code, ErrorCode::kWrongFormat);
  EXPECT_EQ(comma.error.message,
            "Line 1: this looks like a comma-separated file; QTM TSV exports are tab-separated. Export the "
            "measurement from QTM as TSV again, or save the sheet as \"Text (Tab delimited)\" and open that file.");
  // One of our own CSVs (the viewer's Export, sixdof convert and derive write "frame,time,"):
  // the TSV it came from is what opens.
  const ParseResult ours = parse_string("frame,time,body,x,y,z\n1,0,aircraft,1.5,2.5,3.5\n");
  ASSERT_TRUE(ours.error);
  EXPECT_EQ(ours.error.code, ErrorCode::kWrongFormat);
  EXPECT_EQ(ours.error.message,
            "Line 1: this looks like a comma-separated file; QTM TSV exports are tab-separated. It looks like a "
            "CSV that Sixdof Viewer's Export or sixdof derive wrote: open the QTM TSV export it was made from.");
  // Excel where the decimal separator is a comma writes semicolons; blank lines before it count.
  const ParseResult semicolon = parse_string("\r\nFrame;Time;M X\r\n1;0,00;1,5\r\n");
  ASSERT_TRUE(semicolon.error);
  EXPECT_EQ(semicolon.error.code, ErrorCode::kWrongFormat);
  EXPECT_EQ(semicolon.error.line, 2u);
  EXPECT_EQ(semicolon.error.message.find("Line 2: this looks like a semicolon-separated file"), 0u);
  // A key block with a comma inside a value is still a TSV export.
  const ParseResult tsv = parse_string(std::string(kPrefix3D).replace(0, 0, "DESCRIPTION\tleft, then right\r\n") +
                                       "1\t0.01\t1.5\t2.5\t3.5\r\n");
  EXPECT_FALSE(tsv.error) << tsv.error.message;
}

TEST(TimeBase, TimeGoingBackIsWarnedOnceWithItsLineAndCounted) {
  std::string text = kPrefix3D;  // line 12 is the first data row
  for (int i = 1; i <= 5; ++i) text += std::to_string(i) + "\t" + std::to_string(i / 100.0) + "\t1\t2\t3\r\n";
  for (int i = 1; i <= 3; ++i) text += std::to_string(i + 5) + "\t" + std::to_string(i / 100.0) + "\t1\t2\t3\r\n";
  text += "9\t0.03\t1\t2\t3\r\n";  // stands still: the second row not after its row before
  const ParseResult r = parse_string(text);
  ASSERT_FALSE(r.error) << r.error.message;
  EXPECT_EQ(r.capture.frame_count(), 9u);
  std::vector<const Warning*> back;
  for (const Warning& w : r.capture.warnings) {
    if (w.code == WarningCode::kTimeNotIncreasing) back.push_back(&w);
  }
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0]->line, 17u);
  EXPECT_EQ(back[0]->message,
            "Line 17, column 2: time goes back from 0.05 s to 0.01 s (frames of another take appended?); the rows "
            "are kept in file order.");
  EXPECT_EQ(back[1]->line, 0u);
  EXPECT_EQ(back[1]->message, "2 rows in all go back in time or repeat it.");
}

}  // namespace
}  // namespace sixdof::test
