#pragma once
// Reading tire data files in the TIR convention (ADAMS/MF-Tool property files: [SECTION]
// headers, KEY = value lines, '$' and '!' comments), MF 5.2 / PAC2002 (FITTYP 5, 6, 21) and
// MF 6.1 / 6.2 (61, 62). A file is accepted only when every coefficient it gives is one odyn
// uses (pure and combined slip, camber, the aligning, overturning and rolling resistance
// moments, the MF 6.1 pressure terms, PFZ1 on the vertical stiffness), a relaxation
// coefficient (PTX*, PTY*: odyn's slip is steady-state), QDZ5 (in neither family's formula),
// or zero. Scaling factors are applied as in the file; the ones of what odyn does not model
// (turn slip, speed-dependent friction) must be 1. Anything else in the coefficient sections
// is an error naming the file, the line and the key, rather than a silently different tire.
// [UNITS] is honoured for the dimensional entries odyn reads (FNOMIN, UNLOADED_RADIUS, WIDTH,
// VERTICAL_STIFFNESS, VERTICAL_DAMPING, NOMPRES, INFLPRES, LONGVL); ANGLE must be radians.
// Not read: the sections that describe ranges, dimensions other than UNLOADED_RADIUS, the
// contour ([SHAPE]) and turn slip ([TURNSLIP_COEFFICIENTS], as an MF tool with turn slip
// switched off). FNOMIN and UNLOADED_RADIUS are required.
#include <optional>
#include <string>

#include "odyn/vehicle/MagicFormula.h"

namespace odyn {

struct TirData {
  MagicFormulaCoefficients mf;
  std::optional<double> width;  ///< WIDTH (m), drawn only
  std::optional<double> unloadedRadius, verticalStiffness, verticalDamping;
  bool rightSide = false;  ///< TYRESIDE = 'RIGHT': the data describe a right-side tire
  /// PFZ1: the vertical stiffness at the inflation pressure is verticalStiffness (1 + PFZ1 dpi).
  double verticalStiffnessPressureFactor = 0.0;
};

/// Reads `path`; throws InputError (file, line) on a malformed or unsupported entry.
TirData readTirFile(const std::string& path);

}  // namespace odyn
