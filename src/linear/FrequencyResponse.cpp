#include "odyn/linear/FrequencyResponse.h"

#include <Eigen/LU>
#include <cmath>

#include "odyn/core/Error.h"

namespace odyn {

std::vector<double> logFrequencies(double fMin, double fMax, int count) {
  if (!(fMin > 0 && fMax > fMin && count >= 2)) throw Error("frequency grid: need 0 < f_min < f_max and 2 or more points");
  std::vector<double> f(static_cast<std::size_t>(count));
  for (int k = 0; k < count; ++k) f[static_cast<std::size_t>(k)] = fMin * std::pow(fMax / fMin, double(k) / (count - 1));
  return f;
}

std::vector<std::complex<double>> frequencyResponse(const LinearModel& lin, int input, int output,
                                                    const std::vector<double>& frequenciesHz) {
  if (input < 0 || input >= lin.numInputs() || output < 0 || output >= lin.numOutputs())
    throw Error("frequency response: no such input or output");
  using CMat = Eigen::MatrixXcd;
  const int n = lin.numStates();
  const Eigen::VectorXcd b = lin.B.col(input).cast<std::complex<double>>();
  const Eigen::RowVectorXcd c = lin.C.row(output).cast<std::complex<double>>();
  std::vector<std::complex<double>> h;
  h.reserve(frequenciesHz.size());
  for (double f : frequenciesHz) {
    CMat M = -lin.A.cast<std::complex<double>>();
    M.diagonal().array() += std::complex<double>(0, 2 * M_PI * f);
    Eigen::FullPivLU<CMat> lu(M);
    if (n > 0 && !lu.isInvertible()) throw AnalysisError("frequency response: an undamped mode at " + std::to_string(f) + " Hz");
    const std::complex<double> direct = lin.D(output, input);
    h.push_back(n > 0 ? (c * lu.solve(b))(0) + direct : direct);
  }
  return h;
}

}  // namespace odyn
