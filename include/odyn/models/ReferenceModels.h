#pragma once
// Published and analytic reference mechanisms, built in code. Tests use them as oracles,
// the benchmarks as workloads, the CLI as built-in demonstrations.
#include <array>
#include <memory>

#include "odyn/system/Model.h"

namespace odyn::models {

/// Planar slider-crank in 3-D absolute coordinates, crank driven at a constant rate:
/// crank angle theta(t) = theta0 + omega t about global z, crank length a, rod length L,
/// slider on a translational joint along global x. Redundant by construction (planar
/// revolutes): 21 equations, rank 18, 0 DOF. Bodies "crank", "rod", "slider".
struct SliderCrankData {
  double crank = 0.3, rod = 1.0, theta0 = 0.3, omega = 2.0;
};
std::unique_ptr<Model> drivenSliderCrank(const SliderCrankData& data = {});

/// Andrews' squeezing mechanism (Hairer & Wanner; Mazzia & Magherini test set) modelled in
/// absolute coordinates: 7 bodies "b1".."b7", 10 planar revolutes (the three loop joints at
/// E, "E23", "E24", "E26", are written so their x, y multipliers equal the test set's
/// lambda_1..6), the spring and the driving torque. Poses from the published q(0).
std::unique_ptr<Model> andrewsMechanism();
/// The test set's consistent initial angles q(0) (beta, Theta, gamma, Phi, delta, Omega, eps).
std::array<double, 7> andrewsInitialAngles();

/// ADAMS/Chrono Revolute_Case01: a 1 kg pendulum, CoM 2 m from a revolute about global y,
/// centroidal inertia (0.04, 0.1, 0.1), gravity 9.80665 m/s^2 along -z, at rest. Joint "rev"
/// has marker I on the pendulum and marker J on ground.
std::unique_ptr<Model> revolutePendulum();

/// Spatial four-bar with all four revolute axes parallel to z (joints "rA".."rD"): Gruebler
/// count -2, mobility 1, 3 redundant equations. Gravity along -y.
std::unique_ptr<Model> parallelFourBar();

/// Haug's slider-crank (Intermediate Dynamics, Example 6.1.8), as in the SUNDIALS IDAS
/// example idasSlCrank_dns: crank "crank" (inertia 1 about its pivot, its CoM), rod "rod"
/// (mass 1 and inertia 2 about its CoM, which is its slider end on the x axis), a
/// spring-damper (k = c = 1, free length 1) between the crank's and the rod's midpoints and a
/// horizontal force 1 on the rod. Starts at rest with the crank at 90 degrees.
std::unique_ptr<Model> haugSliderCrank();

/// The IFToMM A01 simple pendulum: a 1 kg point mass ("bob", with a small nominal inertia
/// that carries no load) on a massless 1 m link (a distance constraint to the origin), gravity
/// 9.81 along -y, released from rest at (x0, 0, 0).
std::unique_ptr<Model> simplePendulum(double x0 = 1.0);

/// The IFToMM A02 "N four-bar" type: n + 1 unit cranks "crank0".."crank<n>" pinned to ground
/// at x = 0, 1, ..., n (revolutes about z), their tops joined by n unit couplers
/// "coupler1".."coupler<n>"; every link a 1 kg slender rod, gravity 9.81 along -y. Starts with
/// the cranks vertical and crank angular velocity omega0 (rad/s, about z), so with
/// omega0 = -1 it swings through the singular horizontal positions. 1 DOF, 3 n redundant
/// equations. Its minimal-coordinate equation (crank angle theta from +x):
/// ((n+1)/3 + n) theta'' = -g cos(theta) ((n+1)/2 + n).
std::unique_ptr<Model> parallelCrankChain(int n, double omega0 = -1.0);

/// The Bennett linkage: the only movable closed loop of four revolutes with skew axes
/// (Bennett 1903). Denavit-Hartenberg links of lengths a, b, a, b and twists alpha, beta,
/// alpha, beta with a / sin(alpha) = b / sin(beta), offsets 0; the fourth link is the ground.
/// Closure: theta3 = -theta1, theta4 = -theta2, tan(theta1/2) tan(theta2/2) =
/// sin((beta+alpha)/2) / sin((beta-alpha)/2) (checked numerically on the transforms).
/// Bodies "link1".."link3" (1 kg slender rods), joints "r1".."r4", gravity 9.81 along -z,
/// at rest at theta1. Gruebler count -2, mobility 1: three redundant equations whose
/// identity changes with the pose (an overconstrained loop that moves).
std::unique_ptr<Model> bennettLinkage(double theta1 = 1.2, double a = 1.0, double alpha = 1.0471975511965976,
                                      double beta = 0.5235987755982988);

/// A chain of n bodies hanging from ground by spherical joints (n >= 1), under gravity.
std::unique_ptr<Model> sphericalChain(int n);

/// A chain of n 0.5 m links hanging horizontally from ground along +x by revolute joints
/// whose axes alternate between y (even joints) and z (odd ones): a 3-D pendulum chain of
/// n DOF ("link0".."link<n-1>", joints "rev0".., each link 1 kg, gravity 9.81 along -z).
/// Issue 12's scaling benchmark.
std::unique_ptr<Model> revoluteChain(int n);

}  // namespace odyn::models
