#pragma once
// LinearModel: the model linearized at an operating point (issue 15),
//   dx/dt = A x + B u,   y = C x + D u,
// in the independent coordinates of the constraint manifold: x holds the independent
// coordinates w of a coordinate partition of q, their rates, and the powertrain states left
// free by its active constraint rows. It has exactly as many states as the mechanism has
// degrees of freedom (twice: positions and rates) plus the powertrain's free states.
#include <string>
#include <vector>

#include "odyn/core/Types.h"

namespace odyn {

struct LinearModel {
  double time = 0.0;  ///< of the operating point
  Mat A, B, C, D;
  std::vector<std::string> stateNames, stateUnits;    ///< x, e.g. "chassis.z", "chassis.z_dot"
  std::vector<std::string> inputNames, outputNames;   ///< u (model inputs), y (result channels)
  std::vector<std::string> outputUnits;
  Vec x0, u0, y0;      ///< the operating point in x, u and y
  Vec stateSteps;      ///< central-difference step of each state (the column of A, C)
  Vec inputSteps;      ///< and of each input (the column of B, D)
  int mechanismDof = 0;       ///< independent coordinates w (x has 2 per DOF)
  int powertrainStates = 0;   ///< free powertrain states in x
  int fullStates = 0;         ///< the full state's size (q, qdot in r-p form and z)
  /// Powertrain states left out because nothing depends on them (an energy meter, a heat or
  /// fuel integral; LinearizationOptions::keepIntegrals).
  std::vector<std::string> droppedStates;
  std::string method;         ///< how the Jacobians were formed

  /// The "physical" coordinates the modes are read in: per body its x, y, z and its small
  /// rotations about its own axes (roll, pitch, yaw), per powertrain state the state itself.
  struct Coordinate {
    std::string name;     ///< e.g. "chassis pitch", "engine.speed"
    double weight = 0.0;  ///< mass or inertia (kinetic energy = 1/2 weight rate^2); 0: first order
  };
  std::vector<Coordinate> coordinates;
  /// Rates of the physical coordinates per unit x (rows: coordinates, columns: x): the body
  /// velocities (global rdot, body-frame omega') and powertrain states the state x moves.
  Mat rateMap;

  int numStates() const { return static_cast<int>(A.rows()); }
  int numInputs() const { return static_cast<int>(B.cols()); }
  int numOutputs() const { return static_cast<int>(C.rows()); }
};

}  // namespace odyn
