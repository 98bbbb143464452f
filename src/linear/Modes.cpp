#include "odyn/linear/Modes.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "odyn/core/Error.h"

namespace odyn {
namespace {

// Shares of each coordinate in a mode: kinetic energy (weight |rate|^2) where the mode
// moves anything with mass or inertia, else the states' own amplitudes (a neutral
// position, a first-order lag).
std::vector<std::pair<std::string, double>> participation(const LinearModel& lin, const Eigen::VectorXcd& phi,
                                                          bool moving) {
  std::vector<std::pair<std::string, double>> shares;
  double total = 0;
  if (moving) {
    const Eigen::VectorXcd rates = lin.rateMap.cast<std::complex<double>>() * phi;
    for (std::size_t i = 0; i < lin.coordinates.size(); ++i) {
      const double e = lin.coordinates[i].weight * std::norm(rates[static_cast<int>(i)]);
      if (e > 0) shares.emplace_back(lin.coordinates[i].name, e), total += e;
    }
  }
  if (!(total > 0)) {
    shares.clear();
    for (int i = 0; i < phi.size(); ++i) {
      const double e = std::norm(phi[i]);
      if (e > 0) shares.emplace_back(lin.stateNames[static_cast<std::size_t>(i)], e), total += e;
    }
  }
  for (auto& s : shares) s.second /= total;
  std::stable_sort(shares.begin(), shares.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  return shares;
}

}  // namespace

std::string Mode::dominant(double minShare) const {
  std::string text;
  char buf[32];
  for (const auto& [name, share] : participation) {
    if (share < minShare && !text.empty()) break;
    std::snprintf(buf, sizeof buf, " %.0f %%", 100 * share);
    text += (text.empty() ? "" : "; ") + name + buf;
  }
  return text;
}

std::vector<Mode> modalAnalysis(const LinearModel& lin) {
  std::vector<Mode> modes;
  if (lin.numStates() == 0) return modes;
  if (!lin.A.allFinite()) throw AnalysisError("modal analysis: the state matrix is not finite");
  Eigen::EigenSolver<Mat> es(lin.A, true);
  if (es.info() != Eigen::Success) throw AnalysisError("modal analysis: the eigenvalues did not converge");
  const double scale = std::max(1.0, es.eigenvalues().cwiseAbs().maxCoeff());
  for (int k = 0; k < lin.numStates(); ++k) {
    const std::complex<double> lambda = es.eigenvalues()[k];
    if (lambda.imag() < 0) continue;  // the pair is listed once, by its Im > 0 member
    Mode m;
    m.eigenvalue = lambda;
    m.oscillatory = lambda.imag() > 0;
    const double magnitude = std::abs(lambda);
    m.naturalFrequencyHz = magnitude / (2 * M_PI);
    m.dampedFrequencyHz = std::abs(lambda.imag()) / (2 * M_PI);
    m.dampingRatio = magnitude > 0 ? -lambda.real() / magnitude : 0.0;
    const Eigen::VectorXcd phi = es.eigenvectors().col(k);
    m.neutral = magnitude < 1e-5 * scale;
    m.participation = participation(lin, phi, !m.neutral);
    m.shape = lin.rateMap.cast<std::complex<double>>() * phi;
    if (m.shape.size() > 0) {
      Eigen::Index at = 0;
      if (m.shape.cwiseAbs().maxCoeff(&at) > 0) m.shape /= m.shape[at];
    }
    modes.push_back(std::move(m));
  }
  std::stable_sort(modes.begin(), modes.end(), [](const Mode& a, const Mode& b) {
    return a.naturalFrequencyHz < b.naturalFrequencyHz;
  });
  return modes;
}

}  // namespace odyn
