#pragma once
// Eigen-analysis of a LinearModel: each mode's eigenvalue, natural and damped frequency,
// damping ratio and the physical coordinates that carry it (by their share of the mode's
// kinetic energy, e.g. "chassis pitch 71 %").
#include <complex>
#include <string>
#include <utility>
#include <vector>

#include "odyn/linear/LinearModel.h"

namespace odyn {

struct Mode {
  std::complex<double> eigenvalue;  ///< 1/s; of a complex pair, the one with Im > 0
  bool oscillatory = false;         ///< a complex pair
  /// |lambda| below 1e-5 of the fastest mode's (and 1e-5 1/s): a rigid-body drift (a position
  /// or heading on the road, a wheel's spin angle), zero but for rounding. Double zero
  /// eigenvalues split into +-sqrt(rounding) pairs, so such a pair is neutral too.
  bool neutral = false;
  double naturalFrequencyHz = 0.0;  ///< |lambda| / 2 pi
  double dampedFrequencyHz = 0.0;   ///< |Im lambda| / 2 pi
  double dampingRatio = 0.0;        ///< -Re lambda / |lambda| (1 for a decaying real mode)
  /// Coordinates by their share of the mode (kinetic energy; the state's own amplitude
  /// for a mode without motion, e.g. a neutral position), largest first, shares sum to 1.
  std::vector<std::pair<std::string, double>> participation;
  /// The mode's rates of the physical coordinates (LinearModel::coordinates), scaled so the
  /// largest has magnitude 1 and phase 0.
  Eigen::VectorXcd shape;
  /// "chassis pitch 71 %; front_left_wheel z 12 %" (shares of at least `minShare`).
  std::string dominant(double minShare = 0.05) const;
};

/// The modes of lin.A, sorted by natural frequency (a complex pair once). Throws
/// AnalysisError when the eigenvalues cannot be computed.
std::vector<Mode> modalAnalysis(const LinearModel& lin);

}  // namespace odyn
