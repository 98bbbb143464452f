#include "odyn/vehicle/MagicFormula.h"

#include <cmath>

namespace odyn {

MagicFormulaCoefficients pacejka2006_205_60R15(double mu) {
  MagicFormulaCoefficients c;
  c.LMUX = mu / 1.210;
  c.LMUY = mu / 0.990;
  return c;
}

namespace {
double scaledNominalLoad(const MagicFormulaCoefficients& c) { return c.FNOMIN * c.LFZO; }  // F'z0 (4.E1)
// The friction scaling of the vertical shifts, "degressive" so that a low friction does not
// scale the shifts down in proportion (4.E8, A_mu = 10): 1 at lambda 1.
double shiftFrictionScale(double lambdaMu) { return 10.0 * lambdaMu / (1.0 + 9.0 * lambdaMu); }
}  // namespace

double relativePressure(const MagicFormulaCoefficients& c) {
  return c.NOMPRES > 0 && c.INFLPRES > 0 ? (c.INFLPRES - c.NOMPRES) / c.NOMPRES : 0.0;
}

double longitudinalSlipStiffness(const MagicFormulaCoefficients& c, double Fz) {  // 4.E15
  const double Fz0 = scaledNominalLoad(c), dfz = (Fz - Fz0) / Fz0, dpi = relativePressure(c);
  return Fz * (c.PKX1 + c.PKX2 * dfz) * std::exp(c.PKX3 * dfz) * (1 + c.PPX1 * dpi + c.PPX2 * dpi * dpi) * c.LKX;
}

double corneringStiffness(const MagicFormulaCoefficients& c, double Fz) {  // 4.E25, camber 0
  const double Fz0 = scaledNominalLoad(c), dpi = relativePressure(c);
  return c.PKY1 * Fz0 * (1 + c.PPY1 * dpi) * std::sin(c.PKY4 * std::atan(Fz / (c.PKY2 * (1 + c.PPY2 * dpi) * Fz0))) *
         c.LKY;
}

SlipForces magicFormula(const MagicFormulaCoefficients& c, double Fz, double kappa, double alpha, double offsets,
                        double direction) {
  SlipForces out;
  if (!(Fz > 0)) return out;
  const double Fz0 = scaledNominalLoad(c), dfz = (Fz - Fz0) / Fz0, dpi = relativePressure(c);
  // The formula's slip angle is alpha* = tan(alpha) (4.E3, the lateral slip velocity over the
  // forward one); the cosine factors take alpha itself (cos'alpha, 4.E6).
  const double alphaStar = std::tan(alpha);
  auto sgn = [](double x) { return x > 0 ? 1.0 : x < 0 ? -1.0 : 0.0; };
  // Pure longitudinal slip.
  const double SHx = offsets * (c.PHX1 + c.PHX2 * dfz) * c.LHX;
  const double SVx = offsets * Fz * (c.PVX1 + c.PVX2 * dfz) * c.LVX * shiftFrictionScale(c.LMUX);
  const double kx = kappa + SHx;
  const double Cx = c.PCX1 * c.LCX, Dx = (c.PDX1 + c.PDX2 * dfz) * (1 + c.PPX3 * dpi + c.PPX4 * dpi * dpi) * c.LMUX * Fz;
  const double Ex = std::min(1.0, (c.PEX1 + c.PEX2 * dfz + c.PEX3 * dfz * dfz) * (1 - c.PEX4 * sgn(kx)) * c.LEX);
  const double Bx = longitudinalSlipStiffness(c, Fz) / (Cx * Dx);
  const double Fx0 = Dx * std::sin(Cx * std::atan(Bx * kx - Ex * (Bx * kx - std::atan(Bx * kx)))) + SVx;
  // Pure lateral slip.
  const double SHy = offsets * (c.PHY1 + c.PHY2 * dfz) * c.LHY;
  const double muy = (c.PDY1 + c.PDY2 * dfz) * (1 + c.PPY3 * dpi + c.PPY4 * dpi * dpi) * c.LMUY;
  const double SVy = offsets * Fz * (c.PVY1 + c.PVY2 * dfz) * c.LVY * shiftFrictionScale(c.LMUY);
  const double ay = alphaStar + SHy;
  const double Cy = c.PCY1 * c.LCY, Dy = muy * Fz;
  const double Ey = std::min(1.0, (c.PEY1 + c.PEY2 * dfz) * (1 - c.PEY3 * sgn(ay)) * c.LEY);
  const double By = corneringStiffness(c, Fz) / (Cy * Dy);
  const double Fy0 = Dy * std::sin(Cy * std::atan(By * ay - Ey * (By * ay - std::atan(By * ay)))) + SVy;
  // Combined slip: weighting functions (the book's eqs. 4.E50-4.E67, camber 0).
  // Each weighting G = cos(C atan(B x - E (B x - atan(B x)))) at the shifted slip over its
  // value at the shift alone, so G is 1 at zero slip (4.E53-4.E57, 4.E61-4.E67).
  auto weight = [](double B, double C, double E, double x) { return std::cos(C * std::atan(B * x - E * (B * x - std::atan(B * x)))); };
  const double SHxa = c.RHX1, as = alphaStar + SHxa;
  const double Bxa = c.RBX1 * std::cos(std::atan(c.RBX2 * kappa)) * c.LXAL, Cxa = c.RCX1;
  const double Exa = std::min(1.0, c.REX1 + c.REX2 * dfz);
  const double Gxa = weight(Bxa, Cxa, Exa, as) / weight(Bxa, Cxa, Exa, SHxa);
  const double SHyk = c.RHY1 + c.RHY2 * dfz, ks = kappa + SHyk;
  const double Byk = c.RBY1 * std::cos(std::atan(c.RBY2 * (alphaStar - c.RBY3))) * c.LYKA, Cyk = c.RCY1;
  const double Eyk = std::min(1.0, c.REY1 + c.REY2 * dfz);
  const double Gyk = weight(Byk, Cyk, Eyk, ks) / weight(Byk, Cyk, Eyk, SHyk);
  const double DVyk = muy * Fz * (c.RVY1 + c.RVY2 * dfz) * std::cos(std::atan(c.RVY4 * alphaStar));
  const double SVyk = offsets * DVyk * std::sin(c.RVY5 * std::atan(c.RVY6 * kappa)) * c.LVYKA;
  out.Fx = Gxa * Fx0;
  out.Fy = Gyk * Fy0 + SVyk;
  // Aligning moment (the book's eqs. 4.E31-4.E49 and 4.E71-4.E78, camber 0, Vcx > 0).
  const double R0 = c.UNLOADED_RADIUS;
  const double Kya = corneringStiffness(c, Fz);
  const double Kyae = Kya + (Kya >= 0 ? 1e-9 : -1e-9);
  const double SHf = SHy + SVy / Kyae;
  const double SHt = offsets * (c.QHZ1 + c.QHZ2 * dfz);
  const double at = alphaStar + SHt, ar = alphaStar + SHf;
  const double Bt = (c.QBZ1 + c.QBZ2 * dfz + c.QBZ3 * dfz * dfz) * c.LKY / c.LMUY, Ct = c.QCZ1;
  const double Dt = Fz * (R0 / Fz0) * (c.QDZ1 + c.QDZ2 * dfz) * (1 - c.PPZ1 * dpi) * c.LTR * direction;
  const double Br = c.QBZ9 * c.LKY / c.LMUY + c.QBZ10 * By * Cy;
  const double Dr = offsets * Fz * R0 * (c.QDZ6 + c.QDZ7 * dfz) * c.LRES * c.LMUY * std::cos(alpha) * direction;
  // Combined slip: equivalent slip angles with the longitudinal slip folded in.
  const double kr = longitudinalSlipStiffness(c, Fz) / Kyae;
  auto equivalent = [&](double a) { return std::copysign(std::sqrt(a * a + kr * kr * kappa * kappa), a); };
  const double ate = equivalent(at), are = equivalent(ar);
  const double Et = std::min(1.0, (c.QEZ1 + c.QEZ2 * dfz + c.QEZ3 * dfz * dfz) *
                                      (1 + c.QEZ4 * (2 / M_PI) * std::atan(Bt * Ct * at)));
  const double t = Dt * std::cos(Ct * std::atan(Bt * ate - Et * (Bt * ate - std::atan(Bt * ate)))) * std::cos(alpha);
  const double Mzr = Dr * std::cos(std::atan(Br * are));
  const double FyPrime = Gyk * Fy0;  // F'y = Fy - SVyk, at camber 0
  const double s = R0 * (c.SSZ1 + c.SSZ2 * out.Fy / Fz0) * c.LS;
  out.Mz = -t * FyPrime + Mzr + s * out.Fx;
  return out;
}

}  // namespace odyn
