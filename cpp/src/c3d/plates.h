// The third stage of the C3D reader: FORCE_PLATFORM's plates as the force exports QTM writes, one
// Capture per plate, from the analog channels already in physical units.
#pragma once

#include <vector>

#include "c3d/parameters.h"
#include "reader/diagnostics.h"
#include "sixdof/capture.h"

namespace sixdof::c3d {

// analog: the analog capture (frame, time, channels, metadata at ANALOG:RATE). to_mm: POINT:UNITS
// to millimetres (CORNERS and ORIGIN are in them). Each plate's capture has the channels
// Force_X/Y/Z (N), Moment_X/Y/Z (Nm, about the centre of the plate's surface), COP_X/Y/Z (mm, NaN
// below cop_min_force N of vertical force) and Free_Moment (Nm, about the vertical at the COP),
// all in the lab's axes (ForcePlate::coordinates kLab), with the ForcePlate from CORNERS and
// ORIGIN. A plate that cannot be computed (an unknown type, channels outside the file) is left
// out with a warning.
std::vector<Capture> read_plates(const Parameters& params, const Capture& analog, double to_mm, double cop_min_force,
                                 reader::Diagnostics& diag);

}  // namespace sixdof::c3d
