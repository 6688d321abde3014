// The lower-body template (marker_segments.h lower_body_template): the file's markers matched to
// the landmarks by the usual spellings, the hip joint centres by Harrington et al. (2007) or Bell
// et al. (1990), and the
// definitions of the pelvis, thighs, shanks and feet with ISB axes.
#include <array>
#include <cctype>
#include <cmath>
#include <string>
#include <vector>

#include "events_internal.h"
#include "sixdof/marker_segments.h"

namespace sixdof::analysis {

namespace {

// The spellings of a landmark, side left out: a side ("l", "left") goes before or after each, or
// where a '*' stands ("waist*front": WaistLFront).
struct Landmark {
  const char* what;  // for a person: "lateral knee"
  std::vector<const char*> spellings;
};
const Landmark kAsis{"ASIS", {"asi", "asis", "waist*front"}};
const Landmark kPsis{"PSIS", {"psi", "psis", "waist*back"}};
const Landmark kSacrum{"sacrum", {"sacr", "sacrum", "sacral"}};
const Landmark kKneeLateral{"lateral knee", {"kne", "knee", "kneelat", "kneela", "kneeout", "kneejointla", "latknee", "fle", "lfe", "lke"}};
const Landmark kKneeMedial{"medial knee", {"knm", "kneemed", "kneema", "kneein", "medknee", "fme", "mfe", "mke"}};
const Landmark kAnkleLateral{"lateral ankle", {"ank", "ankle", "anklelat", "anklela", "ankleout", "latankle", "lmal", "lma", "lm"}};
const Landmark kAnkleMedial{"medial ankle", {"med", "mma", "mmal", "ankmed", "anklemed", "anklema", "ankm", "ankin", "medankle", "mm"}};
const Landmark kHeel{"heel", {"hee", "heel", "heelb", "heelback", "cal", "calc"}};
const Landmark kToe{"toe", {"toe", "toetip", "tt", "toet"}};
const Landmark kMt1{"first metatarsal", {"mt1", "met1", "fm1", "mh1"}};
const Landmark kMt5{"fifth metatarsal", {"mt5", "met5", "fm5", "mh5"}};
const Landmark kHjc{"hip joint centre", {"hjc", "hipjc", "hipjointcentre", "hipjointcenter"}};

// The file's marker that is the landmark on `side` ('l', 'r', or 0 for none), else "".
std::string find(const Capture& c, const Landmark& l, char side) {
  const std::string word = side == 'l' ? "left" : "right";
  for (const char* spelling : l.spellings) {
    const std::string sp = spelling;
    std::vector<std::string> forms;
    if (!side) {
      forms = {sp};
    } else if (const size_t star = sp.find('*'); star != std::string::npos) {
      for (const std::string& s : {std::string(1, side), word}) forms.push_back(sp.substr(0, star) + s + sp.substr(star + 1));
    } else {
      forms = {std::string(1, side) + sp, word + sp, sp + std::string(1, side), sp + word};
    }
    for (const Marker& m : c.markers) {
      const std::string name = squeezed(m.name);  // events_internal.h: "L_Heel.B" -> "lheelb"
      for (const std::string& f : forms) {
        if (name == f) return m.name;
      }
    }
  }
  return {};
}

std::string looked_for(const Landmark& l, char side) {
  std::string s = std::string(1, static_cast<char>(std::toupper(side))) + l.spellings[0];
  for (char& ch : s) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  return l.what + std::string(" marker (") + s + ", ...)";
}

// The mean over frames where all are tracked of |a - b|; and of |mid(a1, a2) - mid(b1, b2)|.
double mean_distance(const Capture& c, const std::vector<std::string>& a, const std::vector<std::string>& b) {
  const auto marker = [&](const std::string& n) -> const Marker* {
    for (const Marker& m : c.markers) {
      if (m.name == n) return &m;
    }
    return nullptr;
  };
  double sum = 0;
  size_t count = 0;
  for (size_t i = 0; i < c.frame_count(); ++i) {
    double pa[3] = {0, 0, 0}, pb[3] = {0, 0, 0};
    bool ok = true;
    for (int side = 0; side < 2 && ok; ++side) {
      for (const std::string& n : side ? b : a) {
        const Marker* m = marker(n);
        if (!m || (!m->tracked.empty() && !m->tracked[i]) || !std::isfinite(m->x[i] + m->y[i] + m->z[i])) {
          ok = false;
          break;
        }
        double* p = side ? pb : pa;
        const double w = 1.0 / static_cast<double>((side ? b : a).size());
        p[0] += w * m->x[i], p[1] += w * m->y[i], p[2] += w * m->z[i];
      }
    }
    if (!ok) continue;
    sum += std::hypot(pa[0] - pb[0], pa[1] - pb[1], pa[2] - pb[2]);
    ++count;
  }
  return count ? sum / static_cast<double>(count) : std::nan("");
}

}  // namespace

std::array<double, 3> hip_joint_centre(HipCentre hip, double pw, double pd) {
  if (hip == HipCentre::kBell1990) {
    // Bell, Pedersen & Brand (1990), from the inter-ASIS distance alone: 19 % of it posterior,
    // 30 % inferior and 36 % lateral of the ASIS' midpoint.
    return {-0.19 * pw, -0.30 * pw, 0.36 * pw};
  }
  // Harrington et al. (2007): x = -0.24 PD - 9.9, y = -0.30 PW - 10.9, z = 0.33 PW + 7.3.
  return {-0.24 * pd - 9.9, -0.30 * pw - 10.9, 0.33 * pw + 7.3};
}

const char* hip_centre_name(HipCentre hip) { return hip == HipCentre::kBell1990 ? "Bell et al. 1990" : "Harrington et al. 2007"; }

std::vector<std::string> lower_body_reads(const Capture& c) {
  std::vector<std::string> out;
  for (const std::string& m : {find(c, kAsis, 'l'), find(c, kAsis, 'r'), find(c, kPsis, 'l'), find(c, kPsis, 'r'), find(c, kSacrum, 0)}) {
    if (!m.empty()) out.push_back(m);
  }
  return out;
}

LowerBody lower_body_template(const Capture& c, HipCentre hip) {
  LowerBody out;
  const std::string lasi = find(c, kAsis, 'l'), rasi = find(c, kAsis, 'r');
  const std::string lpsi = find(c, kPsis, 'l'), rpsi = find(c, kPsis, 'r'), sacrum = find(c, kSacrum, 0);
  const bool back = (!lpsi.empty() && !rpsi.empty()) || !sacrum.empty();
  if (lasi.empty() || rasi.empty() || !back) {
    out.missing.push_back("Pelvis: " + std::string(lasi.empty() ? looked_for(kAsis, 'l') + " " : "") +
                          (rasi.empty() ? looked_for(kAsis, 'r') + " " : "") + (back ? "" : "both PSIS or a sacrum marker (LPSI, RPSI, SACR, ...)"));
    out.missing.push_back("Thighs, shanks and feet: they need the pelvis (its hip joint centres)");
    return out;
  }
  const std::string rear = sacrum.empty() || (!lpsi.empty() && !rpsi.empty()) ? lpsi + "+" + rpsi : sacrum;
  out.definitions.push_back("Pelvis=" + lasi + "+" + rasi + ";z:" + lasi + ">" + rasi + ";x:" + rear + ">" + lasi + "+" + rasi);
  out.pelvis_width = mean_distance(c, {lasi}, {rasi});
  out.pelvis_depth = sacrum.empty() || (!lpsi.empty() && !rpsi.empty()) ? mean_distance(c, {lasi, rasi}, {lpsi, rpsi})
                                                                       : mean_distance(c, {lasi, rasi}, {sacrum});
  const std::array<double, 3> h = hip_joint_centre(hip, out.pelvis_width, out.pelvis_depth);
  const double hx = h[0], hy = h[1], hz = h[2];
  // Hip joint centres the file has (a lab's pipeline exports them as virtual markers) are used.
  const std::string file_hjc[2] = {find(c, kHjc, 'r'), find(c, kHjc, 'l')};
  const bool own_hjc = !file_hjc[0].empty() && !file_hjc[1].empty();
  out.hip_method = own_hjc ? "the file's own" : hip_centre_name(hip);
  for (const char side : {'r', 'l'}) {
    const std::string S(1, static_cast<char>(std::toupper(side)));
    std::string hjc = own_hjc ? file_hjc[side == 'l'] : S + "HJC";
    if (!own_hjc) {
      for (int k = 2; find(c, {"", {hjc.c_str()}}, 0) == hjc; ++k) hjc = S + "HJC" + std::to_string(k);  // a name the file does not use
      SegmentDef point;  // written as every definition is (format_segment_def: 0.1 mm)
      point.name = hjc;
      point.segment = "Pelvis";
      point.local = {hx, hy, side == 'r' ? hz : -hz};
      out.definitions.push_back(format_segment_def(point));
    }
    const std::string kl = find(c, kKneeLateral, side), km = find(c, kKneeMedial, side);
    const std::string al = find(c, kAnkleLateral, side), am = find(c, kAnkleMedial, side);
    // Towards the subject's right: medial to lateral on the right, lateral to medial on the left.
    const auto rightwards = [&](const std::string& medial, const std::string& lateral) {
      return side == 'r' ? medial + ">" + lateral : lateral + ">" + medial;
    };
    if (kl.empty() || km.empty()) {
      out.missing.push_back(S + "Thigh, " + S + "Shank: " + (kl.empty() ? looked_for(kKneeLateral, side) + " " : "") +
                            (km.empty() ? looked_for(kKneeMedial, side) : "") +
                            " (with lateral markers alone or clusters, write the definitions: docs/cli.md)");
      continue;
    }
    const std::string knee = kl + "+" + km;
    out.definitions.push_back(S + "Thigh=" + hjc + ";y:" + knee + ">" + hjc + ";z:" + rightwards(km, kl));
    if (al.empty() || am.empty()) {
      out.missing.push_back(S + "Shank: " + (al.empty() ? looked_for(kAnkleLateral, side) + " " : "") +
                            (am.empty() ? looked_for(kAnkleMedial, side) : ""));
      continue;
    }
    const std::string ankle = al + "+" + am;
    out.definitions.push_back(S + "Shank=" + ankle + ";y:" + ankle + ">" + knee + ";z:" + rightwards(am, al));
    const std::string heel = find(c, kHeel, side), toe = find(c, kToe, side);
    const std::string mt1 = find(c, kMt1, side), mt5 = find(c, kMt5, side);
    if (heel.empty() || toe.empty()) {
      out.missing.push_back(S + "Foot: " + (heel.empty() ? looked_for(kHeel, side) + " " : "") + (toe.empty() ? looked_for(kToe, side) : ""));
      continue;
    }
    // Across the forefoot where both metatarsal heads are marked, else across the malleoli.
    const std::string across = !mt1.empty() && !mt5.empty() ? rightwards(mt1, mt5) : rightwards(am, al);
    out.definitions.push_back(S + "Foot=" + ankle + ";x:" + heel + ">" + toe + ";z:" + across);
  }
  return out;
}

}  // namespace sixdof::analysis
