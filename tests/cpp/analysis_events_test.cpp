// Events and cycles (events.h): what names say, contacts in a plate's force against a plain
// search in numpy (golden data) and against the real running trial's force columns, cycles, and
// series over 0-100 % of a cycle against numpy.interp.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sixdof/events.h"
#include "test_util.h"

namespace sixdof::analysis {
namespace {

nlohmann::json golden() { return nlohmann::json::parse(test::read_file(test::data_path("golden/analysis/events.json"))); }

TEST(AnalysisEvents, NamesSayStrikeOrOffAndTheSide) {
  struct Case {
    const char* name;
    EventRole role;
    EventContext context;
  };
  using R = EventRole;
  using C = EventContext;
  for (const Case& c : std::vector<Case>{{"RHS", R::kContact, C::kRight},
                                         {"LTO", R::kOff, C::kLeft},
                                         {"Right Foot Strike", R::kContact, C::kRight},
                                         {"Left Foot Off", R::kOff, C::kLeft},
                                         {"L_FO", R::kOff, C::kLeft},
                                         {"RFS", R::kContact, C::kRight},
                                         {"l heel strike", R::kContact, C::kLeft},
                                         {"Foot Strike", R::kContact, C::kGeneral},
                                         {"Toe Off", R::kOff, C::kGeneral},
                                         {"Right_Foot_Contact", R::kContact, C::kRight},
                                         {"Lap", R::kOther, C::kGeneral},
                                         {"Run", R::kOther, C::kGeneral},
                                         {"Left turn", R::kOther, C::kLeft},
                                         {"R_peak", R::kOther, C::kRight},
                                         {"start", R::kOther, C::kGeneral}}) {
    const EventMeaning m = event_meaning(c.name);
    EXPECT_EQ(m.role, c.role) << c.name;
    EXPECT_EQ(m.context, c.context) << c.name;
  }
  EXPECT_EQ(event_name(R::kContact, C::kRight), "Right Foot Strike");
  EXPECT_EQ(event_name(R::kOff, C::kGeneral), "Foot Off");
  // What detection names, read back, says the same.
  for (C c : {C::kLeft, C::kRight, C::kGeneral}) {
    for (R r : {R::kContact, R::kOff}) {
      const EventMeaning m = event_meaning(event_name(r, c));
      EXPECT_EQ(m.role, r);
      EXPECT_EQ(m.context, c);
    }
  }
}

// An offset of -55 N, loads read negative, a 20 ms spike and a 30 ms dip: the contacts numpy's
// plain search finds, knowing the offset; detect_contacts finds the offset and the sign itself.
TEST(AnalysisEvents, ContactsInAPlatesForceAreNumpysPlainSearch) {
  const nlohmann::json g = golden();
  const std::vector<double> f = g["force"];
  std::vector<double> t(f.size());
  for (size_t k = 0; k < t.size(); ++k) t[k] = static_cast<double>(k) / g["fs"].get<double>();
  const Contacts c = detect_contacts(f.data(), t.data(), f.size());
  EXPECT_TRUE(c.error.empty()) << c.error;
  EXPECT_EQ(c.sign, -1);
  EXPECT_NEAR(c.unloaded, -55, 1.0);
  ASSERT_EQ(c.contacts.size(), g["contacts"].size());
  for (size_t i = 0; i < c.contacts.size(); ++i) {
    EXPECT_EQ(c.contacts[i].on, g["contacts"][i][0].get<size_t>()) << i;
    EXPECT_EQ(c.contacts[i].off, g["contacts"][i][1].get<size_t>()) << i;
  }
  // The same force read positive, with another offset: the same contacts.
  std::vector<double> flipped(f.size());
  for (size_t k = 0; k < f.size(); ++k) flipped[k] = 12 - (f[k] + 55);
  const Contacts p = detect_contacts(flipped.data(), t.data(), f.size());
  EXPECT_EQ(p.sign, 1);
  ASSERT_EQ(p.contacts.size(), c.contacts.size());
  for (size_t i = 0; i < c.contacts.size(); ++i) EXPECT_EQ(p.contacts[i].on, c.contacts[i].on);
  // A threshold above every load: a sentence, no contacts.
  ContactOptions high;
  high.threshold = 5000;
  const Contacts none = detect_contacts(f.data(), t.data(), f.size(), high);
  EXPECT_TRUE(none.contacts.empty());
  EXPECT_NE(none.error.find("threshold of 5000 N"), std::string::npos) << none.error;
}

Capture sample(const std::string& name) {
  ParseResult r = test::parse_file("samples/" + name);
  EXPECT_FALSE(r.error) << name << ": " << r.error.message;
  return std::move(r.capture);
}

// The real running trial: the runner is on the Right plate (_f_2, loads read negative, to
// 1950 N); the Left plate (_f_1) carries no foot, only up to 70 N of vibration. Every contact on
// the loaded plate starts where its own Force_Z column first rises 20 N above its unloaded level;
// the feet are told apart by the heel and toe markers over the centre of pressure, so strikes
// alternate left and right; and the strides take what running strides take.
TEST(AnalysisEvents, TheRunningTrialsContactsAreItsForceColumns) {
  const Capture markers = sample("qtm-running-JDX_S999_run_0021.tsv");
  const Capture left = sample("qtm-running-JDX_S999_run_0021_f_1.tsv");
  std::vector<std::string> warnings;
  EXPECT_TRUE(plate_events(left, &markers, {}, &warnings).empty());
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("The plate 'Left': No load exceeds"), std::string::npos) << warnings[0];

  const Capture force = sample("qtm-running-JDX_S999_run_0021_f_2.tsv");
  ASSERT_EQ(force.force_plates.size(), 1u);
  const Array<double>& fz = force.channels[force.force_plates[0].force[2]].values;
  const size_t n = force.frame_count();
  const Contacts c = detect_contacts(fz.data(), force.time.data(), n);
  EXPECT_EQ(c.sign, -1);
  ASSERT_GE(c.contacts.size(), 20u);  // 10 s of running: both feet, about 2.8 steps a second
  for (const Contact& k : c.contacts) {
    ASSERT_GT(k.on, 0u);
    EXPECT_GT(c.sign * (fz[k.on] - c.unloaded), 20) << "sample " << k.on;
    EXPECT_LE(c.sign * (fz[k.on - 1] - c.unloaded), 20) << "sample " << k.on;
    const double stance = force.time[k.off < n ? k.off : n - 1] - force.time[k.on];
    EXPECT_GT(stance, 0.12);  // running: a quarter of a second or so on the ground
    EXPECT_LT(stance, 0.5);
  }
  warnings.clear();
  const std::vector<GaitEvent> events = plate_events(force, &markers, {}, &warnings);
  EXPECT_TRUE(warnings.empty());
  ASSERT_EQ(events.size(), 2 * c.contacts.size() - (c.contacts.back().off >= n ? 1 : 0));
  EventContext last = EventContext::kGeneral;
  size_t strikes = 0;
  for (const GaitEvent& e : events) {
    EXPECT_EQ(e.source, EventSource::kDetected);
    EXPECT_NE(e.context, EventContext::kGeneral) << e.name << " at " << e.time;
    if (event_meaning(e.name).role != EventRole::kContact) continue;
    EXPECT_NE(e.context, last) << "two strikes of one foot in a row at " << e.time;
    last = e.context;
    ++strikes;
  }
  EXPECT_EQ(strikes, c.contacts.size());
  const Cycles right = find_cycles(events, "Right Foot Strike", "Right Foot Off");
  ASSERT_TRUE(right.error.empty()) << right.error;
  ASSERT_GE(right.cycles.size(), 8u);
  for (const Cycle& cy : right.cycles) {
    EXPECT_GT(cy.end - cy.start, 0.5);  // a running stride, strike to strike of one foot
    EXPECT_LT(cy.end - cy.start, 1.0);
    ASSERT_GT(cy.middle, cy.start);
    const double stance = (cy.middle - cy.start) / (cy.end - cy.start);
    EXPECT_GT(stance, 0.2);
    EXPECT_LT(stance, 0.5);  // running: under half the stride on the ground
  }
}

// The walk_01 measurement's plates write local coordinates: COP from the plate's centre in plate
// axes, whose y is the lab's -Y. Compared with the lab's foot markers as they stand, the left foot
// on plate 1 was taken for the right. In lab axes (the corners' frame) each plate's foot is the
// one the file's own events name: LHS at 0.10 s on plate 1, RHS at 0.60 s on plate 2.
TEST(AnalysisEvents, ALocalPlatesCentreOfPressureIsTakenToTheLabBeforeTheFeet) {
  const auto measurement = [](const std::string& name) {
    ParseResult r = test::parse_file("measurement/" + name);
    EXPECT_FALSE(r.error) << name << ": " << r.error.message;
    return std::move(r.capture);
  };
  const Capture markers = measurement("walk_01.tsv");
  const Capture plate1 = measurement("walk_01_f_1.tsv"), plate2 = measurement("walk_01_f_2.tsv");
  ASSERT_EQ(plate1.force_plates.size(), 1u);
  ASSERT_EQ(plate1.force_plates[0].coordinates, PlateCoordinates::kLocal);
  const CopFrame f = cop_frame(plate1.force_plates[0]);
  ASSERT_TRUE(f.known);
  EXPECT_NEAR(f.origin[0], 300, 1e-9);  // the plate's centre (300, 0, 0), its y the lab's -Y
  EXPECT_NEAR(f.y[1], -1, 1e-12);
  std::vector<std::string> warnings;
  const std::vector<GaitEvent> one = plate_events(plate1, &markers, {}, &warnings);
  const std::vector<GaitEvent> two = plate_events(plate2, &markers, {}, &warnings);
  EXPECT_TRUE(warnings.empty());
  ASSERT_FALSE(one.empty());
  ASSERT_FALSE(two.empty());
  EXPECT_EQ(one[0].name, "Left Foot Strike");
  EXPECT_NEAR(one[0].time, 0.10, 0.01);
  EXPECT_EQ(two[0].name, "Right Foot Strike");
  EXPECT_NEAR(two[0].time, 0.60, 0.01);

  // Local data whose corners give no axes: the side is not guessed from the markers.
  ForcePlate bare = plate1.force_plates[0];
  for (auto& c : bare.corners) c.fill(std::nan(""));
  EXPECT_FALSE(cop_frame(bare).known);
  bare.coordinates = PlateCoordinates::kLab;
  EXPECT_TRUE(cop_frame(bare).known);  // lab data needs no corners
}

TEST(AnalysisEvents, CyclesSayWhyThereAreNone) {
  std::vector<GaitEvent> events;
  EXPECT_EQ(find_cycles(events, "Right Foot Strike").error, "No event is named 'Right Foot Strike': no cycles.");
  GaitEvent e;
  e.name = "Right Foot Strike";
  e.context = EventContext::kRight;
  e.time = 1;
  events.push_back(e);
  EXPECT_NE(find_cycles(events, "Right Foot Strike").error.find("Only one event"), std::string::npos);
  e.time = 2.1;
  events.push_back(e);
  const Cycles c = find_cycles(events, "Right Foot Strike");
  ASSERT_EQ(c.cycles.size(), 1u);
  EXPECT_EQ(c.cycles[0].start, 1);
  EXPECT_EQ(c.cycles[0].end, 2.1);
  EXPECT_EQ(c.cycles[0].middle, -1);
}

TEST(AnalysisEvents, CyclesAtAHundredAndOnePointsAreNumpysInterp) {
  const nlohmann::json s = golden()["series"];
  const std::vector<double> t = s["time"], v = s["values"], strikes = s["strikes"];
  std::vector<std::vector<double>> curves;
  for (size_t i = 0; i + 1 < strikes.size(); ++i) {
    std::vector<double> out(101);
    normalise_cycle(v.data(), t.data(), t.size(), strikes[i], strikes[i + 1], 101, out.data());
    for (size_t p = 0; p < 101; ++p) {
      EXPECT_NEAR(out[p], s["curves"][i][p].get<double>(), 1e-12 * (1 + std::abs(out[p]))) << i << " " << p;
    }
    curves.push_back(out);
  }
  const Ensemble e = ensemble(curves);
  for (size_t p = 0; p < 101; ++p) {
    EXPECT_NEAR(e.mean[p], s["mean"][p].get<double>(), 1e-12 * (1 + std::abs(e.mean[p]))) << p;
    EXPECT_NEAR(e.sd[p], s["sd"][p].get<double>(), 1e-10 * (1 + e.sd[p])) << p;
    EXPECT_EQ(e.count[p], 3u);
  }
  // A gap in the series: the points whose neighbours are not both defined are NaN, not bridged.
  std::vector<double> gapped = v;
  for (size_t k = 100; k < 110; ++k) gapped[k] = std::nan("");
  std::vector<double> out(101);
  normalise_cycle(gapped.data(), t.data(), t.size(), strikes[0], strikes[1], 101, out.data());
  size_t undefined = 0;
  for (size_t p = 0; p < 101; ++p) {
    const double x = strikes[0] + (strikes[1] - strikes[0]) * static_cast<double>(p) / 100;
    const bool in_gap = x > t[99] && x < t[110];
    EXPECT_EQ(std::isnan(out[p]), in_gap) << p;
    undefined += std::isnan(out[p]);
  }
  EXPECT_GT(undefined, 0u);
}

TEST(AnalysisEvents, CycleExtremesAreTheSamplesInsideTheCycle) {
  // Samples at 0, 0.1, ... 1.0 s; the cycle [0.15, 0.85] holds the samples at 0.2 ... 0.8.
  std::vector<double> t, v;
  for (int k = 0; k <= 10; ++k) t.push_back(k / 10.0), v.push_back(k == 0 || k == 10 ? 100 : (k - 5) * (k - 5));
  v[3] = std::nan("");  // skipped, not a minimum
  const CycleExtremes x = cycle_extremes(v.data(), t.data(), t.size(), 0.15, 0.85);
  EXPECT_EQ(x.samples, 6u);
  EXPECT_EQ(x.min, 0);
  EXPECT_NEAR(x.min_at, (0.5 - 0.15) / 0.7 * 100, 1e-12);
  EXPECT_EQ(x.max, 9);  // at 0.2 s (k = 2) first, before k = 8's 9
  EXPECT_NEAR(x.max_at, (0.2 - 0.15) / 0.7 * 100, 1e-12);
  // The ends are inside: a cycle from sample to sample takes both.
  const CycleExtremes whole = cycle_extremes(v.data(), t.data(), t.size(), 0, 1);
  EXPECT_EQ(whole.max, 100);
  EXPECT_EQ(whole.max_at, 0);
  EXPECT_EQ(whole.samples, 10u);
  // No finite sample in the cycle: NaN, not 0.
  const CycleExtremes none = cycle_extremes(v.data(), t.data(), t.size(), 0.28, 0.32);
  EXPECT_EQ(none.samples, 0u);
  EXPECT_TRUE(std::isnan(none.min) && std::isnan(none.max) && std::isnan(none.max_at));
}

}  // namespace
}  // namespace sixdof::analysis
