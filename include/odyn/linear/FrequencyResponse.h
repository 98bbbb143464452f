#pragma once
// Frequency response of a LinearModel, H(j w) = C (j w I - A)^-1 B + D.
#include <complex>
#include <vector>

#include "odyn/linear/LinearModel.h"

namespace odyn {

/// `count` frequencies (Hz) spaced logarithmically from fMin to fMax.
std::vector<double> logFrequencies(double fMin, double fMax, int count);

/// H_{output, input}(j 2 pi f) at each frequency f (Hz). Throws AnalysisError at a
/// frequency where j w I - A is singular (an undamped mode exactly at it).
std::vector<std::complex<double>> frequencyResponse(const LinearModel& lin, int input, int output,
                                                    const std::vector<double>& frequenciesHz);

}  // namespace odyn
