// What marker names say for gait (events.h): foot markers, their side and part, pelvis markers,
// and the heel, toe and pelvis markers marker-based detection uses, given or guessed.
#include <string>
#include <vector>

#include "events_internal.h"
#include "sixdof/events.h"

namespace sixdof::analysis {

namespace {

bool has(const std::string& s, std::string_view part) { return s.find(part) != std::string::npos; }

bool heel_word(const std::string& s) { return has(s, "hee") || (starts(s, "cal") && !starts(s, "calf")); }

bool toe_word(const std::string& s) {
  return has(s, "toe") || has(s, "mt") || has(s, "met") || has(s, "hallux") || has(s, "hlx");
}

// The name less its side: "L_heel_B" -> "heelb"; all of it where no side.
std::string rest_of(std::string_view name) {
  std::string rest;
  side_of(squeezed(name), &rest);
  return rest;
}

// How well a heel marker suits Zeni's method, lower better: the back of the heel ("LHEE",
// "L_Heel", "L_heel_B", "LHeelBack") before its top or sides ("R_heel_T", "R_heel_LA"), the
// calcaneus ("RCAL") last.
int heel_rank(const std::string& rest) {
  if (rest == "hee" || rest == "heel") return 0;
  if (has(rest, "back") || has(rest, "post") || (heel_word(rest) && rest.back() == 'b')) return 1;
  return has(rest, "hee") ? 2 : 3;
}

// The same for toe markers: the toe ("RTOE", "RToeTip", "R_toe"), then the second metatarsal
// head, the first, the others ("RMT5", "L_met_5").
int toe_rank(const std::string& rest) {
  if (has(rest, "toe")) return 0;
  if (has(rest, "mt2") || has(rest, "met2") || has(rest, "mth2")) return 1;
  if (has(rest, "mt1") || has(rest, "met1") || has(rest, "hallux") || has(rest, "hlx")) return 2;
  return 3;
}

// 'A', 'A' and 'B', 'A', 'B' and 'C'.
std::string quoted_list(const std::vector<std::string>& names) {
  std::string out;
  for (size_t i = 0; i < names.size(); ++i) {
    if (i) out += i + 1 == names.size() ? " and " : ", ";
    out += "'" + names[i] + "'";
  }
  return out;
}

int index_of(const std::vector<std::string>& names, const std::string& name) {
  for (size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return static_cast<int>(i);
  }
  return -1;
}

// The best-ranked marker of `part` on `side`, the first of equals; -1 where none.
int guess(const std::vector<std::string>& names, FootPart part, EventContext side) {
  int best = -1, best_rank = 1 << 20;
  for (size_t i = 0; i < names.size(); ++i) {
    if (foot_marker_part(names[i]) != part || foot_marker_side(names[i]) != side) continue;
    const std::string rest = rest_of(names[i]);
    const int rank = part == FootPart::kHeel ? heel_rank(rest) : toe_rank(rest);
    if (rank < best_rank) best = static_cast<int>(i), best_rank = rank;
  }
  return best;
}

}  // namespace

FootPart foot_marker_part(std::string_view name) {
  const std::string s = squeezed(name);
  if (heel_word(rest_of(name))) return FootPart::kHeel;
  if (toe_word(s)) return FootPart::kToe;
  if (has(s, "ank") || has(s, "foot")) return FootPart::kOther;
  return FootPart::kNone;
}

EventContext foot_marker_side(std::string_view name) {
  if (foot_marker_part(name) == FootPart::kNone) return EventContext::kGeneral;
  std::string rest;
  return side_of(squeezed(name), &rest);
}

bool pelvis_marker(std::string_view name) {
  const std::string s = squeezed(name), rest = rest_of(name);
  for (const char* word : {"sacr", "waist", "pelvis", "ilium", "iliac"}) {
    if (has(s, word)) return true;
  }
  return starts(rest, "asi") || starts(rest, "psi");
}

GaitMarkerPick pick_gait_markers(const std::vector<std::string>& names, const GaitMarkerNames& given) {
  GaitMarkerPick pick;
  std::vector<std::string> missing;
  const auto find = [&](const std::string& name, FootPart part, EventContext side) {
    if (name.empty()) return guess(names, part, side);
    const int i = index_of(names, name);
    if (i < 0) missing.push_back(name);
    return i;
  };
  for (int s = 0; s < 2; ++s) {
    const EventContext side = s == 0 ? EventContext::kLeft : EventContext::kRight;
    pick.heel[s] = find(given.heel[s], FootPart::kHeel, side);
    pick.toe[s] = find(given.toe[s], FootPart::kToe, side);
  }
  for (const std::string& name : given.pelvis) {
    const int i = index_of(names, name);
    if (i < 0) missing.push_back(name);
    else pick.pelvis.push_back(i);
  }
  if (given.pelvis.empty()) {
    for (size_t i = 0; i < names.size(); ++i) {
      if (pelvis_marker(names[i])) pick.pelvis.push_back(static_cast<int>(i));
    }
  }
  if (pick.pelvis.empty()) {
    for (size_t i = 0; i < names.size(); ++i) pick.pelvis.push_back(static_cast<int>(i));
  }
  if (!missing.empty()) {
    pick.error = (missing.size() == 1 ? "The marker " : "The markers ") + quoted_list(missing) +
                 (missing.size() == 1 ? " is" : " are") + " not in the file.";
  }
  return pick;
}

}  // namespace sixdof::analysis
