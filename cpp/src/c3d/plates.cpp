#include "c3d/plates.h"

#include <array>
#include <cctype>
#include <cmath>
#include <string>

namespace sixdof::c3d {

namespace {

using Vec = std::array<double, 3>;

Vec cross(const Vec& a, const Vec& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Vec minus(const Vec& a, const Vec& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double norm(const Vec& a) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }

// The plate's axes in the lab from its corners (1: +x+y, 2: -x+y, 3: -x-y, 4: +x-y in its own
// axes): x from corner 2 to 1, y from corner 4 to 1 made square to x, z = x cross y.
struct Axes {
  bool known = false;
  Vec centre{{0, 0, 0}}, x{{1, 0, 0}}, y{{0, 1, 0}}, z{{0, 0, 1}};
};
Axes axes_of(const std::array<Vec, 4>& c) {
  Axes a;
  Vec x = minus(c[0], c[1]);
  Vec y = minus(c[0], c[3]);
  Vec z = cross(x, y);
  y = cross(z, x);
  const double nx = norm(x), ny = norm(y), nz = norm(z);
  if (!(nx > 0 && ny > 0 && nz > 0) || !std::isfinite(nx * ny * nz)) return a;
  for (int k = 0; k < 3; ++k) {
    a.x[k] = x[k] / nx;
    a.y[k] = y[k] / ny;
    a.z[k] = z[k] / nz;
    a.centre[k] = (c[0][k] + c[1][k] + c[2][k] + c[3][k]) / 4;
  }
  a.known = true;
  return a;
}

// N.mm per unit of a moment channel ("Nmm", "N.mm", "Nm", "N*m"); N.mm where it says neither.
double moment_unit(std::string u) {
  std::string s;
  for (char ch : u) {
    if (std::isalpha(static_cast<unsigned char>(ch))) s += static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  }
  return s == "nm" ? 1000 : 1;
}
// Millimetres per unit of a length channel (type 1's COP).
double length_unit(std::string u) {
  for (char& ch : u) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return u == "m" ? 1000 : u == "cm" ? 10 : 1;
}

Channel named(const char* name, size_t n) {
  Channel c;
  c.name = name;
  c.values.resize(n);
  return c;
}

}  // namespace

std::vector<Capture> read_plates(const Parameters& params, const Capture& analog, double to_mm, double cop_min_force,
                                 reader::Diagnostics& diag) {
  std::vector<Capture> out;
  const Parameter* used_p = params.find("FORCE_PLATFORM", "USED");
  const size_t used = used_p ? static_cast<size_t>(std::fmax(0, used_p->count(0, 0))) : 0;
  if (used == 0) return out;
  const Parameter* type_p = params.find("FORCE_PLATFORM", "TYPE");
  const Parameter* channel_p = params.find("FORCE_PLATFORM", "CHANNEL");
  const std::vector<double> corners = params.numbers("FORCE_PLATFORM", "CORNERS");
  const std::vector<double> origins = params.numbers("FORCE_PLATFORM", "ORIGIN");
  const Parameter* cal_p = params.find("FORCE_PLATFORM", "CAL_MATRIX");
  const std::vector<std::string> units = params.strings("ANALOG", "UNITS");
  const size_t n = analog.frame.size();
  const auto unit_of = [&](size_t c) { return c < units.size() ? units[c] : std::string(); };
  bool warned_origin = false;

  for (size_t i = 0; i < used; ++i) {
    const std::string which = "Force plate " + std::to_string(i + 1);
    const int type = type_p ? static_cast<int>(type_p->number(i, 0)) : 0;
    if (type < 1 || type > 4) {
      diag.warn(WarningCode::kFormatQuirk, 0,
                which + " has FORCE_PLATFORM:TYPE " + std::to_string(type) +
                    "; types 1 to 4 are read, so it was left out (its channels are in the analog data).");
      continue;
    }
    const size_t inputs = type == 3 ? 8 : 6;
    const size_t rows = channel_p && !channel_p->dims.empty() ? channel_p->dims[0] : inputs;
    std::array<size_t, 8> ch{};
    bool channels_ok = channel_p && rows >= inputs;
    for (size_t k = 0; channels_ok && k < inputs; ++k) {
      const double c = channel_p->number(i * rows + k, 0);
      channels_ok = c >= 1 && c <= static_cast<double>(analog.channels.size());
      if (channels_ok) ch[k] = static_cast<size_t>(c) - 1;
    }
    if (!channels_ok) {
      diag.warn(WarningCode::kFormatQuirk, 0,
                which + ": FORCE_PLATFORM:CHANNEL does not name " + std::to_string(inputs) +
                    " of the file's " + std::to_string(analog.channels.size()) +
                    " analog channels for it, so it was left out.");
      continue;
    }
    std::array<Vec, 4> corner;
    for (size_t c = 0; c < 4; ++c) {
      for (size_t k = 0; k < 3; ++k) {
        const size_t at = i * 12 + c * 3 + k;
        corner[c][k] = at < corners.size() ? corners[at] * to_mm : std::nan("");
      }
    }
    Vec origin{{0, 0, 0}};
    for (size_t k = 0; k < 3; ++k) {
      if (i * 3 + k < origins.size() && std::isfinite(origins[i * 3 + k])) origin[k] = origins[i * 3 + k] * to_mm;
    }
    // The plate's origin lies below its surface: ORIGIN's z is negative in the plate's axes (z
    // down). Vicon's files store it positive (c3d.org's sample_02 readme); read those as negative.
    if (origin[2] > 0) {
      origin[2] = -origin[2];
      if (!warned_origin) {
        warned_origin = true;
        diag.warn(WarningCode::kFormatQuirk, 0,
                  which + ": FORCE_PLATFORM:ORIGIN puts the plate's origin above its surface (z > 0, as Vicon "
                          "writes it); it was read as below (z < 0).");
      }
    }
    std::array<double, 36> cal{};
    for (size_t k = 0; k < 6; ++k) cal[k * 6 + k] = 1;
    if (type == 4) {
      if (cal_p && cal_p->numbers.size() >= 36 * (i + 1)) {
        // First index fastest: element (row, col) at row + 6 col.
        for (size_t row = 0; row < 6; ++row) {
          for (size_t col = 0; col < 6; ++col) cal[row * 6 + col] = cal_p->numbers[36 * i + col * 6 + row];
        }
      } else {
        diag.warn(WarningCode::kFormatQuirk, 0,
                  which + " is of type 4 but FORCE_PLATFORM:CAL_MATRIX has no 6 x 6 matrix for it; its channels "
                          "were read as forces and moments (type 2).");
      }
    }
    const double moment_scale = type == 2 ? moment_unit(unit_of(ch[3])) : type == 1 ? moment_unit(unit_of(ch[5])) : 1;
    const double cop_scale = type == 1 ? length_unit(unit_of(ch[3])) : 1;
    const Axes axes = axes_of(corner);

    Capture c;
    c.kind = Kind::kForce;
    c.frame = analog.frame;
    c.time = analog.time;
    c.metadata.frequency = analog.metadata.frequency;
    c.metadata.samples = static_cast<int64_t>(n);
    c.metadata.data_included = "Force";
    c.metadata.description = axes.known ? "Force data in world (lab) coordinates" : "Force data in local (force plate) coordinates";
    static const char* const kNames[10] = {"Force_X", "Force_Y",  "Force_Z", "Moment_X", "Moment_Y",
                                           "Moment_Z", "COP_X", "COP_Y", "COP_Z", "Free_Moment"};
    for (const char* name : kNames) c.channels.push_back(named(name, n));
    const double* in[8];
    for (size_t k = 0; k < inputs; ++k) in[k] = analog.channels[ch[k]].values.data();
    const double nan = std::nan("");
    for (size_t j = 0; j < n; ++j) {
      Vec f, m;  // plate axes; m about the centre of the surface, N.mm
      if (type == 1) {
        f = {in[0][j], in[1][j], in[2][j]};
        const Vec cop{{in[3][j] * cop_scale, in[4][j] * cop_scale, 0}};
        m = cross(cop, f);
        m[2] += in[5][j] * moment_scale;
      } else if (type == 3) {
        const double* v[8];
        for (size_t k = 0; k < 8; ++k) v[k] = &in[k][j];
        const double fx12 = *v[0], fx34 = *v[1], fy14 = *v[2], fy23 = *v[3];
        const double fz1 = *v[4], fz2 = *v[5], fz3 = *v[6], fz4 = *v[7];
        const double a = origin[0], b = origin[1];
        f = {fx12 + fx34, fy14 + fy23, fz1 + fz2 + fz3 + fz4};
        m = {b * (fz1 + fz2 - fz3 - fz4), a * (fz2 + fz3 - fz1 - fz4), b * (fx34 - fx12) + a * (fy14 - fy23)};
        const Vec r = cross(f, Vec{{0, 0, origin[2]}});
        for (int k = 0; k < 3; ++k) m[k] += r[k];
      } else {
        double raw[6], fm[6];
        for (size_t k = 0; k < 6; ++k) raw[k] = in[k][j];
        for (size_t row = 0; row < 6; ++row) {
          double s = 0;
          for (size_t col = 0; col < 6; ++col) s += cal[row * 6 + col] * raw[col];
          fm[row] = s;
        }
        f = {fm[0], fm[1], fm[2]};
        m = {fm[3] * moment_scale, fm[4] * moment_scale, fm[5] * moment_scale};
        // From the plate's origin to the centre of its surface: M_s = M_o + F x ORIGIN.
        const Vec r = cross(f, origin);
        for (int k = 0; k < 3; ++k) m[k] += r[k];
      }
      const bool loaded = std::fabs(f[2]) >= cop_min_force;
      const double cx = loaded ? -m[1] / f[2] : nan;
      const double cy = loaded ? m[0] / f[2] : nan;
      const double tz = m[2] - (cx * f[1] - cy * f[0]);
      for (int k = 0; k < 3; ++k) {
        c.channels[k].values[j] = axes.x[k] * f[0] + axes.y[k] * f[1] + axes.z[k] * f[2];
        c.channels[3 + k].values[j] = (axes.x[k] * m[0] + axes.y[k] * m[1] + axes.z[k] * m[2]) / 1000;
        c.channels[6 + k].values[j] = axes.centre[k] + axes.x[k] * cx + axes.y[k] * cy;
      }
      c.channels[9].values[j] = tz / 1000;
    }
    ForcePlate plate;
    plate.name = which;
    plate.type = "C3D type " + std::to_string(type);
    plate.corners = corner;
    plate.length = norm(minus(corner[0], corner[1]));
    plate.width = norm(minus(corner[0], corner[3]));
    plate.offset = origin;
    plate.coordinates = axes.known ? PlateCoordinates::kLab : PlateCoordinates::kLocal;
    plate.force = {0, 1, 2};
    plate.moment = {3, 4, 5};
    plate.cop = {6, 7, 8};
    c.force_plates.push_back(std::move(plate));
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace sixdof::c3d
