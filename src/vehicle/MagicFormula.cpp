#include "odyn/vehicle/MagicFormula.h"

#include <cmath>

namespace odyn {

MagicFormulaCoefficients pacejka2006_205_60R15(double mu) {
  MagicFormulaCoefficients c;
  c.LMUX = mu / 1.210;
  c.LMUY = mu / 0.990;
  return c;
}

double longitudinalSlipStiffness(const MagicFormulaCoefficients& c, double Fz) {
  const double dfz = (Fz - c.FNOMIN) / c.FNOMIN;
  return Fz * (c.PKX1 + c.PKX2 * dfz) * std::exp(c.PKX3 * dfz);
}

double corneringStiffness(const MagicFormulaCoefficients& c, double Fz) {
  return c.PKY1 * c.FNOMIN * std::sin(2 * std::atan(Fz / (c.PKY2 * c.FNOMIN)));
}

SlipForces magicFormula(const MagicFormulaCoefficients& c, double Fz, double kappa, double alpha, double offsets) {
  SlipForces out;
  if (!(Fz > 0)) return out;
  const double dfz = (Fz - c.FNOMIN) / c.FNOMIN;
  auto sgn = [](double x) { return x > 0 ? 1.0 : x < 0 ? -1.0 : 0.0; };
  // Pure longitudinal slip.
  const double SHx = offsets * (c.PHX1 + c.PHX2 * dfz);
  const double SVx = offsets * Fz * (c.PVX1 + c.PVX2 * dfz) * c.LMUX;
  const double kx = kappa + SHx;
  const double Cx = c.PCX1, Dx = (c.PDX1 + c.PDX2 * dfz) * c.LMUX * Fz;
  const double Ex = std::min(1.0, (c.PEX1 + c.PEX2 * dfz + c.PEX3 * dfz * dfz) * (1 - c.PEX4 * sgn(kx)));
  const double Bx = longitudinalSlipStiffness(c, Fz) / (Cx * Dx);
  const double Fx0 = Dx * std::sin(Cx * std::atan(Bx * kx - Ex * (Bx * kx - std::atan(Bx * kx)))) + SVx;
  // Pure lateral slip.
  const double SHy = offsets * (c.PHY1 + c.PHY2 * dfz);
  const double muy = (c.PDY1 + c.PDY2 * dfz) * c.LMUY;
  const double SVy = offsets * Fz * (c.PVY1 + c.PVY2 * dfz) * c.LMUY;
  const double ay = alpha + SHy;
  const double Cy = c.PCY1, Dy = muy * Fz;
  const double Ey = std::min(1.0, c.PEY1 + c.PEY2 * dfz);
  const double By = corneringStiffness(c, Fz) / (Cy * Dy);
  const double Fy0 = Dy * std::sin(Cy * std::atan(By * ay - Ey * (By * ay - std::atan(By * ay)))) + SVy;
  // Combined slip: weighting functions (the book's eqs. 4.E50-4.E67, camber 0).
  const double SHxa = c.RHX1, as = alpha + SHxa;
  const double Bxa = c.RBX1 * std::cos(std::atan(c.RBX2 * kappa)), Cxa = c.RCX1;
  const double Gxa = std::cos(Cxa * std::atan(Bxa * as)) / std::cos(Cxa * std::atan(Bxa * SHxa));
  const double SHyk = c.RHY1, ks = kappa + SHyk;
  const double Byk = c.RBY1 * std::cos(std::atan(c.RBY2 * (alpha - c.RBY3))), Cyk = c.RCY1;
  const double Gyk = std::cos(Cyk * std::atan(Byk * ks)) / std::cos(Cyk * std::atan(Byk * SHyk));
  const double DVyk = muy * Fz * (c.RVY1 + c.RVY2 * dfz) * std::cos(std::atan(c.RVY4 * alpha));
  const double SVyk = offsets * DVyk * std::sin(c.RVY5 * std::atan(c.RVY6 * kappa));
  out.Fx = Gxa * Fx0;
  out.Fy = Gyk * Fy0 + SVyk;
  return out;
}

}  // namespace odyn
