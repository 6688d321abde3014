// Events (events.h): what a name says, the file's EVENT lines, the stretches every detector
// finds its events in (events_internal.h), and foot contacts found in a plate's vertical force.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "sixdof/events.h"
#include "events_internal.h"

namespace sixdof::analysis {

std::string squeezed(std::string_view s) {
  std::string out;
  for (char c : s) {
    if (c == ' ' || c == '_' || c == '-' || c == '.') continue;
    out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return out;
}

bool starts(const std::string& s, std::string_view p) { return s.compare(0, p.size(), p) == 0; }

EventContext side_of(const std::string& s, std::string* rest) {
  for (auto [word, c] : {std::pair{"left", EventContext::kLeft}, std::pair{"right", EventContext::kRight}}) {
    if (starts(s, word)) {
      *rest = s.substr(std::string_view(word).size());
      return c;
    }
  }
  if (!s.empty() && (s[0] == 'l' || s[0] == 'r')) {
    *rest = s.substr(1);
    return s[0] == 'l' ? EventContext::kLeft : EventContext::kRight;
  }
  *rest = s;
  return EventContext::kGeneral;
}

namespace {

EventRole role_of(const std::string& rest) {
  for (const char* c : {"hs", "fs", "ic", "footstrike", "heelstrike", "footcontact", "initialcontact", "strike", "contact"}) {
    if (rest == c) return EventRole::kContact;
  }
  for (const char* o : {"to", "fo", "footoff", "toeoff", "off"}) {
    if (rest == o) return EventRole::kOff;
  }
  return EventRole::kOther;
}

}  // namespace

const char* context_name(EventContext c) {
  return c == EventContext::kLeft ? "Left" : c == EventContext::kRight ? "Right" : "General";
}

const char* source_name(EventSource s) {
  return s == EventSource::kFile ? "file" : s == EventSource::kDetected ? "detected" : "user";
}

const char* role_name(EventRole r) {
  return r == EventRole::kContact ? "contact" : r == EventRole::kOff ? "off" : "other";
}

EventMeaning event_meaning(std::string_view name) {
  const std::string s = squeezed(name);
  EventMeaning m;
  if (const EventRole general = role_of(s); general != EventRole::kOther && s.size() > 2) {
    m.role = general;  // "Foot Strike", "Toe Off": no side (two letters alone are too little)
    return m;
  }
  std::string rest;
  m.context = side_of(s, &rest);
  m.role = role_of(rest);
  if (m.role == EventRole::kOther) {
    // A side only where the name says it as a word: "Left turn", "R_peak"; not "Lap" or "Run".
    const std::string lower = squeezed(name.substr(0, std::min<size_t>(name.size(), 5)));
    const bool word = starts(lower, "left") || starts(lower, "right") ||
                      (name.size() > 1 && (name[1] == ' ' || name[1] == '_' || name[1] == '-'));
    if (!word) m.context = EventContext::kGeneral;
  }
  return m;
}

std::string event_name(EventRole role, EventContext context) {
  std::string name = context == EventContext::kGeneral ? "" : std::string(context_name(context)) + " ";
  return name + (role == EventRole::kOff ? "Foot Off" : role == EventRole::kContact ? "Foot Strike" : "Event");
}

std::vector<GaitEvent> file_events(const Capture& capture) {
  std::vector<GaitEvent> out;
  for (const Event& e : capture.events) {
    GaitEvent g;
    g.name = e.name;
    g.time = e.time;
    g.frame = e.frame;
    g.context = event_meaning(e.name).context;
    g.source = EventSource::kFile;
    out.push_back(std::move(g));
  }
  return out;
}

// The median of the samples in the densest window `width` wide of the sorted finite samples.
double resting_level(const double* v, size_t n, double width) {
  std::vector<double> s;
  s.reserve(n);
  for (size_t k = 0; k < n; ++k) {
    if (std::isfinite(v[k])) s.push_back(v[k]);
  }
  if (s.empty()) return std::nan("");
  std::sort(s.begin(), s.end());
  size_t best = 0, best_count = 0;
  for (size_t i = 0, j = 0; i < s.size(); ++i) {
    while (j < s.size() && s[j] - s[i] <= width) ++j;
    if (j - i > best_count) best = i, best_count = j - i;
  }
  return s[best + best_count / 2];
}

// From at most 65,536 samples evenly strided through the file: an hour at 2 kHz is not sorted for it.
double unloaded_level(const double* v, size_t n, double width) {
  constexpr size_t kMost = 65536;
  const size_t stride = (n + kMost - 1) / kMost;
  if (stride <= 1) return resting_level(v, n, width);
  std::vector<double> s;
  s.reserve(n / stride + 1);
  for (size_t k = 0; k < n; k += stride) s.push_back(v[k]);
  return resting_level(s.data(), s.size(), width);
}

bool quiet_window(const double* fz, size_t n, double level, double band, size_t* first, size_t* last) {
  size_t best = 0, best_len = 0;
  for (size_t k = 0; k < n;) {
    if (!(std::fabs(fz[k] - level) <= band)) {
      ++k;
      continue;
    }
    size_t e = k + 1;
    while (e < n && std::fabs(fz[e] - level) <= band) ++e;
    if (e - k > best_len) best = k, best_len = e - k;
    k = e;
  }
  if (!best_len) return false;
  const size_t trim = best_len / 10;
  *first = best + trim;
  *last = best + best_len - trim;
  return true;
}

double baseline_level(const double* v, size_t n, double band) {
  const double rest = unloaded_level(v, n, band);
  size_t first = 0, last = 0;
  if (!std::isfinite(rest) || !quiet_window(v, n, rest, band, &first, &last)) return rest;
  double sum = 0;
  size_t count = 0;
  for (size_t k = first; k < last; ++k) {
    if (std::isfinite(v[k])) sum += v[k], ++count;
  }
  return count ? sum / static_cast<double>(count) : rest;
}

// +1 where the samples beyond the threshold lie above `level` more than below it (summed
// distance), else -1.
int load_sign(const double* v, size_t n, double level, double threshold) {
  double above = 0, below = 0;
  for (size_t k = 0; k < n; ++k) {
    const double d = v[k] - level;
    if (d > threshold) above += d;
    if (-d > threshold) below -= d;
  }
  return below > above ? -1 : 1;
}

std::vector<Stretch> stretches(const std::vector<SampleState>& state, const double* time, double min_contact,
                               double min_flight) {
  const size_t n = state.size();
  const auto out_at = [&](size_t k) { return k < n && state[k] == SampleState::kOut; };
  std::vector<Stretch> merged;
  for (size_t k = 0; k < n;) {
    if (state[k] != SampleState::kIn) {
      ++k;
      continue;
    }
    size_t end = k + 1;
    while (end < n && state[end] == SampleState::kIn) ++end;
    // A short spell outside between two stretches does not end the first.
    if (!merged.empty() && time[k] - time[merged.back().off] < min_flight) {
      merged.back().off = end;
      merged.back().clean_off = out_at(end);
    } else {
      merged.push_back({k, end, k > 0 && out_at(k - 1), out_at(end)});
    }
    k = end;
  }
  const auto last = [&](const Stretch& s) { return time[s.off < n ? s.off : n - 1]; };
  merged.erase(std::remove_if(merged.begin(), merged.end(),
                              [&](const Stretch& s) { return last(s) - time[s.on] < min_contact; }),
               merged.end());
  return merged;
}

Contacts detect_contacts(const double* vertical, const double* time, size_t n, const ContactOptions& options) {
  Contacts out;
  // The level the plate analysis takes its baseline at (plates.cpp), so Events and Info say one level.
  out.unloaded = baseline_level(vertical, n, std::min(options.threshold, 20.0));
  if (!std::isfinite(out.unloaded)) {
    out.error = "The plate has no force samples.";
    return out;
  }
  out.sign = load_sign(vertical, n, out.unloaded, options.threshold);
  // NaN is not loaded: it ends a contact, and counts as a spell of flight.
  std::vector<SampleState> state(n);
  for (size_t k = 0; k < n; ++k) {
    state[k] = out.sign * (vertical[k] - out.unloaded) > options.threshold ? SampleState::kIn : SampleState::kOut;
  }
  const auto peak = [&](const Stretch& c) {
    double most = 0;
    for (size_t k = c.on; k < c.off; ++k) most = std::max(most, out.sign * (vertical[k] - out.unloaded));
    return most;
  };
  for (const Stretch& s : stretches(state, time, options.min_contact, options.min_flight)) {
    if (peak(s) >= options.min_peak) out.contacts.push_back({s.on, s.off});
  }
  if (out.contacts.empty()) {
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "No load exceeds the threshold of %g N above the unloaded level (%.1f N) for %g s or more and peaks at %g N "
                  "or more.",
                  options.threshold, out.unloaded, options.min_contact, options.min_peak);
    out.error = buf;
  }
  return out;
}

}  // namespace sixdof::analysis
