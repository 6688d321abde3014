// Marker-based foot contacts (events.h marker_events, Zeni et al. 2008) against the walking
// fixture's true events (tests/data/gait, over ground along +X and +Y, and on a treadmill along
// -X, with gaps) and against the real running trial's force plate; the marker names guessed;
// crossings of a value; bad input in a sentence.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sixdof/events.h"
#include "test_util.h"

namespace sixdof::analysis {
namespace {

Capture capture(const std::string& name) {
  ParseResult r = test::parse_file(name);
  EXPECT_FALSE(r.error) << name << ": " << r.error.message;
  return std::move(r.capture);
}

nlohmann::json gait_expected() {
  return nlohmann::json::parse(test::read_file(test::data_path("gait/expected.json")));
}

// The detected event of `name` nearest `time`, or null.
const GaitEvent* nearest(const std::vector<GaitEvent>& events, const std::string& name, double time) {
  const GaitEvent* best = nullptr;
  for (const GaitEvent& e : events) {
    if (e.name == name && (!best || std::abs(e.time - time) < std::abs(best->time - time))) best = &e;
  }
  return best;
}

// Every true heel strike and toe off found within 2 frames, nothing else found, none where a
// gap hides the heel or toe, the direction of progression named, each trial's names guessed.
TEST(AnalysisMarkerEvents, TheWalkingFixturesContactsAreWithinTwoFramesOfTheTruth) {
  const nlohmann::json all = gait_expected();
  const int tolerance = all["tolerance_frames"];
  int worst = 0;
  for (const nlohmann::json& t : all["trials"]) {
    SCOPED_TRACE(t["file"].get<std::string>());
    const Capture c = capture("gait/" + t["file"].get<std::string>());
    const MarkerEvents m = marker_events(c, {});
    ASSERT_TRUE(m.error.empty()) << m.error;
    EXPECT_TRUE(m.warnings.empty());
    EXPECT_EQ(m.progression.name, t["progression"]);
    EXPECT_EQ(m.progression.treadmill, t["treadmill"].get<bool>());
    EXPECT_NEAR(std::hypot(m.progression.x, m.progression.y), 1, 1e-12);
    EXPECT_EQ(m.events.size(), t["events"].size());
    for (const nlohmann::json& e : t["events"]) {
      const GaitEvent* d = nearest(m.events, e["name"], e["time"]);
      ASSERT_NE(d, nullptr) << e.dump();
      const int off = static_cast<int>(d->frame - e["frame"].get<int>());
      EXPECT_LE(std::abs(off), tolerance) << e.dump() << " found at frame " << d->frame;
      EXPECT_EQ(context_name(d->context), e["context"].get<std::string>());
      EXPECT_EQ(d->source, EventSource::kDetected);
      worst = std::max(worst, std::abs(off));
    }
    for (const nlohmann::json& e : t["hidden"]) {
      const GaitEvent* d = nearest(m.events, e["name"], e["time"]);
      EXPECT_TRUE(!d || std::abs(d->frame - e["frame"].get<int>()) > 20) << "an event in a gap: " << e.dump();
    }
  }
  std::printf("walking fixture: worst error %d frames\n", worst);
}

TEST(AnalysisMarkerEvents, NamesSayHeelToeAndPelvis) {
  using P = FootPart;
  for (auto [name, part] : std::vector<std::pair<const char*, P>>{{"LHEE", P::kHeel},     {"L_Heel", P::kHeel},
                                                                 {"L_heel_B", P::kHeel}, {"LHeelBack", P::kHeel},
                                                                 {"RCAL", P::kHeel},     {"RTOE", P::kToe},
                                                                 {"RToeTip", P::kToe},   {"R_toe", P::kToe},
                                                                 {"RMT2", P::kToe},      {"L_met_5", P::kToe},
                                                                 {"R_ankle_LA", P::kOther}, {"L_latfoot", P::kOther},
                                                                 {"R_calf", P::kNone},   {"SACR", P::kNone},
                                                                 {"LASI", P::kNone}}) {
    EXPECT_EQ(foot_marker_part(name), part) << name;
  }
  for (const char* p : {"SACR", "LASI", "RPSI", "R_psis", "L_asis", "WaistLBack", "R_ilium", "Sacrum"}) {
    EXPECT_TRUE(pelvis_marker(p)) << p;
  }
  for (const char* p : {"LHEE", "R_thigh_TA", "Lap", "RASH"}) EXPECT_FALSE(pelvis_marker(p)) << p;
  // The back of the heel before its top and side; the toe before the fifth metatarsal.
  const std::vector<std::string> names = {"R_heel_T", "R_heel_LA", "R_heel_B", "R_met_5", "R_toe", "L_heel_B", "L_toe", "R_asis", "C7"};
  const GaitMarkerPick pick = pick_gait_markers(names, {});
  EXPECT_TRUE(pick.error.empty());
  EXPECT_EQ(pick.heel[1], 2);
  EXPECT_EQ(pick.toe[1], 4);
  EXPECT_EQ(pick.heel[0], 5);
  EXPECT_EQ(pick.toe[0], 6);
  EXPECT_EQ(pick.pelvis, std::vector<int>{7});
  GaitMarkerNames given;
  given.heel[0] = "LHEE";
  given.toe[1] = "RTOE";
  EXPECT_EQ(pick_gait_markers(names, given).error, "The markers 'LHEE' and 'RTOE' are not in the file.");
  given = {};
  given.pelvis = {"SACR"};
  EXPECT_EQ(pick_gait_markers(names, given).error, "The marker 'SACR' is not in the file.");
  // No pelvis marker: every marker's mean.
  EXPECT_EQ(pick_gait_markers({"LHEE", "LTOE", "C7"}, {}).pelvis.size(), 3u);
}

// The running trial is on a treadmill: the pelvis stays put and the direction of progression is
// +Y (the belt runs towards -Y). Its Right plate (_f_2) carries every foot contact. The markers'
// heel strikes come before the plate's, by 23-44 ms (the heel is most forward about the pelvis
// in late swing, before it lands, as Zeni et al. found for walking and later studies for
// running), their toe offs after it, by 82-103 ms (a runner's foot goes on moving back after it
// leaves the ground): Zeni's method's biases, measured here, held to 50 and 115 ms.
TEST(AnalysisMarkerEvents, TheRunningTrialsMarkerContactsAreNearItsPlatesContacts) {
  const Capture markers = capture("samples/qtm-running-JDX_S999_run_0021.tsv");
  const Capture force = capture("samples/qtm-running-JDX_S999_run_0021_f_2.tsv");
  const MarkerEvents m = marker_events(markers, {});
  ASSERT_TRUE(m.error.empty()) << m.error;
  EXPECT_EQ(m.progression.name, "+Y");
  EXPECT_TRUE(m.progression.treadmill);
  const std::vector<GaitEvent> plates = plate_events(force, &markers, {}, nullptr);
  ASSERT_GE(plates.size(), 40u);
  double strike_sum = 0, off_sum = 0, strike_lo = 1, strike_hi = -1, off_lo = 1, off_hi = -1;
  size_t strikes = 0, offs = 0;
  for (const GaitEvent& p : plates) {
    const GaitEvent* d = nearest(m.events, p.name, p.time);
    ASSERT_NE(d, nullptr);
    const double dt = d->time - p.time;
    if (p.time < 0.1) continue;  // the first contact's heel peak lies before the recording
    SCOPED_TRACE(p.name + " at " + std::to_string(p.time));
    EXPECT_EQ(d->context, p.context);
    if (event_meaning(p.name).role == EventRole::kContact) {
      EXPECT_GT(dt, -0.050);
      EXPECT_LT(dt, 0.0);
      strike_sum += dt, ++strikes, strike_lo = std::min(strike_lo, dt), strike_hi = std::max(strike_hi, dt);
    } else {
      EXPECT_GT(dt, 0.0);
      EXPECT_LT(dt, 0.115);
      off_sum += dt, ++offs, off_lo = std::min(off_lo, dt), off_hi = std::max(off_hi, dt);
    }
  }
  std::printf("running trial, markers - plate: strikes %zu, mean %.1f ms (%.1f to %.1f); offs %zu, mean %.1f ms (%.1f to %.1f)\n",
              strikes, 1000 * strike_sum / strikes, 1000 * strike_lo, 1000 * strike_hi, offs, 1000 * off_sum / offs,
              1000 * off_lo, 1000 * off_hi);
  EXPECT_GE(strikes, 25u);
  EXPECT_GE(offs, 25u);
}

TEST(AnalysisMarkerEvents, BadInputGetsASentence) {
  const Capture c = capture("gait/walk_x.tsv");
  GaitMarkerNames names;
  names.heel[0] = "L_Heel";
  EXPECT_EQ(marker_events(c, names).error, "The marker 'L_Heel' is not in the file.");
  // Standing still: no direction of progression.
  std::vector<double> t(100), x(100, 0), y(100, 0), z(100, 40);
  for (size_t k = 0; k < t.size(); ++k) t[k] = k / 100.0;
  GaitMarkers still;
  still.time = t.data();
  still.frames = t.size();
  still.heel[0] = still.toe[0] = {x.data(), y.data(), z.data(), nullptr};
  still.pelvis.push_back({x.data(), y.data(), z.data(), nullptr});
  EXPECT_NE(marker_events(still).error.find("No direction of progression: the pelvis moves 0 mm"), std::string::npos)
      << marker_events(still).error;
  // Walking with the heel and toe carried along by the pelvis: a direction, no contact.
  for (size_t k = 0; k < t.size(); ++k) x[k] = 1300 * t[k];
  const MarkerEvents none = marker_events(still);
  EXPECT_TRUE(none.events.empty());
  EXPECT_NE(none.error.find("No left foot contact found"), std::string::npos) << none.error;
  EXPECT_NE(none.error.find("No right heel marker"), std::string::npos) << none.error;
}

// Rising and falling through a value, with the minimum durations: a 30 ms spike above is noise,
// a 30 ms dip below does not end a stretch; the first sample and a gap's edges are no crossing.
TEST(AnalysisMarkerEvents, CrossingsOfAValueKeepTheMinimumDurations) {
  const size_t n = 200;  // 100 Hz
  std::vector<double> t(n), v(n, 0);
  for (size_t k = 0; k < n; ++k) t[k] = k / 100.0;
  for (size_t k = 20; k < 60; ++k) v[k] = 5;   // a stretch above 1
  for (size_t k = 40; k < 43; ++k) v[k] = 0;   // a 30 ms dip: still one stretch
  for (size_t k = 80; k < 83; ++k) v[k] = 5;   // a 30 ms spike: noise
  for (size_t k = 100; k < 150; ++k) v[k] = 5; // a stretch ending in a gap
  for (size_t k = 150; k < 160; ++k) v[k] = std::nan("");
  CrossingOptions o;
  o.value = 1;
  const Crossings c = detect_crossings(v.data(), t.data(), n, o);
  ASSERT_TRUE(c.error.empty()) << c.error;
  ASSERT_EQ(c.crossings.size(), 3u);
  EXPECT_EQ(c.crossings[0].index, 20u);
  EXPECT_TRUE(c.crossings[0].rising);
  EXPECT_EQ(c.crossings[1].index, 60u);
  EXPECT_FALSE(c.crossings[1].rising);
  EXPECT_EQ(c.crossings[2].index, 100u);  // rising; its fall is at the gap: none
  o.falling = false;
  EXPECT_EQ(detect_crossings(v.data(), t.data(), n, o).crossings.size(), 2u);
  o.min_contact = o.min_flight = 0;
  o.falling = true;
  EXPECT_EQ(detect_crossings(v.data(), t.data(), n, o).crossings.size(), 7u);  // every edge but the gap's
  std::string error;
  const std::vector<GaitEvent> events =
      crossing_events(v.data(), t.data(), nullptr, n, {1, true, true, 0.05, 0.05}, "Right Foot Strike", "Right Foot Off", &error);
  ASSERT_EQ(events.size(), 3u);
  EXPECT_EQ(events[0].frame, 21);
  EXPECT_EQ(events[0].time, 0.2);
  EXPECT_EQ(events[0].context, EventContext::kRight);
  EXPECT_EQ(events[1].name, "Right Foot Off");
  o.value = 10;
  EXPECT_EQ(detect_crossings(v.data(), t.data(), n, o).error, "The series is never above 10: it does not cross it.");
}

}  // namespace
}  // namespace sixdof::analysis
