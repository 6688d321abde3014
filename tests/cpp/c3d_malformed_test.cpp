// Hostile and broken C3D bytes: every cut and corruption gives the captures or an Error with a
// byte offset and a sentence, never a crash (the sanitizer build and tests/fuzz/c3d_fuzz.cpp run
// the same inputs, and every run replays the fuzzer's kept corpus); sizes the file claims are
// checked before they are used.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <random>
#include <string>

#include "sixdof/c3d.h"
#include "test_util.h"

namespace sixdof::test {
namespace {

C3dResult parse_bytes(const std::string& b, C3dOptions o = {}) { return parse_c3d(b.data(), b.size(), o); }

std::string sample() { return read_file(data_path("c3d/generated/gen-intel-int.c3d")); }

// A result is either an error with a sentence or captures whose arrays agree in length.
void expect_sound(const C3dResult& r, const std::string& what) {
  if (r.error) {
    EXPECT_FALSE(r.error.message.empty()) << what;
    EXPECT_EQ(r.error.message.back(), '.') << what << ": " << r.error.message;
    return;
  }
  const Capture& p = r.c3d.points;
  for (const Marker& m : p.markers) ASSERT_EQ(m.x.size(), p.frame_count()) << what;
  for (const Channel& c : r.c3d.analog.channels) ASSERT_EQ(c.values.size(), r.c3d.analog.frame_count()) << what;
  for (const Body& b : r.c3d.bodies.bodies) ASSERT_EQ(b.rotation.size(), 9 * r.c3d.bodies.frame_count()) << what;
}

TEST(C3dMalformed, IsC3dLooksAtTheContent) {
  const std::string c3d = sample();
  EXPECT_TRUE(is_c3d(c3d.data(), c3d.size()));
  const std::string tsv = "NO_OF_FRAMES\t2\nPARAMETER\t1\n" + std::string(600, 'x');
  EXPECT_FALSE(is_c3d(tsv.data(), tsv.size()));
  std::string moved = c3d;
  moved[0] = 100;  // the parameter block past the end of the file
  EXPECT_FALSE(is_c3d(moved.data(), moved.size()));
  EXPECT_FALSE(is_c3d(c3d.data(), 511));
  EXPECT_TRUE(starts_like_c3d(moved.data(), moved.size()));
  EXPECT_FALSE(starts_like_c3d(tsv.data(), tsv.size()));
  EXPECT_FALSE(starts_like_c3d("AP\tB\n", 5));
  // A PNG's and a PDF's second byte is 0x50 too, and they hold NUL bytes: their signatures are
  // not a C3D's (the text reader then names them).
  const char png[] = "\x89PNG\r\n\x1a\n\0\0\0\rIHDR";
  EXPECT_FALSE(starts_like_c3d(png, sizeof png - 1));
  const char pdf[] = "%PDF-1.4\n%\xe2\xe3\0\n";
  EXPECT_FALSE(starts_like_c3d(pdf, sizeof pdf - 1));
}

TEST(C3dMalformed, ShortAndForeignFilesAreErrors) {
  const C3dResult empty = parse_bytes("");
  EXPECT_EQ(empty.error.code, ErrorCode::kCorrupt);
  EXPECT_NE(empty.error.message.find("0 bytes"), std::string::npos) << empty.error.message;
  const C3dResult text = parse_bytes("NO_OF_FRAMES\t2\n" + std::string(600, 'x'));
  EXPECT_EQ(text.error.code, ErrorCode::kWrongFormat);
  EXPECT_EQ(text.error.offset, 1u);
}

TEST(C3dMalformed, AParameterBlockOutsideTheFile) {
  std::string b = sample();
  b[0] = static_cast<char>(200);
  const C3dResult r = parse_bytes(b);
  EXPECT_EQ(r.error.code, ErrorCode::kCorrupt);
  EXPECT_NE(r.error.message.find("block 200"), std::string::npos) << r.error.message;
}

TEST(C3dMalformed, AnUnknownProcessorType) {
  std::string b = sample();
  b[512 + 3] = 90;
  const C3dResult r = parse_bytes(b);
  EXPECT_EQ(r.error.code, ErrorCode::kCorrupt);
  EXPECT_EQ(r.error.offset, 515u);
  EXPECT_NE(r.error.message.find("90"), std::string::npos) << r.error.message;
}

TEST(C3dMalformed, DataThatStartsPastTheEnd) {
  std::string b = sample();
  b[16] = 0x00;  // header word 9, little-endian: block 0x7F00
  b[17] = 0x7F;
  const C3dResult r = parse_bytes(b);
  EXPECT_EQ(r.error.code, ErrorCode::kCorrupt);
  EXPECT_EQ(r.error.offset, 16u);
  EXPECT_NE(r.error.message.find("past the end of the file"), std::string::npos) << r.error.message;
}

// The header claims 65535 frames of a file that holds 20 (and the ROTATION blocks after them):
// as many frames as the bytes after the data's start hold, and a warning.
TEST(C3dMalformed, AFrameCountLargerThanTheFileIsCutToIt) {
  std::string b = sample();
  b[8] = static_cast<char>(0xFF);
  b[9] = static_cast<char>(0xFF);
  const C3dResult r = parse_bytes(b);
  ASSERT_FALSE(r.error) << r.error.message;
  const size_t frame_bytes = (3 * 4 + 21 * 4) * 2;
  EXPECT_EQ(r.c3d.points.frame_count(), (b.size() - 5 * 512) / frame_bytes);
  EXPECT_GE(r.c3d.points.frame_count(), 20u);
  ASSERT_FALSE(r.c3d.points.warnings.empty());
  EXPECT_EQ(r.c3d.points.warnings.front().code, WarningCode::kTruncatedRow);
}

// Found by the fuzzer: a last frame before the first gave captures without frames.
TEST(C3dMalformed, AFileWithoutFramesIsAnError) {
  std::string b = sample();
  b[8] = 0;  // last frame 0, before the first (1)
  b[9] = 0;
  const C3dResult r = parse_bytes(b);
  EXPECT_EQ(r.error.code, ErrorCode::kNoData);
  EXPECT_NE(r.error.message.find("holds no frames"), std::string::npos) << r.error.message;
}

// Found by the fuzzer (the harness wanted point frames wherever there were analog channels): a
// header that claims 52,995 points, so no frame of them fits the file, while the ROTATION frames
// lie within it. The rotations are read; the points and the analog channels have no frames, each
// array as long as its capture's frames, and the cut is said.
TEST(C3dMalformed, PointsCutToNothingWhileTheRotationsFit) {
  std::string b = sample();
  b[2] = static_cast<char>(52995 & 0xFF);  // the header's point count
  b[3] = static_cast<char>(52995 >> 8);
  const C3dResult r = parse_bytes(b);
  ASSERT_FALSE(r.error) << r.error.message;
  expect_sound(r, "52995 points");
  EXPECT_EQ(r.c3d.points.frame_count(), 0u);
  EXPECT_EQ(r.c3d.points.markers.size(), 52995u);
  EXPECT_EQ(r.c3d.analog.frame_count(), 0u);
  EXPECT_EQ(r.c3d.analog.channels.size(), 21u);
  EXPECT_EQ(r.c3d.bodies.frame_count(), 20u);
  bool cut = false;
  for (const Warning& w : r.c3d.points.warnings) cut = cut || w.code == WarningCode::kTruncatedRow;
  EXPECT_TRUE(cut);
}

TEST(C3dMalformed, ArraysLargerThanAllowedAreRefusedWithTheNumber) {
  C3dOptions o;
  o.max_bytes = 1000;
  const C3dResult r = parse_bytes(sample(), o);
  EXPECT_EQ(r.error.code, ErrorCode::kTooLarge);
  EXPECT_NE(r.error.message.find("20 frames of 3 points and 21 analog channels"), std::string::npos)
      << r.error.message;
}

TEST(C3dMalformed, EveryCutGivesAResultOrAnError) {
  for (const char* name : {"generated/gen-intel-int.c3d", "generated/gen-dec-float.c3d", "sample_10/TYPE-4.C3D"}) {
    const std::string b = read_file(data_path(std::string("c3d/") + name));
    for (size_t n = 0; n < b.size(); n += n < 2048 ? 1 : 97) {
      expect_sound(parse_bytes(b.substr(0, n)), std::string(name) + " cut at " + std::to_string(n));
    }
  }
}

TEST(C3dMalformed, CorruptedBytesGiveAResultOrAnError) {
  const std::string original = sample();
  std::mt19937 rng(29);
  for (int round = 0; round < 3000; ++round) {
    std::string b = original;
    const int edits = 1 + round % 8;
    for (int k = 0; k < edits; ++k) {
      // Mostly the header and parameter section, where the sizes are.
      const size_t at = rng() % (round % 4 == 0 ? b.size() : 2048);
      b[at] = static_cast<char>(rng());
    }
    expect_sound(parse_bytes(b), "round " + std::to_string(round));
  }
}

// The fuzzer's kept corpus (tests/fuzz/corpus/c3d, merged by scripts/fuzz.sh --grow): each input
// a result or an error with a sentence, in every test run, not only under the fuzzer.
TEST(C3dMalformed, TheFuzzCorpusGivesAResultOrAnError) {
  const std::filesystem::path dir = data_path("../fuzz/corpus/c3d");
  size_t inputs = 0, read = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string b = read_file(entry.path().string());
    const C3dResult r = parse_bytes(b);
    expect_sound(r, entry.path().filename().string());
    ++inputs;
    read += r.error ? 0 : 1;
  }
  EXPECT_GE(inputs, 300u);
  EXPECT_GT(read, 0u);  // some inputs read as C3D, not all refused
}

}  // namespace
}  // namespace sixdof::test
