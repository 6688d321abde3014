// Property: parsing in chunks of any size gives the same capture as one call.
#include <gtest/gtest.h>

#include <dirent.h>

#include <random>

#include "synth.h"
#include "test_util.h"

namespace sixdof::test {
namespace {

std::vector<std::string> files_in(const std::string& dir) {
  std::vector<std::string> out;
  if (DIR* d = opendir(data_path(dir).c_str())) {
    while (dirent* e = readdir(d)) {
      const std::string n = e->d_name;
      if (n.size() > 4 && n.substr(n.size() - 4) == ".tsv") out.push_back(dir + "/" + n);
    }
    closedir(d);
  }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(Chunks, EveryFixtureAndSampleInEveryChunkSize) {
  std::vector<std::string> files = files_in("fixtures");
  for (const std::string& f : files_in("samples")) files.push_back(f);
  for (const std::string& f : files_in("malformed")) files.push_back(f);
  ASSERT_GT(files.size(), 30u);
  std::mt19937 rng(1);
  for (const std::string& f : files) {
    SCOPED_TRACE(f);
    const std::string text = read_file(data_path(f));
    const ParseResult whole = parse_string(text);
    std::vector<std::vector<size_t>> plans = {{1}, {2}, {3}, {7}, {16}, {17}, {4096}, {1, 15, 2}};
    for (int k = 0; k < 4; ++k) {
      std::vector<size_t> random;
      for (int j = 0; j < 32; ++j) random.push_back(1 + rng() % 300);
      plans.push_back(random);
    }
    for (const auto& plan : plans) {
      const ParseResult part = parse_chunked(text, plan);
      ASSERT_EQ(static_cast<bool>(part.error), static_cast<bool>(whole.error)) << plan[0];
      if (whole.error) {
        EXPECT_EQ(part.error.code, whole.error.code);
        EXPECT_EQ(part.error.line, whole.error.line);
        EXPECT_EQ(part.error.column, whole.error.column);
        EXPECT_EQ(part.error.offset, whole.error.offset);
        EXPECT_EQ(part.error.message, whole.error.message);
      } else {
        ASSERT_TRUE(same_capture(part.capture, whole.capture)) << "chunk plan starting " << plan[0];
      }
    }
  }
}

// Appends every array of block to acc's (same layout: same kind, bodies, markers, channels).
template <typename T>
void append(Array<T>& acc, const Array<T>& block) {
  for (const T& v : block) acc.push_back(v);
}

void append(Capture& acc, const Capture& block) {
  append(acc.frame, block.frame);
  append(acc.time, block.time);
  for (size_t i = 0; i < block.bodies.size(); ++i) {
    Body& a = acc.bodies[i];
    const Body& b = block.bodies[i];
    for (auto [x, y] : {std::pair{&a.x, &b.x}, {&a.y, &b.y}, {&a.z, &b.z}, {&a.residual, &b.residual},
                        {&a.angles[0], &b.angles[0]}, {&a.angles[1], &b.angles[1]},
                        {&a.angles[2], &b.angles[2]}, {&a.rotation, &b.rotation}}) {
      append(*x, *y);
    }
    append(a.tracked, b.tracked);
  }
  for (size_t i = 0; i < block.markers.size(); ++i) {
    Marker& a = acc.markers[i];
    const Marker& b = block.markers[i];
    append(a.x, b.x);
    append(a.y, b.y);
    append(a.z, b.z);
    append(a.tracked, b.tracked);
    append(a.type, b.type);
  }
  for (size_t i = 0; i < block.channels.size(); ++i) append(acc.channels[i].values, block.channels[i].values);
  for (size_t i = 0; i < block.segments.size(); ++i) {
    Segment& a = acc.segments[i];
    const Segment& b = block.segments[i];
    for (auto [x, y] : {std::pair{&a.x, &b.x}, {&a.y, &b.y}, {&a.z, &b.z}, {&a.quaternion, &b.quaternion}}) {
      append(*x, *y);
    }
    append(a.tracked, b.tracked);
  }
}

// Takes the rows out in blocks at random points while feeding random chunks; the blocks, then
// the final capture's own rows, must join to exactly the one-call capture, and errors must not
// change.
TEST(Chunks, RowsTakenInBlocksJoinToTheWholeCapture) {
  std::vector<std::string> files = files_in("fixtures");
  for (const std::string& f : files_in("samples")) files.push_back(f);
  for (const std::string& f : files_in("malformed")) files.push_back(f);
  for (const std::string& f : files_in("measurement")) files.push_back(f);
  std::mt19937 rng(7);
  for (const std::string& f : files) {
    SCOPED_TRACE(f);
    const std::string text = read_file(data_path(f));
    const ParseResult whole = parse_string(text);
    for (int round = 0; round < 3; ++round) {
      Reader reader;
      std::vector<Capture> blocks;
      bool ok = true;
      for (size_t at = 0; at < text.size() && ok;) {
        // Round 0 feeds chunks of 1-40 bytes over the header and the first rows (64 KiB), where
        // a line or a field split anywhere must read the same; past them, as rounds 1 and 2
        // do, chunks of up to 3,000 (tiny chunks over a 2.8 MB sample took 100 s under ASan and
        // split nothing the first 64 KiB do not).
        const size_t most = round == 0 && at < 65536 ? 40 : 3000;
        const size_t n = std::min<size_t>(text.size() - at, 1 + rng() % most);
        ok = reader.feed(text.data() + at, n);
        at += n;
        if (rng() % 2) blocks.push_back(reader.take_rows());
      }
      ok = ok && reader.finish();
      ASSERT_EQ(ok, !whole.error);
      if (!ok) {
        EXPECT_EQ(reader.error().code, whole.error.code);
        EXPECT_EQ(reader.error().line, whole.error.line);
        EXPECT_EQ(reader.error().column, whole.error.column);
        EXPECT_EQ(reader.error().message, whole.error.message);
        continue;
      }
      EXPECT_EQ(reader.rows_read(), whole.capture.frame_count());
      EXPECT_EQ(reader.take_rows().frame_count(), 0u);  // after finish() the rows are take()'s
      Capture last = reader.take();
      Capture joined = last;
      for (Body& b : joined.bodies) b = Body{b.name, b.angle_names, {}, {}, {}, {}, {}, {}, {}};
      for (Marker& m : joined.markers) m = Marker{m.name, {}, {}, {}, {}, m.has_type, {}};
      for (Channel& c : joined.channels) c.values = {};
      for (Segment& s : joined.segments) s = Segment{s.name, {}, {}, {}, {}, {}};
      joined.frame = {};
      joined.time = {};
      for (const Capture& b : blocks) {
        if (b.frame_count() == 0) continue;
        ASSERT_EQ(b.kind, whole.capture.kind);
        ASSERT_EQ(b.bodies.size(), joined.bodies.size());
        ASSERT_EQ(b.markers.size(), joined.markers.size());
        ASSERT_EQ(b.channels.size(), joined.channels.size());
        ASSERT_EQ(b.segments.size(), joined.segments.size());
        append(joined, b);
      }
      append(joined, last);
      EXPECT_TRUE(same_capture(joined, whole.capture)) << "round " << round << ", " << blocks.size() << " blocks";
    }
  }
}

TEST(Chunks, CrLfSplitBetweenCrAndLf) {
  const std::string text = "NO_OF_MARKERS\t1\r\nDATA_INCLUDED\t3D\r\nMARKER_NAMES\tA\r\nFrame\tTime\tA X\tA Y\tA Z\r\n"
                           "1\t0\t1.5\t2.5\t3.5\r\n2\t0.01\t1.5\t2.5\t3.5\r\n";
  const ParseResult whole = parse_string(text);
  ASSERT_FALSE(whole.error);
  for (size_t cut = 1; cut < text.size(); ++cut) {
    Reader reader;
    ASSERT_TRUE(reader.feed(text.data(), cut));
    ASSERT_TRUE(reader.feed(text.data() + cut, text.size() - cut));
    ASSERT_TRUE(reader.finish()) << cut << ": " << reader.error().message;
    EXPECT_TRUE(same_capture(reader.take(), whole.capture)) << cut;
  }
}

TEST(Chunks, ALargeSyntheticFileStreamedInMegabytes) {
  cli::SynthOptions o;
  o.bodies = 3;
  o.target_bytes = 3u << 20;
  const std::string text = cli::synth_6d_string(o);
  const ParseResult whole = parse_string(text);
  ASSERT_FALSE(whole.error) << whole.error.message;
  EXPECT_GT(whole.capture.frame_count(), 5000u);
  // The header announces the rows that follow: a synthetic file opens without a warning.
  EXPECT_EQ(whole.capture.metadata.frames, static_cast<int64_t>(whole.capture.frame_count()));
  EXPECT_TRUE(whole.capture.warnings.empty()) << whole.capture.warnings.front().message;
  EXPECT_TRUE(same_capture(parse_chunked(text, {1 << 20}).capture, whole.capture));
  EXPECT_TRUE(same_capture(parse_chunked(text, {4093, 65521}).capture, whole.capture));
}

TEST(Chunks, ASizeHintChangesNothingButTheAllocations) {
  cli::SynthOptions o;
  o.bodies = 2;
  o.target_bytes = 1u << 20;
  const std::string text = cli::synth_6d_string(o);
  const ParseResult plain = parse_string(text);
  ASSERT_FALSE(plain.error);
  for (uint64_t hint : {uint64_t{text.size()}, uint64_t{text.size() / 3}, uint64_t{text.size() * 5}, uint64_t{1}}) {
    ReaderOptions options;
    options.size_hint = hint;
    const ParseResult r = parse_chunked(text, {65536}, options);
    ASSERT_FALSE(r.error) << hint;
    EXPECT_TRUE(same_capture(r.capture, plain.capture)) << hint;
    // The arrays give back what the hint reserved beyond the rows read.
    EXPECT_EQ(r.capture.bodies[0].x.capacity(), r.capture.frame_count()) << hint;
  }
}

}  // namespace
}  // namespace sixdof::test
