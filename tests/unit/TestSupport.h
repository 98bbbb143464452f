#pragma once
// Helpers shared by the unit tests: random poses and finite differences.
#include <random>

#include "odyn/math/Rotation.h"
#include "odyn/system/Evaluation.h"
#include "odyn/system/Model.h"
#include "odyn/system/Workspace.h"

namespace odyn::test {

inline Vec3 randomVec(std::mt19937& rng, double scale = 1.0) {
  std::uniform_real_distribution<double> u(-scale, scale);
  return Vec3(u(rng), u(rng), u(rng));
}

inline Quat randomQuat(std::mt19937& rng) {
  std::normal_distribution<double> n(0, 1);
  Quat q(n(rng), n(rng), n(rng), n(rng));
  return q.normalized();
}

inline Mat3 randomFrame(std::mt19937& rng) { return rotationMatrix(randomQuat(rng)); }

/// Relative error of a against b, measured against max(1, |b|).
inline double relErr(const Mat& a, const Mat& b) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(1.0, b.cwiseAbs().maxCoeff());
}

}  // namespace odyn::test
