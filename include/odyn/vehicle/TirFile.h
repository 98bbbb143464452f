#pragma once
// Reading tire data files in the TIR convention (ADAMS/MF-Tool property files: [SECTION]
// headers, KEY = value lines, '$' and '!' comments). odyn's Magic Formula is the book's at
// zero camber without turn slip, so a file is accepted only when every coefficient it gives is
// one odyn uses, a camber coefficient (no effect at zero camber), a relaxation coefficient
// (PTX*, PTY*: odyn's slip is steady-state), or zero; scaling factors other than LMUX and LMUY
// must be 1. Anything else in the coefficient sections is an error naming the file, the line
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
};

/// Reads `path`; throws InputError (file, line) on a malformed or unsupported entry.
TirData readTirFile(const std::string& path);

}  // namespace odyn
