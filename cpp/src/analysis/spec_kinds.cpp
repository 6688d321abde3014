// The table of SPEC kinds (spec.h) and a SPEC made from its parts (format_spec).
#include <cmath>
#include <string>
#include <vector>

#include "sixdof/spec.h"
#include "spec_internal.h"

namespace sixdof::analysis {

namespace {

const OptionDef kSequenceOwn{"sequence", OptionType::kSequence, "Sequence", "the file's own (else XYZ)", {}, nullptr};
const OptionDef kSequenceXyz{"sequence", OptionType::kSequence, "Sequence", "XYZ (default)", {}, nullptr};
const OptionDef kSequenceJcs{"sequence", OptionType::kSequence, "Sequence", "ZXY (the ISB's joint coordinate system)", {}, nullptr};
const OptionDef kCutoff{"cutoff", OptionType::kCutoff, "Low-pass (Hz)", "none", {}, "0"};
const OptionDef kFrame{"frame", OptionType::kFrame, "Frame", "global", {{"global", "global"}, {"local", "the body's own"}}, "global"};
const OptionDef kMethod{"method", OptionType::kMethod, "Fill", "linear", {{"linear", "linear"}, {"cubic", "cubic"}}, nullptr};
const OptionDef kMaxGap{"max_gap", OptionType::kSeconds, "Longest gap (s)", "0.5", {}, nullptr};
const OptionDef kWrap{"wrap", OptionType::kWrap, "Angles", "\u00b1180\u00b0",
                      {{"wrapped", "\u00b1180\u00b0"}, {"unwrap", "unwrapped"}}, "wrapped"};

const OptionDef kMass{"mass", OptionType::kMass, "Body mass (kg)", "none: in N", {}, "0"};

const RoleDef kBody{"body", "Body", Accepts::kBody};
const RoleDef kOf{"item", "Of", Accepts::kPoint};
const RoleDef kPlate{"plate", "Plate", Accepts::kPlate};

std::vector<SpecKind> make_kinds() {
  return {
      {"angles", "Angles of a body", {kBody}, {kSequenceOwn, kWrap}, {{"angles", "deg", false}}, 0},
      {"relative",
       "Pose of B relative to A",
       {{"a", "A (reference)", Accepts::kBody}, {"b", "B", Accepts::kBody}},
       {kSequenceXyz, kWrap},
       {{"position", "mm", false}, {"angles", "deg", false}},
       1},
      {"joint",
       "Joint angles (distal in proximal, ISB)",
       {{"proximal", "Proximal", Accepts::kBody}, {"distal", "Distal", Accepts::kBody}},
       {kSequenceJcs, kWrap, kCutoff},
       {{"angles", "deg", false}},
       1},
      {"velocity", "Velocity", {kOf}, {kCutoff}, {{"velocity", "mm/s", false}}, 0},
      {"speed", "Speed", {kOf}, {kCutoff}, {{"speed", "mm/s", false}}, 0},
      {"acceleration", "Acceleration", {kOf}, {kCutoff}, {{"acceleration", "mm/s\u00b2", false}}, 0},
      {"angvel", "Angular velocity", {kBody}, {kFrame, kCutoff}, {{"angular velocity", "deg/s", false}}, 0},
      {"distance", "Distance P\u2013Q", {{"p", "P", Accepts::kPoint}, {"q", "Q", Accepts::kPoint}}, {}, {{"distance", "mm", false}}, -1},
      {"angle3",
       "Angle at Q of P\u2013Q\u2013R",
       {{"p", "P", Accepts::kPoint}, {"q", "Q", Accepts::kPoint}, {"r", "R", Accepts::kPoint}},
       {},
       {{"angle", "deg", false}},
       -1},
      {"filled",
       "Gap-filled position",
       {kOf},
       {kMethod, kMaxGap},
       {{"position", "mm", false}, {"angles", "deg", true}, {"filled", "", false}},
       0},
      // Force plates (plates.h; spec_plates.cpp).
      {"grf", "Ground reaction force", {kPlate}, {kMass}, {{"force", "N", false}}, 0},
      {"freemoment", "Free moment", {kPlate}, {}, {{"free moment", "N\u00b7m", false}}, 0},
      {"emg",
       "EMG (any analog channel)",
       {{"channel", "Channel", Accepts::kChannel}},
       {{"signal", OptionType::kChoice, "Signal", "envelope",
         {{"envelope", "linear envelope"}, {"rms", "moving RMS"}, {"rectified", "rectified"}, {"filtered", "band-passed"}}, "envelope"},
        {"band", OptionType::kRange, "Band-pass (Hz)", "20-450", {{"20-450", "20\u2013450 Hz"}, {"10-500", "10\u2013500 Hz"}, {"none", "none"}},
         "20-450", true},
        {"lowpass", OptionType::kNumber, "Envelope low-pass (Hz)", "6", {}, "6", true},
        {"window", OptionType::kNumber, "RMS window (s)", "0.05", {}, "0.05", true},
        {"mean", OptionType::kRange, "Mean removed", "of every sample", {{"all", "of every sample"}, {"none", "none"}}, "all", true},
        {"norm", OptionType::kRange, "Normalised", "none", {{"none", "none"}, {"peak", "to its peak"}}, "none", true},
        {"peak", OptionType::kNumber, "Peak (MVC)", "none", {}, nullptr, true},
        {"mvc", OptionType::kText, "MVC trial", "none", {}, nullptr, true}},
       {{"emg", "", false}},
       0},
  };
}

// "" when `value` is valid for `o`, else the error (its code, the value, the sentence).
SpecError check_option(const OptionDef& o, const std::string& value) {
  using spec_detail::error;
  double v = 0;
  switch (o.type) {
    case OptionType::kSequence: {
      Sequence s;
      if (parse_sequence(value, &s)) return {};
      return error("BAD_SEQUENCE", "The rotation sequence '" + value + "' is not one of the 24.", {{"value", value}});
    }
    case OptionType::kCutoff:
      if (spec_detail::parse_hz(value, &v)) return {};
      return error("BAD_CUTOFF", "The low-pass cutoff '" + value + "' must be a number of Hz (0 for no filter).", {{"value", value}});
    case OptionType::kSeconds:
      if (spec_detail::parse_hz(value, &v)) return {};
      return error("BAD_MAX_GAP", "The longest gap '" + value + "' must be a number of seconds, 0 or more.", {{"value", value}});
    case OptionType::kMass:
      if (spec_detail::parse_hz(value, &v)) return {};
      return error("BAD_MASS", "The body mass '" + value + "' must be a number of kg (0 for forces in N).", {{"value", value}});
    case OptionType::kNumber:
      if (spec_detail::parse_hz(value, &v)) return {};
      return error("BAD_OPTION", "The " + std::string(o.name) + " '" + value + "' must be a number, 0 or more.", {{"value", value}});
    case OptionType::kText:
      // A SPEC's fields are split at ':'.
      if (value.find(':') == std::string::npos) return {};
      return error("BAD_OPTION", "The " + std::string(o.name) + " '" + value + "' must not hold a ':'.", {{"value", value}});
    case OptionType::kRange: {
      double lo = 0, hi = 0;
      if (spec_detail::parse_range(value, &lo, &hi)) return {};
      for (const auto& [choice, text] : o.choices) {
        if (value == choice) return {};
      }
      return error("BAD_OPTION", "The " + std::string(o.name) + " '" + value + "' must be LO-HI (two numbers, the first the smaller) or one of its choices.",
                   {{"value", value}});
    }
    case OptionType::kFrame:
    case OptionType::kMethod:
    case OptionType::kWrap:
    case OptionType::kChoice:
      for (const auto& [choice, text] : o.choices) {
        if (value == choice) return {};
      }
      return error(o.type == OptionType::kFrame    ? "BAD_FRAME"
                   : o.type == OptionType::kMethod ? "BAD_METHOD"
                   : o.type == OptionType::kWrap   ? "BAD_WRAP"
                                                   : "BAD_OPTION",
                   "The " + std::string(o.name) + " '" + value + "' is not one of its choices.", {{"value", value}});
  }
  return {};
}

bool implicit(const OptionDef& o, const std::string& value) {
  if (!o.implicit) return false;
  if (o.type == OptionType::kCutoff || o.type == OptionType::kMass) {
    double v = 0;
    return spec_detail::parse_hz(value, &v) && v == 0;
  }
  if (o.type == OptionType::kNumber) {
    double v = 0, w = 0;
    return spec_detail::parse_hz(value, &v) && spec_detail::parse_hz(o.implicit, &w) && v == w;
  }
  return value == o.implicit;
}

}  // namespace

const std::vector<SpecKind>& spec_kinds() {
  static const std::vector<SpecKind> kinds = make_kinds();
  return kinds;
}

const SpecKind* find_kind(std::string_view name) {
  for (const SpecKind& k : spec_kinds()) {
    if (name == k.name) return &k;
  }
  return nullptr;
}

SpecError format_spec(const SpecRequest& request, std::string* out) {
  using spec_detail::error;
  const SpecKind* kind = find_kind(request.kind);
  if (!kind) return error("BAD_REQUEST", "There is no SPEC kind '" + request.kind + "'.", {{"kind", request.kind}});
  if (request.items.size() != kind->roles.size()) {
    return error("BAD_REQUEST",
                 "A '" + request.kind + "' SPEC names " + std::to_string(kind->roles.size()) + " item" +
                     (kind->roles.size() == 1 ? "" : "s") + ", not " + std::to_string(request.items.size()) + ".",
                 {{"kind", request.kind}});
  }
  for (const auto& [name, value] : request.options) {
    bool known = false;
    for (const OptionDef& o : kind->options) known = known || name == o.name;
    if (!known) return error("BAD_REQUEST", "A '" + request.kind + "' SPEC has no option '" + name + "'.", {{"option", name}});
  }
  std::string s = kind->name;
  for (const std::string& item : request.items) s += ":" + item;
  for (const OptionDef& o : kind->options) {
    for (const auto& [name, given] : request.options) {
      if (name != o.name) continue;
      std::string value = given;
      while (!value.empty() && value.back() == ' ') value.pop_back();
      while (!value.empty() && value.front() == ' ') value.erase(0, 1);
      if (value.empty() || implicit(o, value)) continue;
      if (SpecError e = check_option(o, value)) return e;
      s += ":" + (o.keyed ? std::string(o.name) + "=" : std::string()) + value;
    }
  }
  *out = std::move(s);
  return {};
}

}  // namespace sixdof::analysis
