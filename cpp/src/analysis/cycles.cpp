// Events from force plates, cycles between events, and series over 0-100 % of a cycle
// (events.h).
#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "sixdof/events.h"

namespace sixdof::analysis {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// The side a foot marker's name says ("R_heel_T", "LHEE", "L_toe", "RMT5"), else kGeneral.
EventContext foot_marker_side(const std::string& name) {
  const std::string s = lower(name);
  bool foot = false;
  for (const char* part : {"hee", "toe", "ank", "foot", "mt", "met", "latfoot"}) foot = foot || s.find(part) != std::string::npos;
  if (!foot || s.empty()) return EventContext::kGeneral;
  if (s.rfind("left", 0) == 0 || s[0] == 'l') return EventContext::kLeft;
  if (s.rfind("right", 0) == 0 || s[0] == 'r') return EventContext::kRight;
  return EventContext::kGeneral;
}

// The frame of `markers` nearest time t (its time base increasing), or npos.
size_t nearest_frame(const Capture& markers, double t) {
  const Array<double>& time = markers.time;
  if (time.size() == 0) return static_cast<size_t>(-1);
  const double* b = time.data();
  const double* e = b + time.size();
  const double* it = std::lower_bound(b, e, t);
  if (it == e) return time.size() - 1;
  if (it != b && t - it[-1] < *it - t) --it;
  return static_cast<size_t>(it - b);
}

// The side of the foot marker nearest the centre of pressure (x, y) at time t, else kGeneral.
EventContext foot_over(const Capture* markers, double t, double x, double y) {
  if (!markers || !std::isfinite(x) || !std::isfinite(y)) return EventContext::kGeneral;
  const size_t k = nearest_frame(*markers, t);
  if (k == static_cast<size_t>(-1)) return EventContext::kGeneral;
  double best = std::numeric_limits<double>::infinity();
  EventContext side = EventContext::kGeneral;
  for (const Marker& m : markers->markers) {
    const EventContext s = foot_marker_side(m.name);
    if (s == EventContext::kGeneral || k >= m.x.size() || !m.tracked[k]) continue;
    const double d = std::hypot(m.x[k] - x, m.y[k] - y);
    if (d < best) best = d, side = s;
  }
  return side;
}

EventContext plate_side(const std::string& name) {
  const std::string s = lower(name);
  if (s.find("left") != std::string::npos) return EventContext::kLeft;
  if (s.find("right") != std::string::npos) return EventContext::kRight;
  return EventContext::kGeneral;
}

GaitEvent detected(EventRole role, EventContext context, const Capture& force, size_t k) {
  GaitEvent e;
  e.name = event_name(role, context);
  e.context = context;
  e.time = force.time[k];
  e.frame = force.frame[k];
  e.source = EventSource::kDetected;
  return e;
}

}  // namespace

std::vector<GaitEvent> plate_events(const Capture& force, const Capture* markers, const ContactOptions& options,
                                    std::vector<std::string>* warnings) {
  std::vector<GaitEvent> out;
  const size_t n = force.frame_count();
  for (const ForcePlate& plate : force.force_plates) {
    const int32_t fz = plate.force[2];
    if (fz < 0 || static_cast<size_t>(fz) >= force.channels.size() || force.channels[fz].values.size() != n || force.time.size() != n) {
      if (warnings) warnings->push_back("The plate '" + plate.name + "' has no vertical force (Force_Z) column.");
      continue;
    }
    const Contacts c = detect_contacts(force.channels[fz].values.data(), force.time.data(), n, options);
    if (!c.error.empty()) {
      if (warnings) warnings->push_back("The plate '" + plate.name + "': " + c.error);
      continue;
    }
    const auto cop = [&](int axis, size_t k) {
      const int32_t i = plate.cop[axis];
      return i >= 0 && static_cast<size_t>(i) < force.channels.size() && k < force.channels[i].values.size() ? force.channels[i].values[k] : kNaN;
    };
    for (const Contact& contact : c.contacts) {
      const size_t mid = (contact.on + contact.off) / 2;
      EventContext side = foot_over(markers, force.time[mid], cop(0, mid), cop(1, mid));
      if (side == EventContext::kGeneral) side = plate_side(plate.name);
      out.push_back(detected(EventRole::kContact, side, force, contact.on));
      if (contact.off < n) out.push_back(detected(EventRole::kOff, side, force, contact.off));
    }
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
  for (size_t i = 0; i < points; ++i) {
    const double x = i + 1 == points ? end : start + static_cast<double>(i) * step;
    out[i] = kNaN;
    const double* k = std::lower_bound(time, time + n, x);
    if (k == time + n) continue;
    const size_t j = static_cast<size_t>(k - time);
    if (*k == x) {
      out[i] = values[j];
      continue;
    }
    if (j == 0 || !std::isfinite(values[j]) || !std::isfinite(values[j - 1])) continue;
    const double t0 = time[j - 1], t1 = time[j], v0 = values[j - 1], v1 = values[j];
    out[i] = v0 + (x - t0) * ((v1 - v0) / (t1 - t0));  // as numpy.interp writes it
  }
}

Ensemble ensemble(const std::vector<std::vector<double>>& curves) {
  Ensemble e;
  const size_t points = curves.empty() ? 0 : curves[0].size();
  e.mean.assign(points, kNaN);
  e.sd.assign(points, kNaN);
  e.count.assign(points, 0);
  for (size_t i = 0; i < points; ++i) {
    double sum = 0;
    size_t m = 0;
    for (const auto& c : curves) {
      if (i < c.size() && std::isfinite(c[i])) sum += c[i], ++m;
    }
    e.count[i] = m;
    if (!m) continue;
    const double mean = sum / static_cast<double>(m);
    double ss = 0;
    for (const auto& c : curves) {
      if (i < c.size() && std::isfinite(c[i])) ss += (c[i] - mean) * (c[i] - mean);
    }
    e.mean[i] = mean;
    e.sd[i] = m > 1 ? std::sqrt(ss / static_cast<double>(m - 1)) : 0;
  }
  return e;
}

}  // namespace sixdof::analysis
