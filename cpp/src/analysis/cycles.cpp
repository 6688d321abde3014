// Events from force plates, cycles between events, and series over 0-100 % of a cycle
// (events.h).
#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "events_internal.h"
#include "sixdof/events.h"

namespace sixdof::analysis {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// The frame of `feet` nearest time t, or npos.
size_t nearest_frame(const FootMarkers& feet, double t) {
  if (!feet.frames) return static_cast<size_t>(-1);
  const double* b = feet.time;
  const double* e = b + feet.frames;
  const double* it = std::lower_bound(b, e, t);
  if (it == e) return feet.frames - 1;
  if (it != b && t - it[-1] < *it - t) --it;
  return static_cast<size_t>(it - b);
}

// The side of the foot marker nearest the centre of pressure (x, y) at time t, else kGeneral.
EventContext foot_over(const FootMarkers* feet, double t, double x, double y) {
  if (!feet || !std::isfinite(x) || !std::isfinite(y)) return EventContext::kGeneral;
  const size_t k = nearest_frame(*feet, t);
  if (k == static_cast<size_t>(-1)) return EventContext::kGeneral;
  double best = std::numeric_limits<double>::infinity();
  EventContext side = EventContext::kGeneral;
  for (const FootMarker& m : feet->markers) {
    if (m.tracked && !m.tracked[k]) continue;
    const double d = std::hypot(m.x[k] - x, m.y[k] - y);
    if (d < best) best = d, side = m.side;
  }
  return side;
}

EventContext plate_side(const std::string& name) {
  const std::string s = lower(name);
  if (s.find("left") != std::string::npos) return EventContext::kLeft;
  if (s.find("right") != std::string::npos) return EventContext::kRight;
  return EventContext::kGeneral;
}

GaitEvent detected(EventRole role, EventContext context, const PlateForce& plate, size_t k) {
  return detected_event(event_name(role, context), context, plate.time, plate.frame, k);
}

}  // namespace

CopFrame cop_frame(const ForcePlate& plate) {
  CopFrame f;
  if (plate.coordinates == PlateCoordinates::kLab) return f;
  // Corners +x+y, -x+y, -x-y, +x-y: x from the NEGX to the POSX pair, y from NEGY to POSY.
  const auto& c = plate.corners;
  std::array<double, 3> x{}, y{};
  for (int k = 0; k < 3; ++k) {
    f.origin[k] = (c[0][k] + c[1][k] + c[2][k] + c[3][k]) / 4;
    x[k] = c[0][k] + c[3][k] - c[1][k] - c[2][k];
    y[k] = c[0][k] + c[1][k] - c[2][k] - c[3][k];
  }
  const double nx = std::hypot(x[0], x[1], x[2]), ny = std::hypot(y[0], y[1], y[2]);
  if (!(nx > 1e-6) || !(ny > 1e-6) || !std::isfinite(f.origin[0] + f.origin[1] + f.origin[2])) {
    f.known = false;
    return f;
  }
  for (int k = 0; k < 3; ++k) f.x[k] = x[k] / nx, f.y[k] = y[k] / ny;
  return f;
}

FootMarkers foot_markers(const Capture& capture) {
  FootMarkers feet;
  feet.time = capture.time.data();
  feet.frames = capture.frame_count();
  for (const Marker& m : capture.markers) {
    const EventContext side = foot_marker_side(m.name);
    if (side == EventContext::kGeneral || m.x.size() != feet.frames || m.tracked.size() != feet.frames) continue;
    feet.markers.push_back({side, m.x.data(), m.y.data(), m.tracked.data()});
  }
  return feet;
}

std::vector<GaitEvent> plate_events(const PlateForce& plate, const FootMarkers* feet, const ContactOptions& options,
                                    std::string* warning) {
  std::vector<GaitEvent> out;
  const Contacts c = detect_contacts(plate.vertical, plate.time, plate.samples, options);
  if (!c.error.empty()) {
    if (warning) *warning = "The plate '" + plate.name + "': " + c.error;
    return out;
  }
  const auto cop = [&](const double* a, size_t k) { return a ? a[k] : kNaN; };
  const CopFrame& f = plate.cop_frame;
  for (const Contact& contact : c.contacts) {
    const size_t mid = (contact.on + contact.off) / 2;
    const double u = cop(plate.cop_x, mid), v = cop(plate.cop_y, mid);
    const double x = f.known ? f.origin[0] + f.x[0] * u + f.y[0] * v : kNaN;
    const double y = f.known ? f.origin[1] + f.x[1] * u + f.y[1] * v : kNaN;
    EventContext side = foot_over(feet, plate.time[mid], x, y);
    if (side == EventContext::kGeneral) side = plate_side(plate.name);
    out.push_back(detected(EventRole::kContact, side, plate, contact.on));
    if (contact.off < plate.samples) out.push_back(detected(EventRole::kOff, side, plate, contact.off));
  }
  return out;
}

std::vector<GaitEvent> plate_events(const Capture& force, const Capture* markers, const ContactOptions& options,
                                    std::vector<std::string>* warnings) {
  std::vector<GaitEvent> out;
  const size_t n = force.frame_count();
  const FootMarkers feet = markers ? foot_markers(*markers) : FootMarkers{};
  const auto column = [&](int32_t i) {
    return i >= 0 && static_cast<size_t>(i) < force.channels.size() && force.channels[i].values.size() == n
               ? force.channels[i].values.data()
               : nullptr;
  };
  for (const ForcePlate& fp : force.force_plates) {
    const PlateForce plate{fp.name, cop_frame(fp), column(fp.force[2]), column(fp.cop[0]), column(fp.cop[1]), force.time.data(), force.frame.data(), n};
    if (!plate.vertical || force.time.size() != n) {
      if (warnings) warnings->push_back("The plate '" + fp.name + "' has no vertical force (Force_Z) column.");
      continue;
    }
    std::string warning;
    for (GaitEvent& e : plate_events(plate, &feet, options, &warning)) out.push_back(std::move(e));
    if (!warning.empty() && warnings) warnings->push_back(warning);
  }
  std::stable_sort(out.begin(), out.end(), [](const GaitEvent& a, const GaitEvent& b) { return a.time < b.time; });
  return out;
}

Cycles find_cycles(const std::vector<GaitEvent>& events, std::string_view by, std::string_view middle) {
  Cycles out;
  std::vector<const GaitEvent*> starts, middles;
  for (const GaitEvent& e : events) {
    if (e.name == by) starts.push_back(&e);
    if (!middle.empty() && e.name == middle) middles.push_back(&e);
  }
  const auto earlier = [](const GaitEvent* a, const GaitEvent* b) { return a->time < b->time; };
  std::stable_sort(starts.begin(), starts.end(), earlier);
  std::stable_sort(middles.begin(), middles.end(), earlier);
  for (size_t i = 0; i < starts.size(); ++i) {
    for (size_t j = i + 1; j < starts.size(); ++j) {
      if (starts[j]->context != starts[i]->context) continue;
      Cycle c{starts[i]->time, starts[j]->time, -1, starts[i]->context};
      for (const GaitEvent* m : middles) {
        if (m->context == c.context && m->time > c.start && m->time < c.end) {
          c.middle = m->time;
          break;
        }
      }
      if (c.end > c.start) out.cycles.push_back(c);
      break;
    }
  }
  if (out.cycles.empty()) {
    out.error = starts.empty() ? "No event is named '" + std::string(by) + "': no cycles."
                               : "Only one event named '" + std::string(by) + "' in each context: a cycle needs two.";
  }
  return out;
}

void normalise_cycle(const double* values, const double* time, size_t n, double start, double end, size_t points,
                     double* out) {
  const double step = points > 1 ? (end - start) / static_cast<double>(points - 1) : 0;
  // The first sample at or after each point: found once by bisection, then walked forward, as the
  // points increase (a cycle of 101 points over 100 samples costs as much as the samples).
  size_t j = static_cast<size_t>(std::lower_bound(time, time + n, start) - time);
  for (size_t i = 0; i < points; ++i) {
    const double x = i + 1 == points ? end : start + static_cast<double>(i) * step;
    while (j < n && time[j] < x) ++j;
    out[i] = kNaN;
    if (j == n) continue;
    if (time[j] == x) {
      out[i] = values[j];
      continue;
    }
    if (j == 0 || !std::isfinite(values[j]) || !std::isfinite(values[j - 1])) continue;
    const double t0 = time[j - 1], t1 = time[j], v0 = values[j - 1], v1 = values[j];
    out[i] = v0 + (x - t0) * ((v1 - v0) / (t1 - t0));  // as numpy.interp writes it
  }
}

CycleExtremes cycle_extremes(const double* values, const double* time, size_t n, double start, double end) {
  CycleExtremes out;
  const double span = end - start;
  for (size_t j = static_cast<size_t>(std::lower_bound(time, time + n, start) - time); j < n && time[j] <= end; ++j) {
    const double v = values[j];
    if (!std::isfinite(v)) continue;
    const double at = span > 0 ? (time[j] - start) / span * 100 : 0;
    if (!out.samples || v < out.min) out.min = v, out.min_at = at;
    if (!out.samples || v > out.max) out.max = v, out.max_at = at;
    ++out.samples;
  }
  return out;
}

void ensemble(const double* curves, size_t cycles, size_t points, double* mean, double* sd, size_t* count) {
  for (size_t i = 0; i < points; ++i) {
    double sum = 0;
    size_t m = 0;
    for (size_t c = 0; c < cycles; ++c) {
      const double v = curves[c * points + i];
      if (std::isfinite(v)) sum += v, ++m;
    }
    count[i] = m;
    mean[i] = sd[i] = kNaN;
    if (!m) continue;
    const double mu = sum / static_cast<double>(m);
    double ss = 0;
    for (size_t c = 0; c < cycles; ++c) {
      const double v = curves[c * points + i];
      if (std::isfinite(v)) ss += (v - mu) * (v - mu);
    }
    mean[i] = mu;
    sd[i] = m > 1 ? std::sqrt(ss / static_cast<double>(m - 1)) : 0;
  }
}

Ensemble ensemble(const std::vector<std::vector<double>>& curves) {
  Ensemble e;
  const size_t points = curves.empty() ? 0 : curves[0].size();
  std::vector<double> flat(curves.size() * points, kNaN);
  for (size_t c = 0; c < curves.size(); ++c) std::copy_n(curves[c].begin(), std::min(points, curves[c].size()), flat.begin() + c * points);
  e.mean.resize(points);
  e.sd.resize(points);
  e.count.resize(points);
  ensemble(flat.data(), curves.size(), points, e.mean.data(), e.sd.data(), e.count.data());
  return e;
}

}  // namespace sixdof::analysis
