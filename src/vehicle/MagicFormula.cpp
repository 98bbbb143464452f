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

SlipForces magicFormula(const MagicFormulaCoefficients& c, double Fz, double kappa, double alpha, double offsets,
                        double direction) {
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
  const double Ey = std::min(1.0, (c.PEY1 + c.PEY2 * dfz) * (1 - c.PEY3 * sgn(ay)));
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
  // Aligning moment (the book's eqs. 4.E31-4.E49 and 4.E71-4.E78, camber 0, Vcx > 0).
  const double R0 = c.UNLOADED_RADIUS, Fz0 = c.FNOMIN;
  const double Kya = corneringStiffness(c, Fz);
  const double Kyae = Kya + (Kya >= 0 ? 1e-9 : -1e-9);
  const double SHf = SHy + SVy / Kyae;
  const double SHt = offsets * (c.QHZ1 + c.QHZ2 * dfz);
  const double at = alpha + SHt, ar = alpha + SHf;
  const double Bt = (c.QBZ1 + c.QBZ2 * dfz + c.QBZ3 * dfz * dfz) / c.LMUY, Ct = c.QCZ1;
  const double Dt = Fz * (R0 / Fz0) * (c.QDZ1 + c.QDZ2 * dfz) * direction;
  const double Br = c.QBZ9 / c.LMUY + c.QBZ10 * By * Cy;
  const double Dr = offsets * Fz * R0 * (c.QDZ6 + c.QDZ7 * dfz) * c.LMUY * std::cos(alpha) * direction;
  // Combined slip: equivalent slip angles with the longitudinal slip folded in.
  const double kr = longitudinalSlipStiffness(c, Fz) / Kyae;
  auto equivalent = [&](double a) { return std::copysign(std::sqrt(a * a + kr * kr * kappa * kappa), a); };
  const double ate = equivalent(at), are = equivalent(ar);
  const double Et = std::min(1.0, (c.QEZ1 + c.QEZ2 * dfz + c.QEZ3 * dfz * dfz) *
                                      (1 + c.QEZ4 * (2 / M_PI) * std::atan(Bt * Ct * at)));
  const double t = Dt * std::cos(Ct * std::atan(Bt * ate - Et * (Bt * ate - std::atan(Bt * ate)))) * std::cos(alpha);
  const double Mzr = Dr * std::cos(std::atan(Br * are));
  const double FyPrime = Gyk * Fy0;  // F'y = Fy - SVyk, at camber 0
  const double s = R0 * (c.SSZ1 + c.SSZ2 * out.Fy / Fz0);
  out.Mz = -t * FyPrime + Mzr + s * out.Fx;
  return out;
}

}  // namespace odyn
