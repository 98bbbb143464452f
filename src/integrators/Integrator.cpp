#include "odyn/integrators/Integrator.h"

#include <cmath>
#include <sstream>

#include "odyn/core/Error.h"

namespace odyn {

std::string atTime(double t) {
  std::ostringstream os;
  os.precision(10);
  os << "at t = " << t << " s: ";
  return os.str();
}

OutputSchedule::OutputSchedule(double t0, double tEnd, double dt) : t0_(t0), tEnd_(tEnd), dt_(dt) {
  if (!(dt > 0) || !std::isfinite(dt)) throw Error("the output interval must be positive and finite");
  if (!(tEnd >= t0)) throw Error("the end time is before the start time");
  // The small allowance keeps a last interval that is a rounding error long from adding a row.
  n_ = static_cast<long>(std::ceil((tEnd - t0) / dt - 1e-9));
}

}  // namespace odyn
