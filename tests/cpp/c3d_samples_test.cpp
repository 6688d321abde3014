// c3d.org's sample files (tests/data/c3d, with their readmes): the same trial in every processor
// type and storage must read the same, and the counts and rates the readmes state.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "sixdof/c3d.h"
#include "test_util.h"

namespace sixdof::test {
namespace {

C3d read_c3d(const std::string& rel) {
  const std::string bytes = read_file(data_path("c3d/" + rel));
  EXPECT_TRUE(is_c3d(bytes.data(), bytes.size())) << rel;
  C3dResult r = parse_c3d(bytes.data(), bytes.size());
  EXPECT_FALSE(r.error) << rel << ": " << r.error.message;
  return std::move(r.c3d);
}

// Exactly equal, NaN equal to NaN.
bool same(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

// Equal to the precision of a float: a REAL file holds each integer file's value x scale
// rounded to 24 bits.
bool close(double a, double b, double scale) {
  return (std::isnan(a) && std::isnan(b)) || std::fabs(a - b) <= 1e-6 * std::fabs(a) + 1e-6 * scale;
}

template <typename Eq>
void expect_same_data(const C3d& a, const C3d& b, const std::string& what, Eq eq) {
  ASSERT_EQ(a.points.markers.size(), b.points.markers.size()) << what;
  ASSERT_EQ(a.points.frame_count(), b.points.frame_count()) << what;
  size_t compared = 0;
  for (size_t m = 0; m < a.points.markers.size(); ++m) {
    const Marker& x = a.points.markers[m];
    const Marker& y = b.points.markers[m];
    EXPECT_EQ(x.name, y.name) << what;
    EXPECT_EQ(x.tracked, y.tracked) << what << " " << x.name;
    for (size_t i = 0; i < x.x.size(); ++i) {
      ASSERT_TRUE(eq(x.x[i], y.x[i]) && eq(x.y[i], y.y[i]) && eq(x.z[i], y.z[i]))
          << what << " " << x.name << " frame " << i << ": " << x.x[i] << " " << y.x[i];
      ++compared;
    }
  }
  ASSERT_EQ(a.analog.channels.size(), b.analog.channels.size()) << what;
  for (size_t c = 0; c < a.analog.channels.size(); ++c) {
    const Channel& x = a.analog.channels[c];
    const Channel& y = b.analog.channels[c];
    EXPECT_EQ(x.name, y.name);
    ASSERT_EQ(x.values.size(), y.values.size());
    for (size_t i = 0; i < x.values.size(); ++i) {
      ASSERT_TRUE(eq(x.values[i], y.values[i])) << what << " " << x.name << " sample " << i << ": " << x.values[i]
                                                << " " << y.values[i];
      ++compared;
    }
  }
  EXPECT_GT(compared, 1000u) << what;
  // sample_02's dec_int has 8 header events where the others have 9 (its last, EOF, is blank).
  const size_t events = std::min(a.points.events.size(), b.points.events.size());
  EXPECT_GE(events, 3u) << what;
  EXPECT_LE(std::max(a.points.events.size(), b.points.events.size()), events + 1) << what;
  for (size_t e = 0; e < events; ++e) {
    EXPECT_EQ(a.points.events[e].name, b.points.events[e].name);
    EXPECT_EQ(a.points.events[e].time, b.points.events[e].time);
  }
}

struct Variants {
  const char* folder;
  const char* intel_int;
  const char* dec_int;
  const char* mips_int;
  const char* intel_real;
  const char* dec_real;
  const char* mips_real;
  // Counts of POINT:SCALE by which the integer files may differ: sample_02's pc_int and sgi_int
  // differ from dec_int (which equals the REAL files) by one count in 58 values, rounded apart
  // when they were made.
  int counts;
};

class SixVariants : public ::testing::TestWithParam<Variants> {};

TEST_P(SixVariants, EveryProcessorTypeReadsTheSameValues) {
  const Variants v = GetParam();
  const std::string f = std::string(v.folder) + "/";
  const C3d pi = read_c3d(f + v.intel_int), vi = read_c3d(f + v.dec_int), si = read_c3d(f + v.mips_int);
  const C3d pr = read_c3d(f + v.intel_real), vr = read_c3d(f + v.dec_real), sr = read_c3d(f + v.mips_real);
  const double scale = std::fabs(std::stod(pi.points.metadata.find("POINT:SCALE")->values[0]));
  const auto counts = [&](double a, double b) { return same(a, b) || std::fabs(a - b) <= v.counts * scale * 1.0001; };
  const auto floats = [&](double a, double b) { return close(a, b, scale); };
  expect_same_data(pi, si, "Intel int vs MIPS int", same);
  expect_same_data(pi, vi, "Intel int vs DEC int", counts);
  expect_same_data(pr, vr, "Intel real vs DEC real", same);
  expect_same_data(pr, sr, "Intel real vs MIPS real", same);
  expect_same_data(vi, vr, "DEC int vs DEC real", floats);
  expect_same_data(pi, pr, "Intel int vs Intel real", [&](double a, double b) { return floats(a, b) || counts(a, b); });
  EXPECT_EQ(pi.points.metadata.find("C3D_STORAGE")->values[0], "integer");
  EXPECT_EQ(pr.points.metadata.find("C3D_STORAGE")->values[0], "float");
  EXPECT_EQ(vi.points.metadata.find("C3D_PROCESSOR")->values[0], "DEC");
  EXPECT_EQ(si.points.metadata.find("C3D_PROCESSOR")->values[0], "MIPS");
  EXPECT_EQ(pi.points.metadata.find("C3D_PROCESSOR")->values[0], "Intel");
}

INSTANTIATE_TEST_SUITE_P(C3dOrg, SixVariants,
                         ::testing::Values(Variants{"sample_01", "Eb015pi.c3d", "Eb015vi.c3d", "Eb015si.c3d",
                                                    "Eb015pr.c3d", "Eb015vr.c3d", "Eb015sr.c3d", 0},
                                           Variants{"sample_02", "pc_int.c3d", "dec_int.c3d", "sgi_int.c3d",
                                                    "pc_real.c3d", "dec_real.c3d", "sgi_real.c3d", 1}));

// The readmes' tables: markers, analog channels, first and last frame, rates.
TEST(C3dSamples, CountsAndRatesAsTheReadmesState) {
  struct Row {
    const char* file;
    size_t markers, channels, frames;
    double rate, analog_rate;
  };
  const Row rows[] = {
      {"sample_01/Eb015pi.c3d", 26, 16, 450, 50, 200},  {"sample_02/pc_real.c3d", 36, 16, 89, 50, 200},
      {"sample_08/TESTDPI.c3d", 26, 16, 450, 50, 200},  {"sample_10/TYPE-2.C3D", 13, 6, 199, 60, 1200},
      {"sample_10/TYPE-4.C3D", 13, 6, 199, 60, 1200},
  };
  for (const Row& row : rows) {
    const C3d c = read_c3d(row.file);
    EXPECT_EQ(c.points.markers.size(), row.markers) << row.file;
    EXPECT_EQ(c.points.frame_count(), row.frames) << row.file;
    EXPECT_EQ(c.points.frame.front(), 1) << row.file;
    EXPECT_EQ(c.points.frame.back(), static_cast<int32_t>(row.frames)) << row.file;
    EXPECT_EQ(c.points.metadata.frequency, row.rate) << row.file;
    EXPECT_EQ(c.analog.channels.size(), row.channels) << row.file;
    EXPECT_EQ(c.analog.metadata.frequency, row.analog_rate) << row.file;
    EXPECT_EQ(c.analog.frame_count(), row.frames * static_cast<size_t>(row.analog_rate / row.rate)) << row.file;
    EXPECT_EQ(c.points.time.back(), (row.frames - 1) / row.rate) << row.file;
  }
}

// sample_08: the parameter section at block 7 and the data at block 20 (extra blocks around the
// parameters): the header's pointers, not a fixed layout, say where they are.
TEST(C3dSamples, TheHeadersPointersPlaceTheSections) {
  const C3d moved = read_c3d("sample_08/TESTDPI.c3d");
  const C3d plain = read_c3d("sample_01/Eb015pi.c3d");
  expect_same_data(plain, moved, "EB015PI vs TESTDPI", same);
}

TEST(C3dSamples, LabelsAndHeaderEvents) {
  const C3d c = read_c3d("sample_01/Eb015pi.c3d");
  EXPECT_EQ(c.points.markers.front().name, "RFT1");
  EXPECT_EQ(c.points.markers.back().name, "pv4");
  ASSERT_EQ(c.points.events.size(), 3u);
  EXPECT_EQ(c.points.events[1].name, "RHS");
  EXPECT_EQ(c.points.events[1].time, 5.4);
  EXPECT_EQ(c.points.events[1].frame, 271);
  // 30 frames of LFT1 are gaps (residual word -1).
  EXPECT_EQ(count_tracked(c.points.markers[3].tracked), 420u);
  EXPECT_TRUE(std::isnan(c.points.markers[3].x[std::find(c.points.markers[3].tracked.begin(),
                                                          c.points.markers[3].tracked.end(), 0) -
                                                c.points.markers[3].tracked.begin()]));
}

// sample_10: one AMTI plate described as type 2 (the sensitivity matrix's diagonal) and as type 4
// (the whole CAL_MATRIX): the same raw counts in both, forces from them that agree to within the
// cross-talk and sensitivity the full matrix corrects, on the plate, with the COP inside it.
TEST(C3dSamples, TypeTwoAndTypeFourPlatesHoldTheSameRecording) {
  const C3d t2 = read_c3d("sample_10/TYPE-2.C3D");
  const C3d t4 = read_c3d("sample_10/TYPE-4.C3D");
  ASSERT_EQ(t2.plates.size(), 1u);
  ASSERT_EQ(t4.plates.size(), 1u);
  const Capture& a = t2.plates[0];
  const Capture& b = t4.plates[0];
  ASSERT_EQ(a.frame_count(), 3980u);
  ASSERT_EQ(b.frame_count(), 3980u);
  EXPECT_EQ(a.force_plates[0].coordinates, PlateCoordinates::kLab);
  EXPECT_EQ(a.force_plates[0].corners[1][0], 0);
  EXPECT_EQ(a.force_plates[0].corners[0][0], 464);
  // The raw counts: value / SCALE + OFFSET, the same in both files.
  const auto counts = [](const C3d& c, size_t ch, size_t i) {
    const double scale = std::stod(c.analog.metadata.find("ANALOG:SCALE")->values[ch]);
    return std::lround(c.analog.channels[ch].values[i] / scale + 2047);
  };
  for (size_t ch = 0; ch < 6; ++ch) {
    for (size_t i = 0; i < 3980; i += 7) ASSERT_EQ(counts(t2, ch, i), counts(t4, ch, i)) << ch << " " << i;
  }
  const auto peak = [](const Capture& c, int channel) {
    double m = 0;
    for (double v : c.channels[channel].values) m = std::fmax(m, std::fabs(v));
    return m;
  };
  EXPECT_NEAR(peak(a, 2), peak(b, 2), 0.05 * peak(a, 2));
  EXPECT_GT(peak(a, 2), 300);
  for (const Capture* c : {&a, &b}) {
    size_t loaded = 0;
    for (size_t i = 0; i < c->frame_count(); ++i) {
      const double x = c->channels[6].values[i], y = c->channels[7].values[i];
      if (std::isnan(x)) continue;
      ++loaded;
      EXPECT_TRUE(x > -20 && x < 484 && y > -20 && y < 528) << i << ": " << x << " " << y;
    }
    EXPECT_GT(loaded, 500u);
  }
}

}  // namespace
}  // namespace sixdof::test
