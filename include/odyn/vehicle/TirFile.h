#pragma once
// Reading tire data files in the TIR convention (ADAMS/MF-Tool property files: [SECTION]
// headers, KEY = value lines, '$' and '!' comments). odyn's Magic Formula is the book's at
// zero camber without turn slip, so a file is accepted only when every coefficient it gives is
// one odyn uses, a camber coefficient (no effect at zero camber), a relaxation coefficient
// (PTX*, PTY*: odyn's slip is steady-state), or zero. The scaling factors that act at zero
// camber are applied (LFZO, LCX ... LS, and LMY on the rolling resistance); camber scalings are
// ignored; the others (overturning moment, turn slip, speed-dependent friction) must be 1.
// [UNITS] is honoured for the dimensional entries odyn reads (FNOMIN, UNLOADED_RADIUS, WIDTH,
// VERTICAL_STIFFNESS, VERTICAL_DAMPING, NOMPRES, INFLPRES); ANGLE must be radians. MF 6.1 and
// 6.2 files: PKY4 and the inflation-pressure terms that act at zero camber (PPX1-4, PPY1-4,
// PPZ1, PFZ1 on the vertical stiffness) at dpi = (INFLPRES - NOMPRES) / NOMPRES. Anything else in the coefficient sections is an error naming the file, the line
// and the key, rather than a silently different tire. Not read: the sections that describe
// ranges, dimensions other than UNLOADED_RADIUS, the contour ([SHAPE]) and turn slip
// ([TURNSLIP_COEFFICIENTS], as an MF tool with turn slip switched off). FNOMIN and
// UNLOADED_RADIUS are required.
#include <optional>
#include <string>

#include "odyn/vehicle/MagicFormula.h"

namespace odyn {

struct TirData {
  MagicFormulaCoefficients mf;
  std::optional<double> width;  ///< WIDTH (m), drawn only
  std::optional<double> unloadedRadius, verticalStiffness, verticalDamping, rollingResistance;  ///< QSY1
  bool rightSide = false;  ///< TYRESIDE = 'RIGHT': the data describe a right-side tire
  double rollingResistanceScale = 1.0;  ///< LMY, already applied to rollingResistance
  /// PFZ1: the vertical stiffness at the inflation pressure is verticalStiffness (1 + PFZ1 dpi).
  double verticalStiffnessPressureFactor = 0.0;
};

/// Reads `path`; throws InputError (file, line) on a malformed or unsupported entry.
TirData readTirFile(const std::string& path);

}  // namespace odyn
