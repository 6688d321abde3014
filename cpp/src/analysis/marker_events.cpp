// Foot contacts from heel and toe markers (events.h marker_events; Zeni, Richards and Higginson
// 2008, "Two simple methods for determining gait events during treadmill and overground walking
// using kinematic data"): the pelvis's centre, the direction of progression, and per foot the
// stretches where the heel and the toe move back relative to the pelvis along it (stance).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "events_internal.h"
#include "sixdof/events.h"

namespace sixdof::analysis {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// mm: less movement than this, of the pelvis and of the heels about it, is standing still.
constexpr double kStill = 100;

bool at(const MarkerPath& m, size_t k) {
  return m.x && (!m.tracked || m.tracked[k]) && std::isfinite(m.x[k]) && std::isfinite(m.y[k]) &&
         (!m.z || std::isfinite(m.z[k]));
}

// The pelvis's horizontal centre at each frame (NaN where no pelvis marker is tracked): the mean
// of its markers; where some are untracked, the tracked ones less their mean offset from the
// centre over the frames where all are (none: no offset), so that a gap in one marker does not
// move the centre by half the pelvis's width.
void pelvis_centre(const GaitMarkers& g, std::vector<double>* cx, std::vector<double>* cy) {
  const size_t n = g.frames, m = g.pelvis.size();
  std::vector<double> ox(m, 0), oy(m, 0);
  size_t all = 0;
  for (size_t k = 0; k < n; ++k) {
    if (!std::all_of(g.pelvis.begin(), g.pelvis.end(), [&](const MarkerPath& p) { return at(p, k); })) continue;
    double sx = 0, sy = 0;
    for (const MarkerPath& p : g.pelvis) sx += p.x[k], sy += p.y[k];
    for (size_t i = 0; i < m; ++i) ox[i] += g.pelvis[i].x[k] - sx / m, oy[i] += g.pelvis[i].y[k] - sy / m;
    ++all;
  }
  for (size_t i = 0; all && i < m; ++i) ox[i] /= all, oy[i] /= all;
  cx->assign(n, kNaN);
  cy->assign(n, kNaN);
  for (size_t k = 0; k < n; ++k) {
    double sx = 0, sy = 0;
    size_t count = 0;
    for (size_t i = 0; i < m; ++i) {
      if (!at(g.pelvis[i], k)) continue;
      sx += g.pelvis[i].x[k] - ox[i], sy += g.pelvis[i].y[k] - oy[i];
      ++count;
    }
    if (count) (*cx)[k] = sx / count, (*cy)[k] = sy / count;
  }
}

// "+X", "-Y": the lab axis nearest a horizontal direction.
std::string axis_name(double x, double y) {
  if (std::abs(x) >= std::abs(y)) return x >= 0 ? "+X" : "-X";
  return y >= 0 ? "+Y" : "-Y";
}

// The heels' horizontal positions about the pelvis, frame by frame (both feet, where defined).
struct HeelCloud {
  std::vector<double> rx, ry;
};
HeelCloud heel_cloud(const GaitMarkers& g, const std::vector<double>& cx, const std::vector<double>& cy) {
  HeelCloud c;
  for (const MarkerPath& h : g.heel) {
    for (size_t k = 0; k < g.frames; ++k) {
      if (at(h, k) && std::isfinite(cx[k])) c.rx.push_back(h.x[k] - cx[k]), c.ry.push_back(h.y[k] - cy[k]);
    }
  }
  return c;
}

// The unit axis along which the cloud spreads most (the 2 x 2 covariance's larger eigenvector),
// and the spread along it (max - min).
void principal_axis(const HeelCloud& c, double* ex, double* ey, double* range) {
  const size_t n = c.rx.size();
  double mx = 0, my = 0;
  for (size_t i = 0; i < n; ++i) mx += c.rx[i] / n, my += c.ry[i] / n;
  double sxx = 0, syy = 0, sxy = 0;
  for (size_t i = 0; i < n; ++i) {
    const double dx = c.rx[i] - mx, dy = c.ry[i] - my;
    sxx += dx * dx, syy += dy * dy, sxy += dx * dy;
  }
  const double angle = 0.5 * std::atan2(2 * sxy, sxx - syy);
  *ex = std::cos(angle), *ey = std::sin(angle);
  double lo = INFINITY, hi = -INFINITY;
  for (size_t i = 0; i < n; ++i) {
    const double p = c.rx[i] * *ex + c.ry[i] * *ey;
    lo = std::min(lo, p), hi = std::max(hi, p);
  }
  *range = n ? hi - lo : 0;
}

// +1 where the heels move along (ex, ey) about the pelvis while raised above their median height
// (in swing), more than against it; else -1.
int swing_sign(const GaitMarkers& g, const std::vector<double>& cx, const std::vector<double>& cy, double ex, double ey) {
  double sum = 0;
  for (const MarkerPath& h : g.heel) {
    if (!h.x || !h.z) continue;
    std::vector<double> z;
    for (size_t k = 0; k < g.frames; ++k) {
      if (at(h, k)) z.push_back(h.z[k]);
    }
    if (z.empty()) continue;
    std::nth_element(z.begin(), z.begin() + z.size() / 2, z.end());
    const double median = z[z.size() / 2];
    for (size_t k = 0; k + 1 < g.frames; ++k) {
      if (!at(h, k) || !at(h, k + 1) || !std::isfinite(cx[k]) || !std::isfinite(cx[k + 1])) continue;
      const double move = (h.x[k + 1] - cx[k + 1] - h.x[k] + cx[k]) * ex + (h.y[k + 1] - cy[k + 1] - h.y[k] + cy[k]) * ey;
      sum += move * (h.z[k] - median);
    }
  }
  return sum < 0 ? -1 : 1;
}

// The direction of progression (events.h Progression); `error` where the pelvis and the heels
// stand still.
Progression progression(const GaitMarkers& g, const std::vector<double>& cx, const std::vector<double>& cy,
                        std::string* error) {
  Progression p;
  size_t first = g.frames, last = 0;
  for (size_t k = 0; k < g.frames; ++k) {
    if (std::isfinite(cx[k])) first = std::min(first, k), last = k;
  }
  const double dx = first < g.frames ? cx[last] - cx[first] : 0, dy = first < g.frames ? cy[last] - cy[first] : 0;
  const double travel = std::hypot(dx, dy);
  double ex = 0, ey = 0, spread = 0;
  principal_axis(heel_cloud(g, cx, cy), &ex, &ey, &spread);
  if (travel < kStill && spread < kStill) {
    char buf[240];
    std::snprintf(buf, sizeof buf,
                  "No direction of progression: the pelvis moves %.0f mm and the heels %.0f mm about it (less than %g mm).",
                  travel, spread, kStill);
    *error = buf;
    return p;
  }
  if (travel > spread) {
    p.x = dx / travel, p.y = dy / travel;
  } else {
    const int sign = swing_sign(g, cx, cy, ex, ey);
    p.x = sign * ex, p.y = sign * ey, p.treadmill = true;
  }
  p.name = axis_name(p.x, p.y);
  return p;
}

// A marker's position about the pelvis along the progression, each frame (NaN where undefined).
std::vector<double> along(const GaitMarkers& g, const MarkerPath& m, const std::vector<double>& cx,
                          const std::vector<double>& cy, const Progression& p) {
  std::vector<double> out(g.frames, kNaN);
  for (size_t k = 0; k < g.frames; ++k) {
    if (at(m, k) && std::isfinite(cx[k])) out[k] = (m.x[k] - cx[k]) * p.x + (m.y[k] - cy[k]) * p.y;
  }
  return out;
}

// Whether a position moves back from each frame to the next (kIn), forward or not at all (kOut).
std::vector<SampleState> moving_back(const std::vector<double>& a) {
  std::vector<SampleState> state(a.size(), SampleState::kUndefined);
  for (size_t k = 0; k + 1 < a.size(); ++k) {
    if (std::isfinite(a[k]) && std::isfinite(a[k + 1])) state[k] = a[k + 1] < a[k] ? SampleState::kIn : SampleState::kOut;
  }
  return state;
}

// The frame of the most forward (sign +1) or most backward (-1) position in [from, to]: where a
// stretch moving back began in noise (short spells forward merged into it), its highest point,
// not the first of its wiggles.
size_t extreme(const std::vector<double>& a, size_t from, size_t to, int sign) {
  size_t best = from;
  for (size_t k = from; k <= to && k < a.size(); ++k) {
    if (std::isfinite(a[k]) && (!std::isfinite(a[best]) || sign * (a[k] - a[best]) > 0)) best = k;
  }
  return best;
}

GaitEvent detected(EventRole role, EventContext side, const GaitMarkers& g, size_t k) {
  return detected_event(event_name(role, side), side, g.time, g.frame, k);
}

// One foot's strikes (the heel's stretches moving back start at its maxima) and offs (the toe's
// end at its minima), each the extreme of its stretch; a warning where it has none.
void foot_events(const GaitMarkers& g, int s, const std::vector<double>& cx, const std::vector<double>& cy,
                 const Progression& p, const ContactOptions& o, MarkerEvents* out) {
  const EventContext side = s == 0 ? EventContext::kLeft : EventContext::kRight;
  const std::string foot = s == 0 ? "left" : "right";
  if (!g.heel[s].x || !g.toe[s].x) {
    out->warnings.push_back("No " + foot + " " + (g.heel[s].x ? "toe" : "heel") + " marker: no " + foot + " foot contacts.");
    return;
  }
  size_t found = 0;
  const std::vector<double> heel = along(g, g.heel[s], cx, cy, p), toe = along(g, g.toe[s], cx, cy, p);
  for (const Stretch& st : stretches(moving_back(heel), g.time, o.min_contact, o.min_flight)) {
    if (!st.clean_on) continue;
    out->events.push_back(detected(EventRole::kContact, side, g, extreme(heel, st.on, st.off - 1, +1)));
    ++found;
  }
  for (const Stretch& st : stretches(moving_back(toe), g.time, o.min_contact, o.min_flight)) {
    if (!st.clean_off) continue;
    out->events.push_back(detected(EventRole::kOff, side, g, extreme(toe, st.on + 1, st.off, -1)));
    ++found;
  }
  if (!found) {
    char buf[300];
    std::snprintf(buf, sizeof buf,
                  "No %s foot contact found: the heel and toe never move back along %s relative to the pelvis for "
                  "%g s or more between two tracked turns.",
                  foot.c_str(), p.name.c_str(), o.min_contact);
    out->warnings.push_back(buf);
  }
}

}  // namespace

MarkerEvents marker_events(const GaitMarkers& g, const ContactOptions& options) {
  MarkerEvents out;
  if (g.pelvis.empty() || (!g.heel[0].x && !g.heel[1].x)) {
    out.error = g.pelvis.empty() ? "No pelvis markers: no direction of progression."
                                 : "No heel marker (a name such as LHEE, L_Heel, RHEE): no foot contacts.";
    return out;
  }
  std::vector<double> cx, cy;
  pelvis_centre(g, &cx, &cy);
  out.progression = progression(g, cx, cy, &out.error);
  if (!out.error.empty()) return out;
  for (int s = 0; s < 2; ++s) foot_events(g, s, cx, cy, out.progression, options, &out);
  std::stable_sort(out.events.begin(), out.events.end(), [](const GaitEvent& a, const GaitEvent& b) { return a.time < b.time; });
  if (out.events.empty()) {
    for (const std::string& w : out.warnings) out.error += (out.error.empty() ? "" : " ") + w;
    out.warnings.clear();
  }
  return out;
}

MarkerEvents marker_events(const Capture& capture, const GaitMarkerNames& names, const ContactOptions& options) {
  MarkerEvents out;
  std::vector<std::string> list;
  for (const Marker& m : capture.markers) list.push_back(m.name);
  const GaitMarkerPick pick = pick_gait_markers(list, names);
  if (!pick.error.empty()) {
    out.error = pick.error;
    return out;
  }
  const size_t n = capture.frame_count();
  const auto path = [&](int i) {
    if (i < 0) return MarkerPath{};
    const Marker& m = capture.markers[i];
    const bool whole = m.x.size() == n && m.y.size() == n && m.z.size() == n && m.tracked.size() == n;
    return whole ? MarkerPath{m.x.data(), m.y.data(), m.z.data(), m.tracked.data()} : MarkerPath{};
  };
  GaitMarkers g;
  g.time = capture.time.data();
  g.frame = capture.frame.data();
  g.frames = capture.time.size() == n ? n : 0;
  for (int s = 0; s < 2; ++s) g.heel[s] = path(pick.heel[s]), g.toe[s] = path(pick.toe[s]);
  for (int i : pick.pelvis) {
    if (const MarkerPath p = path(i); p.x) g.pelvis.push_back(p);
  }
  return marker_events(g, options);
}

}  // namespace sixdof::analysis
