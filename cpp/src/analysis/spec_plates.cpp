// The force-plate SPECs (plates.h): grf:PLATE[:KG], the plate's reaction on the foot in the lab
// with each force channel zeroed over its quiet window (in body weights with a mass), and
// freemoment:PLATE, Tz about the upward vertical at the COP.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "sixdof/plates.h"
#include "sixdof/spec.h"
#include "spec_internal.h"

namespace sixdof::analysis::spec_detail {

namespace {

// The plate of that name (FORCE_PLATE_NAME, else "plate N" as plate_columns names it), or -1.
int plate_named(const Capture& c, const std::string& name) {
  for (size_t i = 0; i < c.force_plates.size(); ++i) {
    const std::string own = c.force_plates[i].name.empty() ? "plate " + std::to_string(i + 1) : c.force_plates[i].name;
    if (own == name) return static_cast<int>(i);
  }
  return -1;
}

SpecError no_plate(const Names& n, const std::string& name) {
  std::vector<std::string> names;
  for (size_t i = 0; i < n.c.force_plates.size(); ++i) {
    names.push_back(n.c.force_plates[i].name.empty() ? "plate " + std::to_string(i + 1) : n.c.force_plates[i].name);
  }
  std::vector<const std::string*> list;
  for (const std::string& s : names) list.push_back(&s);
  return error("UNKNOWN_PLATE",
               "The SPEC '" + std::string(n.spec) + "' names the force plate '" + name + "', which " + n.this_file +
                   " does not have; its force plates are " + quoted_list(list) + " (a force export has one).",
               {{"name", name}});
}

std::string seconds(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

}  // namespace

SpecError parse_plate(const Names& n, const std::vector<std::string>& f, ParsedSpec* p) {
  const bool grf = std::string_view(p->kind->name) == "grf";
  const std::string whole = join(f, 1, f.size());
  int index = plate_named(n.c, whole);
  if (index < 0 && grf && f.size() > 2 && (index = plate_named(n.c, join(f, 1, f.size() - 1))) >= 0) {
    p->mass_text = f.back();
    if (!parse_hz(p->mass_text, &p->mass)) {
      return error("BAD_MASS",
                   "The SPEC '" + p->spec + "' gives '" + p->mass_text + "' as the body mass: it must be a number of kg (0 for forces in N).",
                   {{"value", p->mass_text}});
    }
  }
  if (index < 0) return no_plate(n, whole);
  SpecItem item{"plate", plate_named(n.c, whole) >= 0 ? whole : join(f, 1, f.size() - 1), false, static_cast<size_t>(index)};
  item.plate = true;
  p->items = {item};
  p->uses.plates.push_back(static_cast<size_t>(index));
  p->uses.time = true;
  return {};
}

DeriveResult plate_result(const Run& run, const ParsedSpec& p) {
  const PlateColumns plate = plate_columns(run.c, p.items[0].index);
  const PlateAnalysis a = analyse_plate(plate);
  Derived d = begin_result(p);
  if (a.baseline.last <= a.baseline.first) return failed(error("NO_COLUMNS", a.error, {{"name", plate.name}}));
  const std::string zeroed = "zeroed over " + seconds(a.baseline.from) + "-" + seconds(a.baseline.to) + " s";
  for (const std::string& w : a.warnings) d.warnings.push_back(w);
  if (std::string_view(p.kind->name) == "freemoment") {
    FreeMoment fm = free_moment(plate, a);
    if (!fm.error.empty()) return failed(error("NO_COLUMNS", fm.error, {{"name", plate.name}}));
    for (std::string& w : fm.warnings) d.warnings.push_back(std::move(w));
    Array<double> tz(fm.tz.size());
    for (size_t k = 0; k < fm.tz.size(); ++k) tz[k] = fm.tz[k];
    add1(&d, std::move(tz), "Tz", "free moment", "N\u00b7m");
    d.of = plate.name;
    DeriveResult out;
    d.heading = plate.name + " free moment (Tz at the COP), " + zeroed;
    d.name = plate.name + " free moment";
    d.label = d.heading + ", N\u00b7m";
    out.derived = std::move(d);
    return out;
  }
  const Resultant r = resultant({plate}, {a});
  if (!r.error.empty()) return failed(error("NO_COLUMNS", r.error, {{"name", plate.name}}));
  const double weight = p.mass > 0 ? p.mass * kGravity : 1;
  const char* unit = p.mass > 0 ? "BW" : "N";
  Vector3Series v;
  for (int j = 0; j < 3; ++j) {
    v.v[j] = Array<double>(r.force[j].size());
    for (size_t k = 0; k < r.force[j].size(); ++k) v.v[j][k] = r.force[j][k] / weight;
  }
  const char* comps[3] = {"Fx", "Fy", "Fz"};
  add3(&d, std::move(v), comps, "force", unit);
  d.parts.back().unit = unit;
  d.of = plate.name;
  d.heading = plate.name + " ground reaction force, " + zeroed + (p.mass > 0 ? ", body weights of " + p.mass_text + " kg" : "");
  d.name = plate.name + " ground reaction force";
  d.label = d.heading + ", " + unit;
  DeriveResult out;
  out.derived = std::move(d);
  return out;
}

}  // namespace sixdof::analysis::spec_detail
