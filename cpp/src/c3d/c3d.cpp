// The C3D reader (sixdof/c3d.h): the stages in c3d/ put together. Bytes -> the header and the
// parameter section (parameters.h) -> a layout of the frames checked against the file's length
// -> markers, analog channels and ROTATION bodies (frames.h) -> force plates (plates.h) -> the
// Captures of the TSV exports of one measurement. Format notes: docs/c3d.md.

#include "sixdof/c3d.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <new>
#include <string>
#include <string_view>
#include <utility>

#include "c3d/frames.h"
#include "c3d/parameters.h"
#include "c3d/plates.h"
#include "reader/diagnostics.h"

namespace sixdof {

namespace {

using c3d::Bytes;
using c3d::Parameter;
using c3d::Parameters;

constexpr uint64_t kBlock = 512;

std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

std::string lower(std::string s) {
  for (char& c : s) {
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  }
  return s;
}

std::string mb(uint64_t bytes) { return std::to_string((bytes + (1u << 20) - 1) >> 20) + " MB"; }

// Every parameter as a key "GROUP:NAME" with its values as text, after the reader's own keys.
std::vector<KeyValue> parameter_keys(const Parameters& params, std::vector<KeyValue> own) {
  for (const Parameter& p : params.list) {
    KeyValue kv;
    kv.key = p.group + ":" + p.name;
    if (p.type == -1) {
      kv.values = p.strings;
    } else {
      kv.values.reserve(p.numbers.size());
      for (double v : p.numbers) kv.values.push_back(number_text(v));
    }
    own.push_back(std::move(kv));
  }
  return own;
}

// Names for n items from a label list (LABELS, LABELS2, ...): the missing ones from `fallback`
// and their number.
std::vector<std::string> names_for(std::vector<std::string> labels, size_t n, const char* fallback) {
  labels.resize(n < labels.size() ? labels.size() : n);
  for (size_t i = 0; i < n; ++i) {
    if (labels[i].empty()) labels[i] = std::string(fallback) + " " + std::to_string(i + 1);
  }
  labels.resize(n);
  return labels;
}

// Frame numbers from `first` and time (frame - 1) / rate, as the TSV exports count them.
void frames_and_time(size_t n, int64_t first, double rate, Capture* c) {
  c->frame.resize(n);
  c->time.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const int64_t f = first + static_cast<int64_t>(i);
    c->frame[i] = static_cast<int32_t>(f);
    c->time[i] = rate > 0 ? static_cast<double>(f - 1) / rate : static_cast<double>(f - 1);
  }
}

// The events: the EVENT group (times as minutes and seconds, labels, contexts), else the
// header's. A context other than General goes before the label ("Left Foot Strike"), as QTM
// names its events, so the events' meaning (events.h) reads side and role from the name.
std::vector<Event> read_events(const Parameters& params, const c3d::Header& h, double rate) {
  std::vector<Event> out;
  const auto add = [&](std::string label, const std::string& context, double time) {
    const std::string side = lower(context);
    if (!context.empty() && side != "general" && lower(label).rfind(side, 0) != 0) label = context + " " + label;
    Event e;
    e.name = std::move(label);
    e.time = time;
    e.frame = rate > 0 ? static_cast<int64_t>(std::llround(time * rate)) + 1 : 0;
    out.push_back(std::move(e));
  };
  const std::vector<double> times = params.numbers("EVENT", "TIMES");
  if (!times.empty()) {
    const std::vector<std::string> labels = params.strings("EVENT", "LABELS");
    const std::vector<std::string> contexts = params.strings("EVENT", "CONTEXTS");
    size_t n = times.size() / 2;
    if (const Parameter* used = params.find("EVENT", "USED")) {
      const double u = used->count(0, 0);
      if (u >= 0 && u < static_cast<double>(n)) n = static_cast<size_t>(u);
    }
    for (size_t i = 0; i < n; ++i) {
      const double t = times[2 * i] * 60 + times[2 * i + 1];
      if (!std::isfinite(t)) continue;
      add(i < labels.size() ? labels[i] : "Event " + std::to_string(i + 1), i < contexts.size() ? contexts[i] : "", t);
    }
    return out;
  }
  for (const c3d::Header::Event& e : h.events) {
    if (std::isfinite(e.time)) add(e.label, "", e.time);
  }
  return out;
}

struct Reading {
  Bytes bytes;
  C3dOptions options;
  reader::Diagnostics diag;
  c3d::Header header;
  Parameters params;
  C3d out;

  Reading(const char* data, size_t size, C3dOptions o) : options(o), diag(o.max_warnings) {
    bytes.data = reinterpret_cast<const uint8_t*>(data);
    bytes.size = size;
  }

  void quirk(std::string message) { diag.warn(WarningCode::kFormatQuirk, 0, std::move(message)); }

  // POINT:UNITS to millimetres, and what the C3D_POINT_UNITS key says of it.
  double point_units(std::string* said) {
    const std::vector<std::string> u = params.strings("POINT", "UNITS");
    const std::string unit = u.empty() ? std::string() : lower(u[0]);
    if (unit == "m" || unit == "cm") {
      *said = unit + ", converted to mm";
      return unit == "m" ? 1000 : 10;
    }
    if (unit == "mm") {
      *said = "mm";
      return 1;
    }
    if (unit.empty()) {
      *said = "not given, read as mm";
    } else {
      *said = "'" + u[0] + "', read as mm";
      quirk("POINT:UNITS is '" + u[0] + "', which is not mm, cm or m; the points were read as millimetres.");
    }
    return 1;
  }

  // The frame count: the header's first and last frame; where those 16 bits do not hold it (the
  // last frame 65535, or a longer count elsewhere), TRIAL:ACTUAL_START_FIELD / ACTUAL_END_FIELD
  // (two 16-bit words each) or POINT:FRAMES (a float, or int16 read as unsigned). A POINT:FRAMES
  // that merely disagrees with the header is not trusted (sample_13's says one frame more).
  uint64_t claimed_frames(int64_t* first) {
    *first = header.first_frame;
    const uint64_t n = header.last_frame >= header.first_frame ? header.last_frame - header.first_frame + 1u : 0;
    const auto longer = [&](double v) { return v > static_cast<double>(n) && (v > 65535 || header.last_frame == 65535); };
    const Parameter* s = params.find("TRIAL", "ACTUAL_START_FIELD");
    const Parameter* e = params.find("TRIAL", "ACTUAL_END_FIELD");
    if (s && e && s->numbers.size() >= 2 && e->numbers.size() >= 2) {
      const double start = s->count(0, 0) + 65536 * s->count(1, 0);
      const double end = e->count(0, 0) + 65536 * e->count(1, 0);
      if (longer(end - start + 1)) {
        *first = static_cast<int64_t>(start);
        return static_cast<uint64_t>(end - start + 1);
      }
    }
    if (const Parameter* f = params.find("POINT", "FRAMES")) {
      const double v = f->count(0, 0);
      if (longer(v) && v < 1e15) return static_cast<uint64_t>(v);
    }
    return n;
  }

  bool fail(ErrorCode code, uint64_t offset, std::string message) {
    return diag.fail(code, 0, 0, offset, "At byte " + std::to_string(offset) + ": " + std::move(message));
  }

  bool run() {
    if (!c3d::read_header_and_parameters(bytes, diag, &header, &params)) return false;
    bytes.processor = params.processor;
    std::string units_said;
    const double to_mm = point_units(&units_said);

    c3d::FrameLayout l;
    l.to_mm = to_mm;
    l.points = header.points;
    if (const Parameter* p = params.find("POINT", "USED")) {
      if (p->count(0, 0) != header.points) {
        quirk("POINT:USED says " + number_text(p->count(0, 0)) + " points, the header " +
              std::to_string(header.points) + "; the header's count was read, as it describes the data.");
      }
    }
    const double scale = params.number("POINT", "SCALE", header.scale);
    l.floats = scale < 0;
    l.point_scale = std::isfinite(scale) && scale != 0 ? std::fabs(scale) : 1;
    const uint64_t word = l.floats ? 4 : 2;

    const uint64_t analog_values = header.analog_per_frame;
    double channels = -1;
    if (const Parameter* p = params.find("ANALOG", "USED")) channels = p->count(0, 0);
    if (channels < 0) channels = header.analog_samples ? analog_values / header.analog_samples : 0;
    l.channels = analog_values ? static_cast<size_t>(std::fmin(channels, static_cast<double>(analog_values))) : 0;
    l.samples_per_frame = l.channels ? analog_values / l.channels : 0;
    if (l.channels && l.channels * l.samples_per_frame != analog_values) {
      quirk("The header's " + std::to_string(analog_values) + " analog values per frame are not a multiple of " +
            std::to_string(l.channels) + " channels (ANALOG:USED); " + std::to_string(l.samples_per_frame) +
            " samples of each channel per frame were read.");
    }
    const std::vector<std::string> format = params.strings("ANALOG", "FORMAT");
    l.analog_unsigned = !format.empty() && lower(format[0]) == "unsigned";
    const std::vector<double> offsets = params.numbers("ANALOG", "OFFSET");
    const std::vector<double> scales = params.numbers("ANALOG", "SCALE");
    const double gen_scale = params.number("ANALOG", "GEN_SCALE", 1);
    for (size_t c = 0; c < l.channels; ++c) {
      l.analog_offset.push_back(c < offsets.size() && std::isfinite(offsets[c]) ? offsets[c] : 0);
      l.analog_scale.push_back((c < scales.size() ? scales[c] : 1) * gen_scale);
    }

    double rate = params.number("POINT", "RATE", header.rate);
    if (!(rate > 0) || !std::isfinite(rate)) rate = header.rate;
    if (!(rate > 0) || !std::isfinite(rate)) {
      rate = 0;
      diag.warn(WarningCode::kNoTimeBase, 0, "The file gives no frame rate (POINT:RATE, header): time is the frame number minus one.");
    }
    double analog_rate = rate * static_cast<double>(l.samples_per_frame);
    const double stated = params.number("ANALOG", "RATE", analog_rate);
    if (l.channels && std::fabs(stated - analog_rate) > 1e-6 * analog_rate) {
      quirk("ANALOG:RATE says " + number_text(stated) + " Hz, but the data holds " + std::to_string(l.samples_per_frame) +
            " samples per frame at " + number_text(rate) + " Hz; the analog rate was read as " + number_text(analog_rate) +
            " Hz.");
    }

    uint64_t block = header.data_block;
    const double start_param = params.number("POINT", "DATA_START", 0);
    if (block == 0 && start_param >= 1) block = static_cast<uint64_t>(start_param);
    l.frame_bytes = (uint64_t{l.points} * 4 + analog_values) * word;
    int64_t first = 1;
    const uint64_t claimed = claimed_frames(&first);
    if (l.frame_bytes && claimed) {
      if (block == 0) return fail(ErrorCode::kCorrupt, 16, "the header and POINT:DATA_START give no data block (0).");
      l.data_offset = (block - 1) * kBlock;
      if (l.data_offset >= bytes.size) {
        return fail(ErrorCode::kCorrupt, 16,
                    "the data starts at block " + std::to_string(block) + " (byte " + std::to_string(l.data_offset) +
                        "), past the end of the file of " + std::to_string(bytes.size) + " bytes.");
      }
      const uint64_t available = (bytes.size - l.data_offset) / l.frame_bytes;
      l.frames = static_cast<size_t>(claimed < available ? claimed : available);
      if (l.frames < claimed) {
        diag.warn(WarningCode::kTruncatedRow, 0,
                  "The file ends after " + std::to_string(l.frames) + " of its " + std::to_string(claimed) +
                      " frames (" + std::to_string(l.frame_bytes) + " bytes each from byte " +
                      std::to_string(l.data_offset) + "); the frames there are were read.");
      }
    }

    // ROTATION: its own data block and rate.
    c3d::RotationLayout r;
    r.to_mm = to_mm;
    double rotation_rate = 0;
    int64_t rotation_first = 1;
    if (const Parameter* used = params.find("ROTATION", "USED")) {
      r.segments = static_cast<size_t>(std::fmax(0, used->count(0, 0)));
      double ratio = params.number("ROTATION", "RATIO", 0);
      rotation_rate = params.number("ROTATION", "RATE", 0);
      if (!(ratio >= 1) && rotation_rate > 0 && rate > 0) ratio = std::round(rotation_rate / rate);
      if (!(ratio >= 1) || ratio > 1e6) ratio = 1;
      if (!(rotation_rate > 0)) rotation_rate = rate * ratio;
      const uint64_t rblock = static_cast<uint64_t>(std::fmax(0, params.number("ROTATION", "DATA_START", 0)));
      const uint64_t rframes = static_cast<uint64_t>(claimed * ratio);
      const uint64_t bytes_per_frame = uint64_t{r.segments} * 68;
      if (r.segments && rframes) {
        r.offset = rblock ? (rblock - 1) * kBlock : 0;
        if (rblock == 0 || r.offset >= bytes.size) {
          return fail(ErrorCode::kCorrupt, 0,
                      "ROTATION:DATA_START puts the rotations at block " + std::to_string(rblock) +
                          ", outside the file of " + std::to_string(bytes.size) + " bytes.");
        }
        const uint64_t available = (bytes.size - r.offset) / bytes_per_frame;
        r.frames = static_cast<size_t>(rframes < available ? rframes : available);
        if (r.frames < rframes) {
          diag.warn(WarningCode::kTruncatedRow, 0,
                    "The file ends after " + std::to_string(r.frames) + " of its " + std::to_string(rframes) +
                        " ROTATION frames; the frames there are were read.");
        }
      }
      rotation_first = (first - 1) * static_cast<int64_t>(ratio) + 1;
    }

    if (l.frames == 0 && r.frames == 0) {
      return diag.fail(ErrorCode::kNoData, 0, 0, l.data_offset,
                       "The file holds no frames: the header gives frames " + std::to_string(header.first_frame) +
                           " to " + std::to_string(header.last_frame) + " of " + std::to_string(l.frame_bytes) +
                           " bytes each, and the file's " + std::to_string(bytes.size) + " bytes hold none of them.");
    }
    const std::vector<double> plates_used = params.numbers("FORCE_PLATFORM", "USED");
    const uint64_t plates = plates_used.empty() || !(plates_used[0] > 0) ? 0 : static_cast<uint64_t>(std::fmin(plates_used[0], 65535));
    const uint64_t samples = uint64_t{l.frames} * l.samples_per_frame;
    const uint64_t need = uint64_t{l.frames} * (uint64_t{l.points} * 25 + 12) +
                          samples * (uint64_t{l.channels} * 8 + 12) + (l.channels ? plates * samples * 92 : 0) +
                          uint64_t{r.frames} * (uint64_t{r.segments} * 161 + 12);
    if (need > options.max_bytes) {
      return fail(ErrorCode::kTooLarge, 0,
                  "the file's " + std::to_string(l.frames) + " frames of " + std::to_string(l.points) + " points and " +
                      std::to_string(l.channels) + " analog channels (and " + std::to_string(r.segments) +
                      " rotations) need " + mb(need) + " of arrays, more than the " + mb(options.max_bytes) +
                      " allowed.");
    }

    Capture& pc = out.points;
    pc.kind = Kind::k3D;
    pc.markers = c3d::read_points(bytes, l);
    const std::vector<std::string> marker_names = names_for(params.strings("POINT", "LABELS"), l.points, "Point");
    for (size_t i = 0; i < l.points; ++i) pc.markers[i].name = marker_names[i];
    frames_and_time(l.frames, first, rate, &pc);
    pc.metadata.frames = static_cast<int64_t>(claimed);
    pc.metadata.markers = l.points;
    pc.metadata.analog = static_cast<int64_t>(l.channels);
    pc.metadata.frequency = rate > 0 ? rate : std::nan("");
    pc.metadata.analog_frequency = l.channels ? analog_rate : std::nan("");
    pc.metadata.marker_names = marker_names;
    pc.metadata.data_included = "3D";
    pc.events = read_events(params, header, rate);

    Capture& ac = out.analog;
    if (l.channels) {
      ac.kind = Kind::kAnalog;
      ac.channels = c3d::read_analog(bytes, l);
      const std::vector<std::string> names = names_for(params.strings("ANALOG", "LABELS"), l.channels, "Channel");
      for (size_t i = 0; i < l.channels; ++i) ac.channels[i].name = names[i];
      frames_and_time(static_cast<size_t>(samples), (first - 1) * static_cast<int64_t>(l.samples_per_frame) + 1,
                      analog_rate, &ac);
      ac.metadata.samples = static_cast<int64_t>(claimed * l.samples_per_frame);
      ac.metadata.analog = static_cast<int64_t>(l.channels);
      ac.metadata.frequency = analog_rate > 0 ? analog_rate : std::nan("");
      ac.metadata.data_included = "Analog";
      out.plates = c3d::read_plates(params, ac, to_mm, options.cop_min_force, diag);
    }

    Capture& bc = out.bodies;
    if (r.segments && r.frames) {
      bc.kind = Kind::k6D;
      bc.bodies = c3d::read_rotations(bytes, r);
      const std::vector<std::string> names = names_for(params.strings("ROTATION", "LABELS"), r.segments, "Segment");
      for (size_t i = 0; i < r.segments; ++i) bc.bodies[i].name = names[i];
      frames_and_time(r.frames, rotation_first, rotation_rate, &bc);
      bc.metadata.frames = static_cast<int64_t>(r.frames);
      bc.metadata.bodies = static_cast<int64_t>(r.segments);
      bc.metadata.frequency = rotation_rate > 0 ? rotation_rate : std::nan("");
      bc.metadata.body_names = names;
      bc.metadata.data_included = "6D";
    }

    const std::vector<KeyValue> keys = parameter_keys(
        params, {{"C3D_PROCESSOR", {c3d::processor_name(params.processor)}, 0},
                 {"C3D_STORAGE", {l.floats ? "float" : "integer"}, 0},
                 {"C3D_POINT_UNITS", {units_said}, 0}});
    for (C3dPart& part : out.parts()) part.capture->metadata.keys = keys;
    pc.warnings = diag.take_warnings();
    return true;
  }
};

}  // namespace

bool is_c3d(const char* data, size_t size) {
  return c3d::processor_byte(reinterpret_cast<const uint8_t*>(data), size) > 0;
}

bool starts_like_c3d(const char* data, size_t size) {
  if (is_c3d(data, size)) return true;
  // Byte 1 points at the parameter block: block 2 or later (block 1 is this header). A PNG's and
  // a PDF's second byte is 0x50 too: their signatures are theirs (the text reader names them).
  const std::string_view head(data, size < 8 ? size : 8);
  if (head.substr(0, 4) == "\x89PNG" || head.substr(0, 4) == "%PDF") return false;
  return size >= 2 && static_cast<uint8_t>(data[0]) >= 2 && static_cast<uint8_t>(data[1]) == 0x50 &&
         std::memchr(data, 0, size < 512 ? size : 512);
}

std::vector<C3dPart> C3d::parts() {
  std::vector<C3dPart> list{{"", &points}};
  if (!bodies.bodies.empty()) list.push_back({"_6D", &bodies});
  if (!analog.channels.empty()) list.push_back({"_a", &analog});
  for (size_t i = 0; i < plates.size(); ++i) list.push_back({"_f_" + std::to_string(i + 1), &plates[i]});
  return list;
}

C3dResult parse_c3d(const char* data, size_t size, C3dOptions options) {
  C3dResult result;
  Reading reading(data, size, options);
  bool ok = false;
  try {
    ok = reading.run();
  } catch (const std::bad_alloc&) {
    reading.diag.fail(ErrorCode::kOutOfMemory, 0, 0, 0, "The arrays of this C3D do not fit in the memory there is.");
  }
  if (ok) {
    result.c3d = std::move(reading.out);
  } else {
    result.error = reading.diag.error();
  }
  return result;
}

}  // namespace sixdof
