// analysis::analyse_plate(), free_moment() and resultant() (plates.h) for plates whose columns
// live in JS (web/lib/plates.js): one buffer per force, moment and COP column the plate has, and
// its time base; JS fills the views, then run() gives each plate's baseline, contacts and
// figures, and the series (free moment, resultant) as views.
#pragma once

#include <emscripten/val.h>

#include <array>
#include <string>
#include <vector>

#include "sixdof/array.h"
#include "sixdof/plates.h"

namespace sixdof::wasm {

class JsPlateContacts {
 public:
  // plates: [{ name, corners, coordinates, force, moment, cop: [i, i, i] (channel index, -1 where
  // none) }] as the reader gives capture.forcePlates (one per force file); samples: each
  // plate's sample count (an array of numbers, one per plate).
  JsPlateContacts(emscripten::val plates, emscripten::val samples);

  // [{ force, moment, cop: [Float64Array | null] x3, time: Float64Array }] per plate: views to
  // fill before any other call into the module.
  emscripten::val views();

  // options: { threshold, minContact, minFlight, minPeak, baselineFrom, baselineTo, weight (N),
  // standingFrom, standingTo } (numbers; NaN or absent: not given). Returns { weight, plates:
  // [{ name, baseline, sign, highest, warnings, error, freeMoment: { origin, residual, warnings,
  // error } }], resultantError, series: { contacts: [Float64Array] per plate (kFigures numbers per
  // contact: on, off, start, end, duration, peak, peakBW, timeToPeak, impulse, firstPeak,
  // firstPeakTime, loadingRate, loadingRateMax, loadingRateBW, loadingRateMaxBW), freeMoment:
  // [Float64Array | null] per plate, resultant: [fx, fy, fz, copX, copY] | null } }: the series
  // are views into this object, valid until the next call into the module (JS slices them at once).
  emscripten::val run(emscripten::val options);

 private:
  struct Plate {
    std::string name;
    bool local = true;
    analysis::CopFrame frame;
    std::array<Array<double>, 3> force, moment, cop;
    Array<double> time;
  };
  std::vector<Plate> plates_;
  std::vector<std::vector<double>> figures_;  // per plate, 15 numbers per contact
  std::vector<analysis::FreeMoment> moments_;
  analysis::Resultant resultant_;
};

}  // namespace sixdof::wasm
