#include "odyn/vehicle/MagicFormula.h"

#include <algorithm>
#include <cmath>
#include <utility>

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

// gamma* = sin(gamma), scaled by MF 5.2's LGAX, LGAY, LGAZ (MF 6.1 has none).
double longitudinalCamber(const MagicFormulaCoefficients& c, double gamma) { return std::sin(gamma) * (c.mf61 ? 1.0 : c.LGAX); }
double lateralCamber(const MagicFormulaCoefficients& c, double gamma) { return std::sin(gamma) * (c.mf61 ? 1.0 : c.LGAY); }
double aligningCamber(const MagicFormulaCoefficients& c, double gamma) { return std::sin(gamma) * (c.mf61 ? 1.0 : c.LGAZ); }

double relativePressure(const MagicFormulaCoefficients& c) {
  return c.NOMPRES > 0 && c.INFLPRES > 0 ? (c.INFLPRES - c.NOMPRES) / c.NOMPRES : 0.0;
}

double longitudinalSlipStiffness(const MagicFormulaCoefficients& c, double Fz) {  // 4.E15
  const double Fz0 = scaledNominalLoad(c), dfz = (Fz - Fz0) / Fz0, dpi = relativePressure(c);
  return Fz * (c.PKX1 + c.PKX2 * dfz) * std::exp(c.PKX3 * dfz) * (1 + c.PPX1 * dpi + c.PPX2 * dpi * dpi) * c.LKX;
}

double corneringStiffness(const MagicFormulaCoefficients& c, double Fz, double gamma) {  // 4.E25
  const double Fz0 = scaledNominalLoad(c), dpi = relativePressure(c);
  const double gy = lateralCamber(c, gamma);
  const double PKY2 = c.PKY2 + (c.mf61 ? c.PKY5 * gy * gy : 0.0);
  return c.PKY1 * Fz0 * (1 + c.PPY1 * dpi) * (1 - c.PKY3 * std::abs(gy)) *
         std::sin(c.PKY4 * std::atan(Fz / (PKY2 * (1 + c.PPY2 * dpi) * Fz0))) * c.LKY;
}

namespace {

double sgn(double x) { return x > 0 ? 1.0 : x < 0 ? -1.0 : 0.0; }
// cos(C atan(B x - E (B x - atan(B x)))): the combined-slip weighting's shape.
double weight(double B, double C, double E, double x) { return std::cos(C * std::atan(B * x - E * (B * x - std::atan(B * x)))); }

struct Load {
  double Fz, Fz0, dfz, dpi;
};

struct Lateral {
  double Fy0, muy, By, Cy, SHy, SVy, Kya;
};

// Pure lateral slip at camber gamma (4.E19-4.E30; MF 6.1: the camber stiffness K_yg0 in S_Hy).
Lateral pureLateral(const MagicFormulaCoefficients& c, const Load& L, double alphaStar, double gamma, double offsets) {
  const double gs = std::sin(gamma), gy = lateralCamber(c, gamma), lmu = shiftFrictionScale(c.LMUY);
  Lateral y;
  y.Kya = corneringStiffness(c, L.Fz, gamma);
  const double Kyae = y.Kya + (y.Kya >= 0 ? 1e-9 : -1e-9);
  const double SVyg = L.Fz * (c.PVY3 + c.PVY4 * L.dfz) * gy * c.LKYC * lmu;
  y.SVy = offsets * (L.Fz * (c.PVY1 + c.PVY2 * L.dfz) * c.LVY * lmu + SVyg);
  double SHg;
  if (c.mf61) {
    const double Kyg0 = L.Fz * (c.PKY6 + c.PKY7 * L.dfz) * (1 + c.PPY5 * L.dpi) * c.LKYC;
    SHg = (Kyg0 * gs - SVyg) / Kyae;
  } else {
    SHg = c.PHY3 * gy * c.LKYC;
  }
  y.SHy = offsets * ((c.PHY1 + c.PHY2 * L.dfz) * c.LHY + SHg);
  y.muy = (c.PDY1 + c.PDY2 * L.dfz) * (1 + c.PPY3 * L.dpi + c.PPY4 * L.dpi * L.dpi) * (1 - c.PDY3 * gy * gy) * c.LMUY;
  const double ay = alphaStar + y.SHy;
  y.Cy = c.PCY1 * c.LCY;
  const double Dy = y.muy * L.Fz;
  const double Ey = std::min(1.0, (c.PEY1 + c.PEY2 * L.dfz) *
                                      (1 + (c.mf61 ? c.PEY5 * gy * gy : 0.0) - (c.PEY3 + c.PEY4 * gy) * sgn(ay)) * c.LEY);
  y.By = y.Kya / (y.Cy * Dy);
  y.Fy0 = Dy * std::sin(y.Cy * std::atan(y.By * ay - Ey * (y.By * ay - std::atan(y.By * ay)))) + y.SVy;
  return y;
}

// The lateral force's combined-slip weighting G_yk and shift S_Vyk (4.E61-4.E67).
std::pair<double, double> combinedLateral(const MagicFormulaCoefficients& c, const Load& L, const Lateral& y, double kappa,
                                          double alphaStar, double gamma, double offsets) {
  const double gs = std::sin(gamma);
  const double SHyk = c.RHY1 + c.RHY2 * L.dfz, ks = kappa + SHyk;
  const double Byk = (c.RBY1 + (c.mf61 ? c.RBY4 * gs * gs : 0.0)) * std::cos(std::atan(c.RBY2 * (alphaStar - c.RBY3))) * c.LYKA;
  const double Cyk = c.RCY1, Eyk = std::min(1.0, c.REY1 + c.REY2 * L.dfz);
  const double Gyk = weight(Byk, Cyk, Eyk, ks) / weight(Byk, Cyk, Eyk, SHyk);
  const double DVyk = y.muy * L.Fz * (c.RVY1 + c.RVY2 * L.dfz + c.RVY3 * gs) * std::cos(std::atan(c.RVY4 * alphaStar));
  return {Gyk, offsets * DVyk * std::sin(c.RVY5 * std::atan(c.RVY6 * kappa)) * c.LVYKA};
}

}  // namespace

SlipForces magicFormula(const MagicFormulaCoefficients& c, double Fz, double kappa, double alpha, double offsets,
                        double direction, double gamma) {
  SlipForces out;
  if (!(Fz > 0)) return out;
  const double Fz0 = scaledNominalLoad(c);
  const Load L{Fz, Fz0, (Fz - Fz0) / Fz0, relativePressure(c)};
  const double dfz = L.dfz, dpi = L.dpi, gs = std::sin(gamma), gx = longitudinalCamber(c, gamma), gz = aligningCamber(c, gamma);
  // The formula's slip angle is alpha* = tan(alpha) (4.E3, the lateral slip velocity over the
  // forward one); the cosine factors take alpha itself (cos'alpha, 4.E6).
  const double alphaStar = std::tan(alpha);
  // Pure longitudinal slip (4.E9-4.E18).
  const double SHx = offsets * (c.PHX1 + c.PHX2 * dfz) * c.LHX;
  const double SVx = offsets * Fz * (c.PVX1 + c.PVX2 * dfz) * c.LVX * shiftFrictionScale(c.LMUX);
  const double kx = kappa + SHx;
  const double Cx = c.PCX1 * c.LCX;
  const double Dx = (c.PDX1 + c.PDX2 * dfz) * (1 + c.PPX3 * dpi + c.PPX4 * dpi * dpi) * (1 - c.PDX3 * gx * gx) * c.LMUX * Fz;
  const double Ex = std::min(1.0, (c.PEX1 + c.PEX2 * dfz + c.PEX3 * dfz * dfz) * (1 - c.PEX4 * sgn(kx)) * c.LEX);
  const double Bx = longitudinalSlipStiffness(c, Fz) / (Cx * Dx);
  const double Fx0 = Dx * std::sin(Cx * std::atan(Bx * kx - Ex * (Bx * kx - std::atan(Bx * kx)))) + SVx;
  const Lateral y = pureLateral(c, L, alphaStar, gamma, offsets);
  // Combined slip (4.E50-4.E67): each weighting G at the shifted slip over its value at the
  // shift alone, so G is 1 at zero slip.
  const double SHxa = c.RHX1, as = alphaStar + SHxa;
  const double Bxa = (c.RBX1 + (c.mf61 ? c.RBX3 * gs * gs : 0.0)) * std::cos(std::atan(c.RBX2 * kappa)) * c.LXAL, Cxa = c.RCX1;
  const double Exa = std::min(1.0, c.REX1 + c.REX2 * dfz);
  const double Gxa = weight(Bxa, Cxa, Exa, as) / weight(Bxa, Cxa, Exa, SHxa);
  const auto [Gyk, SVyk] = combinedLateral(c, L, y, kappa, alphaStar, gamma, offsets);
  out.Fx = Gxa * Fx0;
  out.Fy = Gyk * y.Fy0 + SVyk;
  // Aligning moment (4.E31-4.E49, 4.E71-4.E78, Vcx > 0 up to `direction`).
  const double R0 = c.UNLOADED_RADIUS;
  const double Kyae = y.Kya + (y.Kya >= 0 ? 1e-9 : -1e-9);
  const double SHf = y.SHy + y.SVy / Kyae;
  const double SHt = offsets * (c.QHZ1 + c.QHZ2 * dfz + (c.QHZ3 + c.QHZ4 * dfz) * gz);
  const double at = alphaStar + SHt, ar = alphaStar + SHf;
  const double Bt = (c.QBZ1 + c.QBZ2 * dfz + c.QBZ3 * dfz * dfz) *
                    (1 + c.QBZ4 * gz + c.QBZ5 * std::abs(gz) + (c.mf61 ? c.QBZ6 * gz * gz : 0.0)) * c.LKY / c.LMUY;
  const double Ct = c.QCZ1;
  const double Dt = Fz * (R0 / Fz0) * (c.QDZ1 + c.QDZ2 * dfz) * (1 - c.PPZ1 * dpi) * (1 + c.QDZ3 * gz + c.QDZ4 * gz * gz) *
                    c.LTR * direction;
  const double Br = c.QBZ9 * c.LKY / c.LMUY + c.QBZ10 * y.By * y.Cy;
  const double camberArm = c.mf61 ? (c.QDZ8 + c.QDZ9 * dfz) * (1 + c.PPZ2 * dpi) + (c.QDZ10 + c.QDZ11 * dfz) * std::abs(gz)
                                  : c.QDZ8 + c.QDZ9 * dfz;
  const double Dr = offsets * Fz * R0 * ((c.QDZ6 + c.QDZ7 * dfz) * c.LRES + camberArm * gz * c.LKZC) * c.LMUY *
                    std::cos(alpha) * direction;
  // Combined slip: equivalent slip angles with the longitudinal slip folded in.
  const double kr = longitudinalSlipStiffness(c, Fz) / Kyae;
  auto equivalent = [&](double a) { return std::copysign(std::sqrt(a * a + kr * kr * kappa * kappa), a); };
  const double ate = equivalent(at), are = equivalent(ar);
  const double Et = std::min(1.0, (c.QEZ1 + c.QEZ2 * dfz + c.QEZ3 * dfz * dfz) *
                                      (1 + (c.QEZ4 + c.QEZ5 * gz) * (2 / M_PI) * std::atan(Bt * Ct * at)));
  const double t = Dt * std::cos(Ct * std::atan(Bt * ate - Et * (Bt * ate - std::atan(Bt * ate)))) * std::cos(alpha);
  const double Mzr = Dr * std::cos(std::atan(Br * are));
  // F'y = Fy - S_Vyk; MF 6.1 takes it at zero camber (4.E74).
  double FyPrime = Gyk * y.Fy0;
  if (c.mf61 && gamma != 0.0) {
    const Lateral y0 = pureLateral(c, L, alphaStar, 0.0, offsets);
    FyPrime = combinedLateral(c, L, y0, kappa, alphaStar, 0.0, offsets).first * y0.Fy0;
  }
  const double s = R0 * (c.SSZ1 + c.SSZ2 * out.Fy / Fz0 + (c.SSZ3 + c.SSZ4 * dfz) * gz) * c.LS;
  out.Mz = -t * FyPrime + Mzr + s * out.Fx;
  return out;
}

double overturningMoment(const MagicFormulaCoefficients& c, double Fz, double Fy, double gamma) {
  if (!(Fz > 0)) return 0.0;
  const double R0 = c.UNLOADED_RADIUS, fz = Fz / c.FNOMIN, fy = Fy / c.FNOMIN, g = gamma;
  const double dpi = relativePressure(c);
  const double inner = c.QSX1 * c.LVMX - c.QSX2 * g * (1 + c.PPMX1 * dpi) - c.QSX12 * g * std::abs(g) + c.QSX3 * fy +
                       c.QSX4 * std::cos(c.QSX5 * std::atan(std::pow(c.QSX6 * fz, 2))) *
                           std::sin(c.QSX7 * g + c.QSX8 * std::atan(c.QSX9 * fy)) +
                       c.QSX10 * std::atan(c.QSX11 * fz) * g;
  return R0 * Fz * c.LMX * inner + R0 * Fy * c.LMX * (c.QSX13 + c.QSX14 * std::abs(g));
}

double rollingResistanceMoment(const MagicFormulaCoefficients& c, double Fz, double Fx, double gamma, double Vx) {
  if (!(Fz > 0)) return 0.0;
  const double R0 = c.UNLOADED_RADIUS, V0 = c.LONGVL > 0 ? c.LONGVL : 16.7, vr = Vx / V0;
  const double base = c.QSY1 + c.QSY2 * Fx / c.FNOMIN + c.QSY3 * std::abs(vr) + c.QSY4 * std::pow(vr, 4);
  if (!c.mf61) return -R0 * Fz * c.LMY * base;
  const double fz = Fz / c.FNOMIN;
  const double pressureRatio = c.NOMPRES > 0 && c.INFLPRES > 0 ? c.INFLPRES / c.NOMPRES : 1.0;
  return -R0 * c.FNOMIN * c.LMY * (base + (c.QSY5 + c.QSY6 * fz) * gamma * gamma) * std::pow(fz, c.QSY7) *
         std::pow(pressureRatio, c.QSY8);
}

}  // namespace odyn
