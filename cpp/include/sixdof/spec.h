// The SPEC layer: derived series named by strings ("angles:BODY:XYZ", "velocity:ITEM:6"), which
// the CLI (`sixdof derive`), the wasm build and the viewer all evaluate here. One table of the
// kinds (spec_kinds(): roles of the items, options and defaults, the parts of the result with
// quantity and unit) is the grammar every caller reads; a SPEC is parsed once (parse_spec), into
// what it names and reads; a result (derive) says its kind, items, sequence, and per column its
// component, part and unit; a failure carries a code and its fields beside the sentence.
//
//   angles:BODY[:SEQ][:unwrap] 3 columns; without SEQ the file's convention, else XYZ; unwrap:
//                              without the jumps of 360 degrees (each stretch from the first
//                              frame's angle in [-180, 180])
//   relative:A:B[:SEQ][:unwrap] x, y, z of B in A's frame, then 3 angles (default XYZ)
//   joint:PROXIMAL:DISTAL[:SEQ][:unwrap][:HZ]
//                              3 angles of DISTAL in PROXIMAL: in ZXY (the default, the ISB's joint
//                              coordinate system for frames X anterior, Y proximal, Z right)
//                              flexion, adduction, internal rotation with the clinical signs
//                              (marker_segments.h: knee flexion positive, a left limb mirrored);
//                              in another sequence, relative's angles; HZ a zero-lag low-pass of
//                              the angles, as angvel's (filtered unwrapped, then wrapped again)
//   velocity:ITEM[:HZ]         vx, vy, vz (mm/s); HZ the low-pass cutoff, 0 or absent = none
//   speed:ITEM[:HZ]            1 column (mm/s)
//   acceleration:ITEM[:HZ]     ax, ay, az (mm/s^2)
//   angvel:BODY[:global|local][:HZ]
//                              wx, wy, wz (deg/s); HZ a low-pass of the result, as velocity's
//                              (each stretch of defined frames on its own)
//   distance:P:Q               1 column (mm)
//   angle3:P:Q:R               1 column, the angle at Q (degrees)
//   filled:ITEM[:linear|cubic][:MAXGAP_S]
//                              x, y, z (mm) with the gaps of at most MAXGAP_S seconds (default 0.5;
//                              k missing frames last k frame periods) filled by fill_point (default
//                              linear); a body also gets its rotation filled by SLERP, as 3 angles
//                              in the file's convention (else XYZ); then "<spec> filled", 1 where
//                              the frame was filled (position or rotation), else 0
//   grf:PLATE[:KG]             Fx, Fy, Fz (N): the plate's reaction on the foot in the lab, each
//                              force channel zeroed over the quiet window plates.h finds; with KG
//                              (a body mass, kg) in body weights (BW)
//   freemoment:PLATE           1 column (N·m): Tz, the free moment on the foot about the upward
//                              vertical at the COP (plates.h), undefined where the vertical load is
//                              20 N or less above the baseline
//   emg:CHANNEL[:envelope|rms|rectified|filtered][:band=LO-HI|none][:lowpass=HZ][:window=S]
//        [:mean=all|none|T0-T1][:norm=none|peak|T0-T1][:peak=VALUE]
//                              1 column: an analog channel's EMG chain (emg.h): the mean removed
//                              (of every sample, or of T0-T1 s), band-passed (default 20-450 Hz),
//                              rectified, then the linear envelope (low-pass default 6 Hz) or the
//                              moving RMS (window default 0.05 s); norm: in % of its peak (or of
//                              the peak within T0-T1 s), peak: in % of VALUE (an MVC trial's)
// ITEM, P, Q, R: a body (its origin) or a marker, by its name as in the file (bodies first).
// PLATE: a force plate of a force export, by its FORCE_PLATE_NAME (else "plate 1").
// CHANNEL: a channel of an analog (or any) file, by its name as in the file.
// Names may hold ':' when unambiguous: the parser tries every split of the fields.
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "sixdof/analysis.h"
#include "sixdof/emg.h"

namespace sixdof::analysis {

// ---- The table of kinds -----------------------------------------------------------------------

// A body (6D body or skeleton segment); a body or a marker; a force plate (Capture::force_plates);
// a channel (Capture::channels).
enum class Accepts : uint8_t { kBody, kPoint, kPlate, kChannel };
struct RoleDef {
  const char* name;  // "body", "a", "b", "item", "p", "q", "r"
  const char* text;  // for a person: "Body", "A (reference)", "Of"
  Accepts accepts;
};
// kChoice: one of `choices`; kRange: "LO-HI" numbers or one of `choices` (words); kNumber: a
// number, 0 or more.
enum class OptionType : uint8_t { kSequence, kCutoff, kFrame, kMethod, kSeconds, kWrap, kMass, kChoice, kRange, kNumber, kText };
struct OptionDef {
  const char* name;          // "sequence", "cutoff", "frame", "method", "max_gap", "wrap"
  OptionType type;
  const char* text;          // "Sequence", "Low-pass (Hz)", ...
  const char* default_text;  // what leaving it out means: "the file's own (else XYZ)", "none", ...
  std::vector<std::pair<const char*, const char*>> choices;  // value, text; empty: a number (or the 24 sequences)
  const char* implicit;      // the value a SPEC writes as nothing ("global"; "0" for a cutoff); null: none
  bool keyed = false;        // written NAME=VALUE (emg's options), not by place
};
struct PartDef {
  const char* name;      // "position", "angles", "velocity", ..., "filled" (the 0/1 flags)
  const char* unit;      // "mm", "deg", "mm/s", "mm/s²" (as the plot axis writes it), "" for the flags
  bool bodies_only;      // present only where the item is a body (filled's angles)
};
struct SpecKind {
  const char* name;  // "velocity"
  const char* text;  // "Velocity"
  std::vector<RoleDef> roles;
  std::vector<OptionDef> options;  // in the order a SPEC writes them after the items
  std::vector<PartDef> parts;      // what the columns are, in order
  int subject;                     // the role the result is about (its colour), -1 for none
};
// The kinds, in the order the CLI's usage and the viewer's Add form list them.
const std::vector<SpecKind>& spec_kinds();
const SpecKind* find_kind(std::string_view name);

// ---- Errors -----------------------------------------------------------------------------------

// A SPEC that cannot be evaluated: a code (UNKNOWN_KIND, NO_ITEM, UNKNOWN_BODY, UNKNOWN_ITEM,
// BAD_SEQUENCE, BAD_CUTOFF, CUTOFF_TOO_HIGH, BAD_FRAME, BAD_METHOD, BAD_MAX_GAP, BAD_FORM,
// NO_RATE, BAD_SIZES, BAD_REQUEST, UNKNOWN_PLATE, BAD_MASS, NO_COLUMNS), its fields ({"name", "plane"}, {"value", "fast"}, ...) and
// one sentence naming what is wrong and what would be valid.
struct SpecError {
  std::string code;  // "" when there is no error
  std::string message;
  std::vector<std::pair<std::string, std::string>> fields;
  explicit operator bool() const { return !code.empty(); }
};

// ---- A SPEC from its parts --------------------------------------------------------------------

struct SpecRequest {
  std::string kind;
  std::vector<std::string> items;                            // names, in role order
  std::vector<std::pair<std::string, std::string>> options;  // by OptionDef name; "" = left out
};
// The SPEC the request names (no capture needed): the kind, the items, then each option given
// (its implicit value left out). BAD_REQUEST for an unknown kind or option or a wrong count of
// items; a value not valid for its option gets that option's code.
SpecError format_spec(const SpecRequest& request, std::string* out);

// ---- Parsing ----------------------------------------------------------------------------------

// What a SPEC reads: per body or marker (by index), which of its arrays.
enum UseBits : uint8_t {
  kUseX = 1,
  kUseY = 2,
  kUseZ = 4,
  kUseRotation = 8,
  kUseTracked = 16,
  kUseAngles = 32,  // the file's own angle columns (angles:BODY without SEQ: the convention)
};
struct ItemUse {
  size_t index;
  uint8_t what;  // UseBits
};
struct SpecUses {
  std::vector<ItemUse> bodies;   // each index once, in the order first named
  std::vector<ItemUse> markers;
  bool time = false;             // capture.time
  std::vector<size_t> plates;    // indices into capture.force_plates (their channels), each once
  std::vector<size_t> channels;  // indices into capture.channels (their values), each once
};
// What `more` reads added to *into (each item once, its arrays or-ed; time if either reads it).
void merge_uses(SpecUses* into, const SpecUses& more);

struct SpecItem {
  std::string role;  // the RoleDef's name
  std::string name;  // as in the file
  bool body = false; // a body (or segment, appended as a body), else a marker
  size_t index = 0;  // in capture.bodies or capture.markers (capture.force_plates where `plate`,
                     // capture.channels where `channel`)
  bool plate = false;    // a force plate (Accepts::kPlate)
  bool channel = false;  // a channel (Accepts::kChannel)
};
struct ParsedSpec {
  std::string spec;
  const SpecKind* kind = nullptr;
  std::vector<SpecItem> items;  // in role order
  std::string sequence;         // as given; "" = the kind's default
  double cutoff = 0;            // Hz, 0 = unfiltered
  std::string cutoff_text;      // as given; "" when absent
  bool local = false;           // angvel's frame
  bool unwrap = false;          // angles without the jumps of 360 degrees (angles, relative)
  FillMethod method = FillMethod::kLinear;
  std::string method_text = "linear";
  double max_gap_s = 0.5;
  std::string max_gap_text = "0.5";
  SpecUses uses;                // what derive() reads (the time base aside from `uses.time`)
  std::string point_key;        // velocity, speed, acceleration: "ITEM[:HZ]", DeriveContext's key
  double mass = 0;              // grf's body mass (kg), 0 = in N
  std::string mass_text;        // as given; "" when absent
  EmgOptions emg;               // emg's chain
  std::string emg_text;         // what emg's options say, for the label: "band-pass 20-450 Hz, low-pass 6 Hz"
  std::string emg_mvc;          // mvc=: the file the peak= is of (an MVC trial), for the label
};
// Parses `spec` against the capture's names and metadata alone (no array is read). `file_name`,
// when not empty, names the file in sentences ("which this file (walk.tsv) does not have"). A
// check that needs values (a cutoff against the rate found from Time where the file has no
// FREQUENCY) is left to derive().
SpecError parse_spec(const Capture& capture, std::string_view spec, ParsedSpec* out, std::string_view file_name = {});

// From names alone: "" and *out filled, or the sentence derive() gives (parse_spec's uses).
std::string spec_uses(const Capture& capture, std::string_view spec, SpecUses* out);

// ---- Results ----------------------------------------------------------------------------------

struct Column {
  std::string name;       // "<spec> <component>", e.g. "velocity:Drone vx"; a one-column SPEC's: the SPEC
  Array<double> values;   // one per frame, NaN where undefined
  std::string component;  // "vx", "X", "Z2", "speed", "distance", "angle", "filled"
  std::string part;       // the PartDef it belongs to: "velocity", "position", "angles", "filled", ...
  std::string unit;       // the part's unit
};
// A part of a result: columns [first, first + count) share its unit. `title` names it in a plot
// of its own where a result has several ("Position", "Angles ZYX (the file's own)").
struct DerivedPart {
  std::string name, title, unit;
  size_t first = 0, count = 0;
};
struct Derived {
  std::string spec;   // as given
  std::string kind;   // the SpecKind's name
  std::vector<SpecItem> items;
  int subject = -1;   // the index in `items` of the item it is about; -1 for none (distance, angle3)
  std::string label;  // what it is, for a person: "Drone velocity, unfiltered, mm/s"
  std::string heading;  // the label without its units: "Drone velocity, unfiltered", "B in A, XYZ"
  std::string name;     // short: "Drone velocity", "B in A", "distance P to Q"
  std::string of;       // what a column's series is of beside other series: "Drone" for speed:Drone
                        // (its one column says "speed"), else the name
  std::string sequence;         // the angles' sequence; "" where the result has no angles
  std::string sequence_source;  // "given", "file" (the file's own convention), "default" (XYZ, none
                                // asked), "none found" (XYZ: no convention found in the file)
  std::string context;          // "Left" or "Right" where the result is of one side (a joint its
                                // segments' names place: "Right knee"), else ""; cycles of that
                                // side are the ones to normalise it over
  std::vector<DerivedPart> parts;
  std::vector<Column> columns;
  std::vector<std::string> warnings;  // full sentences (gimbal lock, short stretches, ...)
};
struct DeriveResult {
  Derived derived;
  std::string error;  // empty on success; else one sentence naming what is wrong and what is valid
  std::string code;   // the SpecError's code ("" on success)
  std::vector<std::pair<std::string, std::string>> fields;
  explicit operator bool() const { return error.empty(); }
};

// What derive() carries from one SPEC to the next on one capture whose time base does not change
// between them: the time base's grid (grid_time), found once; and the differences of a point,
// taken once for the velocity, speed and acceleration SPECs of one ITEM[:HZ] that expect()
// announced. Each result is the one derive() alone gives, to the bit.
struct DeriveContext {
  // A SPEC still to come: its point's differences are computed with the first such SPEC's.
  void expect(std::string_view spec);
  void expect(const ParsedSpec& spec);

  // derive()'s own (spec.cpp):
  bool grid_found = false;
  bool on_grid = false;
  std::vector<double> grid;
  // ITEM[:HZ] -> how many velocity, speed and acceleration SPECs of it are still to come
  std::vector<std::pair<std::string, std::array<unsigned, 3>>> expected;
  std::vector<std::pair<std::string, Kinematics>> kept;  // outputs computed for SPECs to come
};

// Evaluates a parsed SPEC on the capture it was parsed against. Reads only the arrays its uses
// name (and the time base, frame numbers aside): the others may be empty. `frames` is the frame
// count (the wasm build copies just what a SPEC reads, so capture.frame may be empty).
DeriveResult derive(const Capture& capture, const ParsedSpec& spec, size_t frames, DeriveContext* context = nullptr);
// parse_spec, then derive().
DeriveResult derive(const Capture& capture, std::string_view spec);
DeriveResult derive(const Capture& capture, std::string_view spec, size_t frames);
DeriveResult derive(const Capture& capture, std::string_view spec, size_t frames, DeriveContext* context);

}  // namespace sixdof::analysis
