// Segments from markers as bodies, and what a joint's segments' names say (marker_segments.h).
#include "sixdof/marker_segments.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>

namespace sixdof::analysis {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Axes within 1 degree of one line give no plane: sin(1 deg).
const double kMinSine = std::sin(1.0 * 3.14159265358979323846 / 180);

std::string trim(std::string_view s) {
  size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return std::string(s.substr(b, e - b));
}

// "A+B" as its marker names; false where a name is empty.
bool parse_point(std::string_view text, SegmentPoint* out) {
  out->markers.clear();
  size_t start = 0;
  while (true) {
    const size_t plus = text.find('+', start);
    const std::string name = trim(text.substr(start, plus == std::string_view::npos ? std::string_view::npos : plus - start));
    if (name.empty()) return false;
    out->markers.push_back(name);
    if (plus == std::string_view::npos) return true;
    start = plus + 1;
  }
}

// "y:FROM>TO".
std::string parse_axis(std::string_view text, const char* which, SegmentAxis* out) {
  const std::string t = trim(text);
  const std::string where = std::string("the ") + which + " axis '" + t + "'";
  const size_t colon = t.find(':');
  const std::string letter = colon == std::string::npos ? "" : trim(std::string_view(t).substr(0, colon));
  if (letter.size() != 1 || (letter[0] != 'x' && letter[0] != 'y' && letter[0] != 'z')) {
    return where + " must read AXIS:FROM>TO, the axis x, y or z (\"y:RANK+RMED>RKNE+RKNM\").";
  }
  out->axis = letter[0] - 'x';
  const std::string_view rest = std::string_view(t).substr(colon + 1);
  const size_t arrow = rest.find('>');
  if (arrow == std::string_view::npos || !parse_point(rest.substr(0, arrow), &out->from) || !parse_point(rest.substr(arrow + 1), &out->to)) {
    return where + " must name the markers it runs from and to: FROM>TO, each a marker or markers joined by '+'.";
  }
  return {};
}

std::string point_text(const SegmentPoint& p) {
  std::string s;
  for (const std::string& m : p.markers) s += (s.empty() ? "" : "+") + m;
  return s;
}

struct Vec {
  double v[3];
};
Vec sub(const Vec& a, const Vec& b) { return {{a.v[0] - b.v[0], a.v[1] - b.v[1], a.v[2] - b.v[2]}}; }
double dot(const Vec& a, const Vec& b) { return a.v[0] * b.v[0] + a.v[1] * b.v[1] + a.v[2] * b.v[2]; }
Vec cross(const Vec& a, const Vec& b) {
  return {{a.v[1] * b.v[2] - a.v[2] * b.v[1], a.v[2] * b.v[0] - a.v[0] * b.v[2], a.v[0] * b.v[1] - a.v[1] * b.v[0]}};
}
Vec scaled(const Vec& a, double s) { return {{a.v[0] * s, a.v[1] * s, a.v[2] * s}}; }

// The markers of a point, by index into capture.markers; false (and `missing` named) where one is
// not in the file.
bool find_point(const Capture& c, const SegmentPoint& p, std::vector<size_t>* out, std::string* missing) {
  out->clear();
  for (const std::string& name : p.markers) {
    const auto it = std::find_if(c.markers.begin(), c.markers.end(), [&](const Marker& m) { return m.name == name; });
    if (it == c.markers.end()) {
      *missing = name;
      return false;
    }
    out->push_back(static_cast<size_t>(it - c.markers.begin()));
  }
  return true;
}

// The mean of the point's markers at frame i; false where one is untracked or not finite.
bool point_at(const Capture& c, const std::vector<size_t>& markers, size_t i, Vec* out) {
  Vec s{{0, 0, 0}};
  for (size_t k : markers) {
    const Marker& m = c.markers[k];
    if ((!m.tracked.empty() && !m.tracked[i]) || !std::isfinite(m.x[i] + m.y[i] + m.z[i])) return false;
    s.v[0] += m.x[i], s.v[1] += m.y[i], s.v[2] += m.z[i];
  }
  *out = scaled(s, 1.0 / static_cast<double>(markers.size()));
  return std::isfinite(out->v[0] + out->v[1] + out->v[2]);  // a sum past the largest double is no point
}

bool starts_word(std::string_view s, std::string_view word) {
  if (s.size() < word.size()) return false;
  for (size_t i = 0; i < word.size(); ++i) {
    if (std::tolower(static_cast<unsigned char>(s[i])) != word[i]) return false;
  }
  return true;
}

JointSide side_of(std::string_view name) {
  if (starts_word(name, "left")) return JointSide::kLeft;
  if (starts_word(name, "right")) return JointSide::kRight;
  // "RThigh", "R_Thigh", "r.shank": a single L or R before a capital or a separator.
  if (name.size() >= 2 && (name[0] == 'L' || name[0] == 'R' || name[0] == 'l' || name[0] == 'r')) {
    const unsigned char next = static_cast<unsigned char>(name[1]);
    if (std::isupper(next) || next == '_' || next == '.' || next == ' ' || next == '-') {
      return (name[0] == 'L' || name[0] == 'l') ? JointSide::kLeft : JointSide::kRight;
    }
  }
  return JointSide::kNone;
}

bool has(const std::string& lower, const char* part) { return lower.find(part) != std::string::npos; }

// NAME=SEGMENT@X,Y,Z: the text after '=' is `body`, its '@' at `at`.
std::string parse_point_def(SegmentDef d, std::string_view body, size_t at, SegmentDef* out) {
  const std::string where = "The point '" + d.name + "'";
  d.segment = trim(body.substr(0, at));
  if (d.segment.empty()) return where + " must name the segment it is fixed in: NAME=SEGMENT@X,Y,Z.";
  std::string_view rest = body.substr(at + 1);
  for (int k = 0; k < 3; ++k) {
    const size_t comma = rest.find(',');
    if ((k < 2) != (comma != std::string_view::npos)) return where + " must give three numbers, mm in the segment's frame: NAME=SEGMENT@X,Y,Z.";
    const std::string number = trim(rest.substr(0, comma));
    char* end = nullptr;
    d.local[k] = std::strtod(number.c_str(), &end);
    if (number.empty() || end != number.c_str() + number.size() || !std::isfinite(d.local[k])) {
      return where + ": '" + number + "' is not a number of mm.";
    }
    rest = comma == std::string_view::npos ? std::string_view() : rest.substr(comma + 1);
  }
  *out = std::move(d);
  return {};
}

// The fields of `body` between ';'.
std::vector<std::string_view> split_fields(std::string_view body) {
  std::vector<std::string_view> fields;
  for (size_t start = 0;;) {
    const size_t semi = body.find(';', start);
    fields.push_back(body.substr(start, semi == std::string_view::npos ? std::string_view::npos : semi - start));
    if (semi == std::string_view::npos) return fields;
    start = semi + 1;
  }
}

// NAME=fit:A,B,C[,...][;ORIGIN;AXIS:FROM>TO;AXIS:FROM>TO]: the text after "fit:" is `body`.
std::string parse_cluster_def(SegmentDef d, const std::string& body, SegmentDef* out) {
  const std::string where = "The cluster '" + d.name + "'";
  const std::vector<std::string_view> fields = split_fields(body);
  std::string_view names = fields[0];
  for (size_t start = 0;;) {
    const size_t comma = names.find(',', start);
    const std::string name = trim(names.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
    if (name.empty()) return where + " must name its markers, separated by ',': NAME=fit:A,B,C.";
    if (std::find(d.cluster.begin(), d.cluster.end(), name) != d.cluster.end()) return where + " names the marker '" + name + "' twice.";
    d.cluster.push_back(name);
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  if (d.cluster.size() < 3) return where + " must name three markers or more (NAME=fit:A,B,C): two give no rotation about the line through them.";
  if (fields.size() == 1) {
    *out = std::move(d);
    return {};
  }
  if (fields.size() != 4) return where + " must give its markers, then an origin and two axes or nothing: NAME=fit:A,B,C;ORIGIN;AXIS:FROM>TO;AXIS:FROM>TO.";
  if (!parse_point(fields[1], &d.origin)) return where + ": its origin must be a marker, or markers joined by '+'.";
  if (std::string e = parse_axis(fields[2], "first", &d.primary); !e.empty()) return where + ": " + e;
  if (std::string e = parse_axis(fields[3], "second", &d.secondary); !e.empty()) return where + ": " + e;
  if (d.primary.axis == d.secondary.axis) return where + " names the axis " + std::string(1, char('x' + d.primary.axis)) + " twice: the two axes must differ.";
  for (const SegmentPoint* p : {&d.origin, &d.primary.from, &d.primary.to, &d.secondary.from, &d.secondary.to}) {
    for (const std::string& m : p->markers) {
      if (std::find(d.cluster.begin(), d.cluster.end(), m) == d.cluster.end()) {
        return where + ": its axes name '" + m + "', which is not one of its markers (they are built from the cluster's shape).";
      }
    }
  }
  *out = std::move(d);
  return {};
}

// A number as format_segment_def writes it: mm to 0.1.
std::string mm(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

}  // namespace

std::string parse_segment_def(std::string_view text, SegmentDef* out) {
  const std::string t = trim(text);
  const size_t eq = t.find('=');
  if (eq == std::string::npos || trim(std::string_view(t).substr(0, eq)).empty()) {
    return "The segment '" + t + "' must read NAME=ORIGIN;AXIS:FROM>TO;AXIS:FROM>TO.";
  }
  SegmentDef d;
  d.name = trim(std::string_view(t).substr(0, eq));
  const std::string_view body = std::string_view(t).substr(eq + 1);
  if (const size_t at = body.find('@'); at != std::string_view::npos) return parse_point_def(std::move(d), body, at, out);
  if (trim(body).rfind("fit:", 0) == 0) return parse_cluster_def(std::move(d), trim(body).substr(4), out);
  const std::vector<std::string_view> fields = split_fields(body);
  const std::string where = "The segment '" + d.name + "'";
  if (fields.size() != 3) return where + " must give an origin and two axes, separated by ';': NAME=ORIGIN;AXIS:FROM>TO;AXIS:FROM>TO.";
  if (!parse_point(fields[0], &d.origin)) return where + ": its origin must be a marker, or markers joined by '+'.";
  if (std::string e = parse_axis(fields[1], "first", &d.primary); !e.empty()) return where + ": " + e;
  if (std::string e = parse_axis(fields[2], "second", &d.secondary); !e.empty()) return where + ": " + e;
  if (d.primary.axis == d.secondary.axis) return where + " names the axis " + std::string(1, char('x' + d.primary.axis)) + " twice: the two axes must differ.";
  *out = std::move(d);
  return {};
}

std::string format_segment_def(const SegmentDef& d) {
  if (d.is_point()) return d.name + "=" + d.segment + "@" + mm(d.local[0]) + "," + mm(d.local[1]) + "," + mm(d.local[2]);
  const auto axis = [](const SegmentAxis& a) { return std::string(1, char('x' + a.axis)) + ":" + point_text(a.from) + ">" + point_text(a.to); };
  std::string head = d.name + "=";
  if (d.is_cluster()) {
    head += "fit:";
    for (size_t k = 0; k < d.cluster.size(); ++k) head += (k ? "," : "") + d.cluster[k];
    if (!d.has_axes()) return head;
    head += ";";
  }
  return head + point_text(d.origin) + ";" + axis(d.primary) + ";" + axis(d.secondary);
}

namespace {

// The axes e[0..2] of a frame whose axis `a` runs from p0 to p1 and whose axis `s` lies in the
// plane of that and s0 -> s1 (Gram-Schmidt), the third completing x y z; false (and *collinear)
// where a direction is zero or not finite or the two lie within 1 degree of one line.
bool frame_axes(const Vec& p0, const Vec& p1, const Vec& s0, const Vec& s1, int a, int s, Vec e[3], bool* collinear) {
  *collinear = false;
  // The third axis completes x y z: z = x × y, x = y × z, y = z × x.
  const int third = 3 - a - s;
  const bool cyclic = (a + 1) % 3 == s;  // (x, y), (y, z), (z, x): third = a × s; else s × a
  const Vec u = sub(p1, p0), w = sub(s1, s0);
  const double nu = std::sqrt(dot(u, u)), nw = std::sqrt(dot(w, w));
  if (!(nu > 0 && nw > 0 && std::isfinite(nu) && std::isfinite(nw))) {
    *collinear = true;
    return false;
  }
  e[a] = scaled(u, 1 / nu);
  const Vec perp = sub(w, scaled(e[a], dot(w, e[a])));
  const double np = std::sqrt(dot(perp, perp));
  if (!(np > kMinSine * nw && std::isfinite(np))) {
    *collinear = true;
    return false;
  }
  e[s] = scaled(perp, 1 / np);
  e[third] = cyclic ? cross(e[a], e[s]) : cross(e[s], e[a]);
  return true;
}

// p in the frame (origin o, axes e): its coordinates along each axis.
Vec in_frame(const Vec& p, const Vec& o, const Vec e[3]) {
  const Vec d = sub(p, o);
  return {{dot(d, e[0]), dot(d, e[1]), dot(d, e[2])}};
}

void size_body(Body* b, const std::string& name, size_t n) {
  b->name = name;
  for (Array<double>* a : {&b->x, &b->y, &b->z}) a->resize(n);
  for (Array<double>& a : b->angles) {  // no angles of its own: no convention
    a.resize(n);
    std::fill(a.data(), a.data() + n, kNaN);
  }
  b->rotation.resize(9 * n);
  b->tracked.resize(n);
}

// Frame i of b: origin o and axes e (columns of the rotation), or untracked (NaN) where !ok.
void set_pose(Body* b, size_t i, bool ok, const Vec& o, const Vec e[3]) {
  double* r = b->rotation.data() + 9 * i;
  b->tracked[i] = ok ? 1 : 0;
  b->x[i] = ok ? o.v[0] : kNaN;
  b->y[i] = ok ? o.v[1] : kNaN;
  b->z[i] = ok ? o.v[2] : kNaN;
  for (int col = 0; col < 3; ++col) {
    for (int row = 0; row < 3; ++row) r[3 * col + row] = ok ? e[col].v[row] : kNaN;  // column-major: column = axis
  }
}

// The mean of `cluster`'s points among the shape's (by name); the names are the cluster's.
Vec shape_point(const std::vector<std::string>& cluster, const std::vector<Eigen::Vector3d>& shape, const SegmentPoint& p) {
  Vec s{{0, 0, 0}};
  for (const std::string& name : p.markers) {
    const Eigen::Vector3d& q = shape[static_cast<size_t>(std::find(cluster.begin(), cluster.end(), name) - cluster.begin())];
    s.v[0] += q.x(), s.v[1] += q.y(), s.v[2] += q.z();
  }
  return scaled(s, 1.0 / static_cast<double>(p.markers.size()));
}

// The rotation R and translation t that best carry the points q onto p (least squares: the SVD
// of their cross-covariance, Söderkvist & Wedin 1993), over the `m` pairs given; false where the
// q given lie along one line (within 1 degree: no rotation about it).
bool fit_rigid(const Eigen::Vector3d* q, const Eigen::Vector3d* p, size_t m, Eigen::Matrix3d* r, Eigen::Vector3d* t) {
  Eigen::Vector3d qc = Eigen::Vector3d::Zero(), pc = Eigen::Vector3d::Zero();
  for (size_t j = 0; j < m; ++j) qc += q[j], pc += p[j];
  qc /= static_cast<double>(m);
  pc /= static_cast<double>(m);
  Eigen::Matrix3d h = Eigen::Matrix3d::Zero(), spread = Eigen::Matrix3d::Zero();
  for (size_t j = 0; j < m; ++j) {
    h += (q[j] - qc) * (p[j] - pc).transpose();
    spread += (q[j] - qc) * (q[j] - qc).transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
  eig.computeDirect(spread, Eigen::EigenvaluesOnly);
  const Eigen::Vector3d lambda = eig.eigenvalues();  // ascending
  if (!(lambda[1] > kMinSine * kMinSine * lambda[2])) return false;
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Matrix3d u = svd.matrixU(), v = svd.matrixV();
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  d(2, 2) = (v * u.transpose()).determinant() < 0 ? -1 : 1;  // a rotation, not a reflection
  *r = v * d * u.transpose();
  *t = pc - *r * qc;
  return r->allFinite() && t->allFinite();
}

// The markers of `names` in c (indices), or the first one missing in *missing.
bool find_names(const Capture& c, const std::vector<std::string>& names, std::vector<size_t>* out, std::string* missing) {
  SegmentPoint p;
  p.markers = names;
  return find_point(c, p, out, missing);
}

// Marker k of c at frame i; false where untracked or not finite.
bool marker_at(const Capture& c, size_t k, size_t i, Eigen::Vector3d* out) {
  const Marker& m = c.markers[k];
  if ((!m.tracked.empty() && !m.tracked[i]) || !std::isfinite(m.x[i] + m.y[i] + m.z[i])) return false;
  *out = {m.x[i], m.y[i], m.z[i]};
  return true;
}

MarkerSegment cluster_segment(const Capture& c, const SegmentDef& def, const Capture* reference) {
  MarkerSegment out;
  const Capture& ref = reference ? *reference : c;
  const std::string where = "The cluster '" + def.name + "'";
  std::vector<size_t> idx, ridx;
  std::string missing;
  if (!find_names(c, def.cluster, &idx, &missing)) {
    out.error = where + " needs the marker '" + missing + "', which the file does not have.";
    return out;
  }
  if (reference && !find_names(ref, def.cluster, &ridx, &missing)) {
    out.error = where + " needs the marker '" + missing + "', which the static trial does not have.";
    return out;
  }
  if (!reference) ridx = idx;
  const size_t k = idx.size();
  // The reference shape: each frame with every marker, carried onto the first such frame's
  // (centred, in the lab's axes) by its best fit, and averaged.
  std::vector<Eigen::Vector3d> first(k), shape(k, Eigen::Vector3d::Zero()), p(k);
  size_t complete = 0;
  for (size_t i = 0; i < ref.frame_count(); ++i) {
    bool all = true;
    for (size_t j = 0; j < k && all; ++j) all = marker_at(ref, ridx[j], i, &p[j]);
    if (!all) continue;
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3d& v : p) centre += v;
    centre /= static_cast<double>(k);
    if (!complete) {
      for (size_t j = 0; j < k; ++j) first[j] = p[j] - centre;
    }
    Eigen::Matrix3d r;
    Eigen::Vector3d t;
    if (!fit_rigid(first.data(), p.data(), k, &r, &t)) {
      out.error = where + "'s markers lie along one line (within 1 degree) in the " + (reference ? "static trial" : "file") +
                  ": they give no rotation about it.";
      return out;
    }
    for (size_t j = 0; j < k; ++j) shape[j] += r.transpose() * (p[j] - t);
    ++complete;
  }
  if (!complete) {
    std::string list;
    for (size_t j = 0; j < k; ++j) list += (j ? ", " : "") + def.cluster[j];
    out.error = where + " has no frame where all its markers (" + list + ") are present" + (reference ? " in the static trial" : "") +
                ", so it has no reference shape.";
    return out;
  }
  for (Eigen::Vector3d& v : shape) v /= static_cast<double>(complete);
  // The segment's frame in the shape's coordinates: its origin and axes built from the shape.
  Vec lo{{0, 0, 0}}, le[3] = {{{1, 0, 0}}, {{0, 1, 0}}, {{0, 0, 1}}};
  out.bone_from = out.bone_to = {kNaN, kNaN, kNaN};
  if (def.has_axes()) {
    const auto at = [&](const SegmentPoint& pt) { return shape_point(def.cluster, shape, pt); };
    bool collinear = false;
    if (!frame_axes(at(def.primary.from), at(def.primary.to), at(def.secondary.from), at(def.secondary.to), def.primary.axis,
                    def.secondary.axis, le, &collinear)) {
      out.error = where + ": its two axes lie along one line (within 1 degree) in its reference shape.";
      return out;
    }
    lo = at(def.origin);
    const Vec f = in_frame(at(def.primary.from), lo, le), to = in_frame(at(def.primary.to), lo, le);
    out.bone_from = {f.v[0], f.v[1], f.v[2]};
    out.bone_to = {to.v[0], to.v[1], to.v[2]};
  }
  Eigen::Matrix3d local;
  for (int col = 0; col < 3; ++col) local.col(col) = Eigen::Vector3d(le[col].v[0], le[col].v[1], le[col].v[2]);
  const Eigen::Vector3d local_origin(lo.v[0], lo.v[1], lo.v[2]);
  const size_t n = c.frame_count();
  Body& b = out.body;
  size_body(&b, def.name, n);
  b.residual.resize(n);
  std::vector<Eigen::Vector3d> q(k);
  for (size_t i = 0; i < n; ++i) {
    size_t m = 0;
    for (size_t j = 0; j < k; ++j) {
      if (marker_at(c, idx[j], i, &p[m])) q[m++] = shape[j];
    }
    Eigen::Matrix3d r;
    Eigen::Vector3d t;
    const bool enough = m >= 3;
    const bool ok = enough && fit_rigid(q.data(), p.data(), m, &r, &t);
    if (!enough) ++out.undefined;
    else if (!ok) ++out.collinear;
    else if (m < k) ++out.partial;
    Vec o, e[3];
    double rms = kNaN;
    if (ok) {
      double sq = 0;
      for (size_t j = 0; j < m; ++j) sq += (r * q[j] + t - p[j]).squaredNorm();
      rms = std::sqrt(sq / static_cast<double>(m));
      const Eigen::Matrix3d pose = r * local;
      const Eigen::Vector3d origin = r * local_origin + t;
      o = {{origin.x(), origin.y(), origin.z()}};
      for (int col = 0; col < 3; ++col) e[col] = {{pose(0, col), pose(1, col), pose(2, col)}};
    }
    set_pose(&b, i, ok, o, e);
    b.residual[i] = rms;
  }
  return out;
}

}  // namespace

MarkerSegment marker_segment(const Capture& c, const SegmentDef& def, const Capture* reference) {
  MarkerSegment out;
  if (def.is_point()) {
    out.error = "'" + def.name + "' is a point (NAME=SEGMENT@X,Y,Z), not a segment.";
    return out;
  }
  if (def.has_axes() && def.primary.axis == def.secondary.axis) {
    out.error = "The segment '" + def.name + "' names one axis twice.";
    return out;
  }
  if (def.is_cluster()) return cluster_segment(c, def, reference);
  std::vector<size_t> origin, pf, pt, sf, st;
  std::string missing;
  if (!find_point(c, def.origin, &origin, &missing) || !find_point(c, def.primary.from, &pf, &missing) ||
      !find_point(c, def.primary.to, &pt, &missing) || !find_point(c, def.secondary.from, &sf, &missing) ||
      !find_point(c, def.secondary.to, &st, &missing)) {
    out.error = "The segment '" + def.name + "' needs the marker '" + missing + "', which the file does not have.";
    return out;
  }
  const size_t n = c.frame_count();
  Body& b = out.body;
  size_body(&b, def.name, n);
  Vec bone[2] = {{{0, 0, 0}}, {{0, 0, 0}}};  // sums of the first axis' ends in the frame
  size_t boned = 0;
  for (size_t i = 0; i < n; ++i) {
    Vec o, p0, p1, s0, s1, e[3];
    bool ok = point_at(c, origin, i, &o) && point_at(c, pf, i, &p0) && point_at(c, pt, i, &p1) && point_at(c, sf, i, &s0) &&
              point_at(c, st, i, &s1);
    if (!ok) {
      ++out.undefined;
    } else {
      bool collinear = false;
      ok = frame_axes(p0, p1, s0, s1, def.primary.axis, def.secondary.axis, e, &collinear);
      if (collinear) ++out.collinear;
    }
    set_pose(&b, i, ok, o, e);
    if (ok) {
      for (int end = 0; end < 2; ++end) {
        const Vec l = in_frame(end ? p1 : p0, o, e);
        for (int j = 0; j < 3; ++j) bone[end].v[j] += l.v[j];
      }
      ++boned;
    }
  }
  for (int j = 0; j < 3; ++j) {
    out.bone_from[j] = boned ? bone[0].v[j] / static_cast<double>(boned) : kNaN;
    out.bone_to[j] = boned ? bone[1].v[j] / static_cast<double>(boned) : kNaN;
  }
  return out;
}

Marker segment_point(const Capture& c, const SegmentDef& def, std::string* error) {
  Marker m;
  const auto it = std::find_if(c.bodies.begin(), c.bodies.end(), [&](const Body& b) { return b.name == def.segment; });
  if (it == c.bodies.end()) {
    *error = "The point '" + def.name + "' is fixed in the segment '" + def.segment + "', which is not defined before it.";
    return m;
  }
  const Body& b = *it;
  const size_t n = c.frame_count();
  m.name = def.name;
  for (Array<double>* a : {&m.x, &m.y, &m.z}) a->resize(n);
  m.tracked.resize(n);
  const double* l = def.local.data();
  for (size_t i = 0; i < n; ++i) {
    const bool ok = i < b.tracked.size() && b.tracked[i];
    const double* r = b.rotation.data() + 9 * i;  // column-major: p = R l + t
    m.tracked[i] = ok ? 1 : 0;
    m.x[i] = ok ? b.x[i] + r[0] * l[0] + r[3] * l[1] + r[6] * l[2] : kNaN;
    m.y[i] = ok ? b.y[i] + r[1] * l[0] + r[4] * l[1] + r[7] * l[2] : kNaN;
    m.z[i] = ok ? b.z[i] + r[2] * l[0] + r[5] * l[1] + r[8] * l[2] : kNaN;
  }
  return m;
}

std::string collinear_sentence(const SegmentDef& d, const MarkerSegment& m) {
  if (!m.collinear) return {};
  const std::string frames = std::to_string(m.collinear) + " frame" + (m.collinear == 1 ? "" : "s");
  if (d.is_cluster()) {
    return "The cluster '" + d.name + "': on " + frames + " the markers present lie along one line (within 1 degree), so it has no pose there.";
  }
  return "The segment '" + d.name + "': on " + frames + " its two axes lie along one line (within 1 degree), so it has no pose there.";
}

std::vector<std::string> append_marker_segments(Capture* capture, const std::vector<SegmentDef>& defs, const Capture* reference) {
  std::vector<std::string> sentences;
  for (const SegmentDef& d : defs) {
    if (d.is_point()) {
      std::string error;
      Marker m = segment_point(*capture, d, &error);
      if (!error.empty()) sentences.push_back(error);
      else capture->markers.push_back(std::move(m));
      continue;
    }
    MarkerSegment m = marker_segment(*capture, d, reference);
    if (!m.error.empty()) {
      sentences.push_back(m.error);
      continue;
    }
    if (m.collinear) sentences.push_back(collinear_sentence(d, m));
    capture->bodies.push_back(std::move(m.body));
  }
  return sentences;
}

JointMeaning joint_meaning(std::string_view proximal, std::string_view distal) {
  std::string d(distal);
  for (char& ch : d) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  JointMeaning m;
  if (has(d, "thigh") || has(d, "femur") || has(d, "upleg") || has(d, "upperleg") || has(d, "upper leg")) {
    m.type = JointType::kHip;
  } else if (has(d, "shank") || has(d, "tibia") || has(d, "shin") || has(d, "leg")) {
    m.type = JointType::kKnee;
  } else if (has(d, "foot")) {
    m.type = JointType::kAnkle;
  }
  m.side = side_of(distal);
  if (m.side == JointSide::kNone) m.side = side_of(proximal);
  return m;
}

std::string joint_name(const JointMeaning& m, std::string_view proximal, std::string_view distal) {
  if (m.type == JointType::kOther) return std::string(distal) + " in " + std::string(proximal);
  const char* side = m.side == JointSide::kLeft ? "Left " : m.side == JointSide::kRight ? "Right " : "";
  const char* joint = m.type == JointType::kHip ? "hip" : m.type == JointType::kKnee ? "knee" : "ankle";
  std::string out = std::string(side) + joint;
  out[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(out[0])));
  return out;
}

std::array<double, 3> joint_signs(const JointMeaning& m) {
  // ZXY of the distal frame in the proximal one, frames X anterior, Y proximal, Z right:
  // +Z tilts the distal long axis backwards (hip flexion; the knee flexes the other way);
  // +X tilts it to the right (adduction of a right limb); +Y turns X towards the left (internal
  // rotation of a right limb). A left limb mirrors the last two.
  const double flex = m.type == JointType::kKnee ? -1 : 1;
  const double mirror = m.side == JointSide::kLeft ? -1 : 1;
  return {flex, mirror, mirror};
}

}  // namespace sixdof::analysis
