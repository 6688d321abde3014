// emg:CHANNEL[:envelope|rms|rectified|filtered][:KEY=VALUE...] (spec.h): a channel by its name
// (which may hold ':' and '='), then its signal and its options (the table's keyed options), into
// the EmgOptions of emg_process (emg.h); and its one column.
#include <cctype>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "analysis_internal.h"
#include "sixdof/emg.h"
#include "sixdof/spec.h"
#include "spec_internal.h"

namespace sixdof::analysis::spec_detail {

namespace {

const char* const kSignals[] = {"envelope", "rms", "rectified", "filtered"};
const EmgSignal kSignalValues[] = {EmgSignal::kEnvelope, EmgSignal::kRms, EmgSignal::kRectified, EmgSignal::kFiltered};
const char* const kForm = "emg:CHANNEL[:envelope|rms|rectified|filtered][:band=LO-HI|none][:lowpass=HZ][:window=S][:mean=all|none|T0-T1][:norm=none|peak|T0-T1][:peak=VALUE][:mvc=FILE]";

bool is_signal(const std::string& s) {
  for (const char* w : kSignals) {
    if (s == w) return true;
  }
  return false;
}

// A field that reads as an option, not as part of a channel's name.
bool looks_like_option(const std::string& s) { return is_signal(s) || s.find('=') != std::string::npos; }

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

int channel_index(const Capture& c, const std::string& name) {
  for (size_t i = 0; i < c.channels.size(); ++i) {
    if (c.channels[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

SpecError no_channel(const Names& n, const std::string& name) {
  std::vector<const std::string*> list;
  for (const Channel& ch : n.c.channels) list.push_back(&ch.name);
  const std::string which = list.empty() ? "; it has no channels (EMG is in a measurement's analog file, *_a.tsv)"
                                         : "; its channels are " + quoted_list(list);
  return error("UNKNOWN_CHANNEL",
               "The SPEC '" + std::string(n.spec) + "' names the channel '" + name + "', which " + n.this_file + " does not have" +
                   which + ".",
               {{"name", name}});
}

SpecError bad(const ParsedSpec& p, const char* code, const std::string& field, const std::string& what) {
  return error(code, "The SPEC '" + p.spec + "' gives '" + field + "': " + what, {{"value", field}});
}

// An edge at or above half the file's FREQUENCY (a rate found from Time is derive()'s to check).
SpecError too_high(const Names& n, const ParsedSpec& p, const std::string& field, double hz, const char* what) {
  const double fs = n.c.metadata.frequency;
  if (!(std::isfinite(fs) && fs > 0) || hz < fs / 2) return {};
  return error("CUTOFF_TOO_HIGH",
               "The SPEC '" + p.spec + "' asks for " + what + " " + num(hz) + " Hz, but it must be below half the sampling rate (" +
                   num(fs / 2) + " Hz).",
               {{"value", field}, {"nyquist", num(fs / 2)}});
}

// One KEY=VALUE field into p->emg.
SpecError option(const Names& n, const std::string& field, ParsedSpec* p) {
  EmgOptions& o = p->emg;
  const size_t eq = field.find('=');
  const std::string key = field.substr(0, eq), value = field.substr(eq + 1);
  double a = 0, b = 0;
  if (key == "band") {
    if (value == "none") {
      o.band = false;
      return {};
    }
    if (!parse_range(value, &a, &b) || !(a > 0)) {
      return bad(*p, "BAD_BAND", field, "the band-pass is LO-HI in Hz (such as 20-450, LO above 0) or 'none'.");
    }
    o.low = a;
    o.high = b;
    o.high_given = true;
    return too_high(n, *p, field, b, "a band-pass up to");
  }
  if (key == "lowpass") {
    if (!parse_hz(value, &a)) return bad(*p, "BAD_CUTOFF", field, "the envelope's low-pass is a number of Hz (0 for none).");
    o.cutoff = a;
    return a > 0 ? too_high(n, *p, field, a, "an envelope low-pass of") : SpecError{};
  }
  if (key == "window") {
    if (!parse_hz(value, &a) || !(a > 0)) return bad(*p, "BAD_WINDOW", field, "the RMS window is a number of seconds above 0.");
    o.window = a;
    return {};
  }
  if (key == "mean") {
    if (value == "all" || value == "none") {
      o.remove_mean = value == "all";
      o.mean_from = o.mean_to = kNaN;
      return {};
    }
    if (!parse_range(value, &a, &b)) return bad(*p, "BAD_RANGE", field, "the mean removed is 'all', 'none' or a window T0-T1 in seconds.");
    o.remove_mean = true;
    o.mean_from = a;
    o.mean_to = b;
    return {};
  }
  if (key == "norm") {
    if (value == "none" || value == "peak") {
      o.norm = value == "peak" ? EmgNorm::kPeak : EmgNorm::kNone;
      return {};
    }
    if (!parse_range(value, &a, &b)) {
      return bad(*p, "BAD_RANGE", field, "the normalisation is 'none', 'peak' (the trial's) or a range T0-T1 in seconds (its peak).");
    }
    o.norm = EmgNorm::kPeak;
    o.norm_from = a;
    o.norm_to = b;
    return {};
  }
  if (key == "mvc") {
    if (value.empty()) return bad(*p, "BAD_MVC", field, "mvc= names the file of the MVC trial the peak= is of.");
    p->emg_mvc = value;
    return {};
  }
  if (key == "peak") {
    if (!parse_hz(value, &a) || !(a > 0)) return bad(*p, "BAD_PEAK", field, "the peak to normalise to is a number above 0.");
    o.norm = EmgNorm::kValue;
    o.peak = a;
    return {};
  }
  return error("BAD_FORM",
               "The SPEC '" + p->spec + "' has '" + field + "', which is not an option of emg: it must be " + kForm + ".",
               {{"form", kForm}});
}

}  // namespace

SpecError parse_emg(const Names& n, const std::vector<std::string>& f, ParsedSpec* p) {
  // The longest name that is a channel and leaves only options after it.
  size_t end = 0;
  int index = -1;
  for (size_t k = f.size(); k > 1 && index < 0; --k) {
    bool options = true;
    for (size_t i = k; i < f.size() && options; ++i) options = looks_like_option(f[i]);
    if (!options) continue;
    index = channel_index(n.c, join(f, 1, k));
    end = k;
  }
  if (index < 0) {
    size_t k = 2;
    while (k < f.size() && !looks_like_option(f[k])) ++k;
    return no_channel(n, join(f, 1, k));
  }
  const size_t ch = static_cast<size_t>(index);
  SpecItem item{"channel", n.c.channels[ch].name, false, ch};
  item.channel = true;
  p->items = {item};
  p->uses.channels = {ch};
  p->uses.time = true;
  bool signal_given = false, norm_given = false;
  for (size_t i = end; i < f.size(); ++i) {
    if (is_signal(f[i])) {
      if (signal_given) {
        return error("BAD_FORM", "The SPEC '" + p->spec + "' names two signals ('" + f[i] + "' and one before): it must be " + kForm + ".",
                     {{"form", kForm}});
      }
      signal_given = true;
      for (size_t s = 0; s < 4; ++s) {
        if (f[i] == kSignals[s]) p->emg.signal = kSignalValues[s];
      }
      continue;
    }
    const bool norm_field = f[i].rfind("norm=", 0) == 0 || f[i].rfind("peak=", 0) == 0;
    if (norm_field && norm_given) {
      return error("BAD_FORM", "The SPEC '" + p->spec + "' normalises twice: give norm= or peak=, once.", {{"form", kForm}});
    }
    norm_given = norm_given || norm_field;
    if (SpecError e = option(n, f[i], p)) return e;
  }
  if (!p->emg_mvc.empty() && p->emg.norm != EmgNorm::kValue) {
    return error("BAD_FORM", "The SPEC '" + p->spec + "' names an MVC trial (mvc=) but not its peak: give peak= with it.", {{"form", kForm}});
  }
  // What the label says of the chain.
  const EmgOptions& o = p->emg;
  std::string text = o.band ? "band-pass " + num(o.low) + "\u2013" + num(o.high) + " Hz" : "no band-pass";
  if (o.signal == EmgSignal::kEnvelope) text += o.cutoff > 0 ? ", low-pass " + num(o.cutoff) + " Hz" : ", rectified";
  if (o.signal == EmgSignal::kRms) text += ", RMS " + num(o.window * 1000) + " ms";
  if (o.signal == EmgSignal::kRectified) text += ", rectified";
  p->emg_text = text;
  return {};
}

DeriveResult emg_result(const Run& run, const ParsedSpec& p) {
  const SpecItem& item = p.items[0];
  const Channel& ch = run.c.channels[item.index];
  const double nominal = run.c.metadata.frequency;
  const double fs = std::isfinite(nominal) && nominal > 0 ? nominal : sampling_rate(run.time, run.frames);
  EmgResult r = emg_process(ch.values.data(), run.time, run.frames, fs, p.emg);
  if (!r) {
    std::string why = r.error;
    why[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(why[0])));
    return failed(error(r.code, "The SPEC '" + p.spec + "' cannot be computed: " + why, {{"name", ch.name}}));
  }
  Derived d = begin_result(p);
  const EmgOptions& o = p.emg;
  const char* signal = emg_signal_name(o.signal);
  const bool normalised = o.norm != EmgNorm::kNone;
  // In % of an MVC trial's peak (peak=), the unit says so: "% MVC".
  add1(&d, std::move(r.values), signal, "emg", o.norm == EmgNorm::kValue ? "% MVC" : normalised ? "%" : "");
  d.of = ch.name;
  for (std::string& w : r.warnings) d.warnings.push_back(ch.name + ": " + w);
  std::string text = p.emg_text;
  if (o.band && r.high != o.high) text = "band-pass " + num(o.low) + "\u2013" + num(r.high) + " Hz" + text.substr(text.find(" Hz") + 3);
  std::string units;
  if (o.norm == EmgNorm::kValue && !p.emg_mvc.empty()) units = ", % MVC (peak " + num(r.peak) + " in " + p.emg_mvc + ")";
  else if (o.norm == EmgNorm::kValue) units = ", % of " + num(r.peak) + " (MVC)";
  else if (normalised && std::isfinite(o.norm_from)) units = ", % of the peak in " + num(o.norm_from) + "\u2013" + num(o.norm_to) + " s";
  else if (normalised) units = ", % of its peak";
  // "EMG R VL envelope": the channel's name says what it is (an EMG channel is named so, or for
  // its muscle).
  const std::string what = o.signal == EmgSignal::kEnvelope    ? "envelope"
                           : o.signal == EmgSignal::kRms       ? "RMS"
                           : o.signal == EmgSignal::kRectified ? "rectified"
                                                               : "band-passed";
  DeriveResult out;
  d.name = ch.name + " " + what;
  d.heading = d.name + ", " + text;
  d.label = d.heading + units;
  out.derived = std::move(d);
  return out;
}

}  // namespace sixdof::analysis::spec_detail
