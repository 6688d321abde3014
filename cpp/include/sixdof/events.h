// Events and cycles (issue 27): one event model for the file's EVENT lines, events detected from
// force plates, and events a user adds; foot contacts found where a plate's vertical force rises
// through a threshold above its unloaded level, or from heel and toe markers (Zeni et al. 2008);
// any series through a value; cycles from one event to the next of the same name
// and context; any series over 0-100 % of each cycle (linear interpolation on time, as numpy's
// interp), and the mean and SD of the cycles at each point.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "sixdof/capture.h"

namespace sixdof::analysis {

enum class EventContext : uint8_t { kGeneral, kLeft, kRight };
enum class EventSource : uint8_t { kFile, kDetected, kUser };
// What an event's name says it is: a foot strike (contact), a foot off, or something else.
enum class EventRole : uint8_t { kOther, kContact, kOff };

struct GaitEvent {
  std::string name;     // as the file names it, or what detection calls it ("Right Foot Strike")
  double time = 0;      // s, on the capture's time base
  int64_t frame = 0;    // the capture's frame (or sample) number
  EventContext context = EventContext::kGeneral;
  EventSource source = EventSource::kFile;
};

const char* context_name(EventContext c);  // "General", "Left", "Right"
const char* source_name(EventSource s);    // "file", "detected", "user"
const char* role_name(EventRole r);        // "other", "contact", "off"

// What QTM, Visual3D and C3D names say: "RHS", "LTO", "Right Foot Strike", "L_FO", "Left Foot
// Off", "RFS", "L Heel Strike", "Foot Strike" (General). Case and separators (space, _, -) are
// ignored; a name that is none of these is kOther with the context its side prefix gives, if any.
struct EventMeaning {
  EventRole role = EventRole::kOther;
  EventContext context = EventContext::kGeneral;
};
EventMeaning event_meaning(std::string_view name);
// The name detection gives: "Left Foot Strike", "Right Foot Off", "Foot Strike".
std::string event_name(EventRole role, EventContext context);

// The capture's own EVENT lines as GaitEvents (source kFile, context from the name).
std::vector<GaitEvent> file_events(const Capture& capture);

// ---- Contacts from a plate's vertical force ---------------------------------------------------

struct ContactOptions {
  double threshold = 20;     // N above the unloaded level
  double min_contact = 0.05; // s: shorter loads are noise
  double min_flight = 0.05;  // s: shorter unloaded spells do not end a contact
  // N of load a contact reaches at its peak: a foot's load peaks at hundreds of N, while a
  // treadmill plate with no foot on it reads up to 70 N of its neighbour's vibration (the
  // running sample's left plate), in spells longer than min_contact.
  double min_peak = 100;
};
struct Contact {
  size_t on = 0;   // the first sample above the threshold
  size_t off = 0;  // the first sample back below it (the stretch is [on, off))
};
struct Contacts {
  std::vector<Contact> contacts;
  double unloaded = 0;  // N: the level the plate reads with nothing on it
  int sign = 1;         // +1 where a load reads above that level, -1 where below
  std::string error;    // a sentence where nothing could be found (the threshold above every load)
};
// The unloaded level is where the force sits still most, the plate analysis's baseline
// (plates.h): the mean over the longest quiet run about the median of the densest window
// min(threshold, 20 N) wide (a plate at rest stays within a few N; a foot's load sweeps
// hundreds), so an offset (-55 N in one export) or a load read negative are found, not assumed.
// NaN samples are neither loaded nor unloaded: they end a contact.
Contacts detect_contacts(const double* vertical, const double* time, size_t n, const ContactOptions& options = {});

// Foot markers: markers whose names say a side and a heel, toe, ankle, foot or metatarsal
// ("R_heel_T", "LHEE", "L_toe", "RMT5"), on their capture's time base; arrays borrowed.
struct FootMarker {
  EventContext side = EventContext::kGeneral;
  const double* x = nullptr;
  const double* y = nullptr;
  const uint8_t* tracked = nullptr;
};
struct FootMarkers {
  const double* time = nullptr;  // increasing
  size_t frames = 0;
  std::vector<FootMarker> markers;
};
// The side a marker's name says, where it names a foot marker; else kGeneral.
EventContext foot_marker_side(std::string_view name);
FootMarkers foot_markers(const Capture& capture);

// Where a plate's centre of pressure lies in the lab: cop_lab = origin + x * COP_X + y * COP_Y
// (mm). For data in lab coordinates the identity; in the plate's own (local) axes, the plate's
// centre and its x and y axes from its corners, as the viewer draws it; `known` false where the
// data is local but the corners do not give the axes (missing or degenerate).
struct CopFrame {
  bool known = true;
  std::array<double, 3> origin{{0, 0, 0}}, x{{1, 0, 0}}, y{{0, 1, 0}};
};
// The frame of a plate's COP columns: from its corners unless its data is in lab coordinates
// (PlateCoordinates kUnknown is taken as local, as QTM writes by default).
CopFrame cop_frame(const ForcePlate& plate);

// A plate's vertical force and centre of pressure on its time base; arrays borrowed, cop_x and
// cop_y may be null.
struct PlateForce {
  std::string name;
  CopFrame cop_frame;  // the COP columns' axes in the lab
  const double* vertical = nullptr;
  const double* cop_x = nullptr;
  const double* cop_y = nullptr;
  const double* time = nullptr;
  const int32_t* frame = nullptr;
  size_t samples = 0;
};

// A plate's contacts as "... Foot Strike" and "... Foot Off" events (source kDetected), in time
// order. The context comes from the foot marker nearest the centre of pressure at mid contact
// (`feet` may be null or empty), else from a plate name that says Left or Right, else General.
// `warning` gets a sentence where the plate has no contact.
std::vector<GaitEvent> plate_events(const PlateForce& plate, const FootMarkers* feet, const ContactOptions& options,
                                    std::string* warning);
// Every plate of a force capture, with the foot markers of `markers` (a 3D capture on the same
// clock; may be null); a warning per plate without a vertical force column or a contact.
std::vector<GaitEvent> plate_events(const Capture& force, const Capture* markers, const ContactOptions& options,
                                    std::vector<std::string>* warnings);

// ---- A series through a value ----------------------------------------------------------------

// Where a series goes above `value` (rising) and back to or below it (falling), with the plates'
// minimum durations: a spell below shorter than min_flight does not end a stretch above, a
// stretch above shorter than min_contact is noise. A crossing needs a defined sample on the other
// side: the first sample, and the edges of a gap (NaN), are none.
struct CrossingOptions {
  double value = 0;
  bool rising = true, falling = true;
  double min_contact = 0.05;  // s
  double min_flight = 0.05;   // s
};
struct Crossing {
  size_t index = 0;  // the first sample above (rising) or back at or below (falling)
  bool rising = true;
};
struct Crossings {
  std::vector<Crossing> crossings;  // in time order
  std::string error;                // a sentence where there is none
};
Crossings detect_crossings(const double* values, const double* time, size_t n, const CrossingOptions& options);
// The crossings as events named `rising_name` and `falling_name` (source kDetected, the context
// each name says); `frame` may be null (then the sample number, from 1).
std::vector<GaitEvent> crossing_events(const double* values, const double* time, const int32_t* frame, size_t n,
                                       const CrossingOptions& options, const std::string& rising_name,
                                       const std::string& falling_name, std::string* error);

// ---- Contacts from markers (Zeni et al. 2008) -------------------------------------------------

// Heel strike where the heel's position relative to the pelvis along the direction of
// progression is at a maximum, toe off where the toe's is at a minimum: found as the stretches
// where each moves back relative to the pelvis (stance), with the plates' minimum durations
// (`ContactOptions` min_contact and min_flight; the force threshold and peak do not apply). The
// lab's vertical is Z. Index 0 of each pair is the left foot, 1 the right.

enum class FootPart : uint8_t { kNone, kHeel, kToe, kOther };
// What a foot marker's name says it marks: "LHEE", "L_heel_B", "RCAL" a heel; "RTOE", "RToeTip",
// "RMT2", "L_met_5" a toe; "R_ankle_LA", "L_latfoot" another part; kNone where it is no foot marker.
FootPart foot_marker_part(std::string_view name);
// Whether a name says pelvis: "SACR", "LASI", "R_psis", "WaistLBack", "L_ilium".
bool pelvis_marker(std::string_view name);

// The markers to use, by name; an empty name is guessed.
struct GaitMarkerNames {
  std::string heel[2], toe[2];
  std::vector<std::string> pelvis;  // empty: every marker whose name says pelvis, else every marker
};
// Indices into `names` (-1 where a foot has no such marker): given names looked up, the others
// guessed (the heel marker at the back of the heel, the toe marker nearest the toe tip; pelvis:
// every pelvis marker, else every marker). `error` names what was given and is not there.
struct GaitMarkerPick {
  int heel[2] = {-1, -1}, toe[2] = {-1, -1};
  std::vector<int> pelvis;
  std::string error;
};
GaitMarkerPick pick_gait_markers(const std::vector<std::string>& names, const GaitMarkerNames& given);

// One marker's path on the capture's time base; arrays borrowed, `tracked` may be null.
struct MarkerPath {
  const double* x = nullptr;
  const double* y = nullptr;
  const double* z = nullptr;
  const uint8_t* tracked = nullptr;
};
struct GaitMarkers {
  const double* time = nullptr;    // increasing
  const int32_t* frame = nullptr;  // may be null: the frame number from 1
  size_t frames = 0;
  MarkerPath heel[2], toe[2];      // x null where a foot has none
  std::vector<MarkerPath> pelvis;  // at least one
};

// The horizontal direction of progression: the pelvis's path from its first to its last tracked
// frame where it travels further than the heels move about it; on a treadmill (it does not) the
// horizontal axis along which the heels move most about it, signed so that they move forward
// while raised (in swing). `name` the lab axis nearest it ("+X", "-Y").
struct Progression {
  double x = 0, y = 0;  // a unit vector in the lab's horizontal plane
  std::string name;
  bool treadmill = false;
};
struct MarkerEvents {
  std::vector<GaitEvent> events;      // in time order, source kDetected
  Progression progression;
  std::vector<std::string> warnings;  // a foot without markers or without contacts
  std::string error;                  // a sentence where there is no event
};
MarkerEvents marker_events(const GaitMarkers& markers, const ContactOptions& options = {});
// The same on a 3D capture's markers, picked by pick_gait_markers.
MarkerEvents marker_events(const Capture& capture, const GaitMarkerNames& names, const ContactOptions& options = {});

// ---- Cycles and time normalisation ------------------------------------------------------------

struct Cycle {
  double start = 0, end = 0;  // s
  double middle = -1;         // s: the middle event (foot off) inside the cycle, else -1
  EventContext context = EventContext::kGeneral;
};
// From each event named `by` (and of `context`, unless kGeneral with any_context) to the next of
// the same name and context; `middle` (may be empty) the first event of that name and context
// inside each. `error` says why there is none: no event of that name, or only one.
struct Cycles {
  std::vector<Cycle> cycles;
  std::string error;
};
Cycles find_cycles(const std::vector<GaitEvent>& events, std::string_view by, std::string_view middle = {});

// `values` over [start, end] at `points` evenly spaced times (0, 1/(points-1), ... 100 %), linear
// between the samples either side on `time` (numpy.interp over the defined samples in the cycle
// and the one either side); NaN where the series is undefined at both neighbours or the cycle
// lies outside the samples. `out` gets `points` values.
void normalise_cycle(const double* values, const double* time, size_t n, double start, double end, size_t points,
                     double* out);

// A series' extremes over one cycle, from its own samples (not the normalised curve): the least
// and greatest finite value of the samples with start <= time <= end, and where each first
// occurs as % of the cycle ((t - start) / (end - start) * 100); NaN with no finite sample there.
struct CycleExtremes {
  double min = std::numeric_limits<double>::quiet_NaN(), max = std::numeric_limits<double>::quiet_NaN();
  double min_at = std::numeric_limits<double>::quiet_NaN(), max_at = std::numeric_limits<double>::quiet_NaN();
  size_t samples = 0;  // finite samples in the cycle
};
CycleExtremes cycle_extremes(const double* values, const double* time, size_t n, double start, double end);

// Mean and sample SD (n - 1) across cycles at each point, over the cycles defined there.
struct Ensemble {
  std::vector<double> mean, sd;
  std::vector<size_t> count;
};
Ensemble ensemble(const std::vector<std::vector<double>>& curves);
// The same over `cycles` curves of `points` values laid end to end, into mean, sd and count.
void ensemble(const double* curves, size_t cycles, size_t points, double* mean, double* sd, size_t* count);

}  // namespace sixdof::analysis
