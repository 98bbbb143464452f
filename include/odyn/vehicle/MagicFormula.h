#pragma once
// Pacejka's Magic Formula (Tyre and Vehicle Dynamics, 2nd ed. 2006, section 4.3.2; 3rd ed.
// 2012 and Besselink, Schmeitz and Pacejka 2010 for MF 6.1): pure and combined longitudinal
// and lateral slip, and the aligning moment (pneumatic trail, residual torque and the s Fx arm
// of combined slip), with the scaling factors and with camber, in the MF 5.2 / PAC2002 or the
// MF 6.1 form (`mf61`, from the file's FITTYP); the overturning and rolling-resistance
// moments (4.E69, 4.E70). Turn slip is not included.
namespace odyn {

struct MagicFormulaCoefficients {
  double FNOMIN = 4000;  ///< N
  // Longitudinal
  double PCX1 = 1.685, PDX1 = 1.210, PDX2 = -0.037, PEX1 = 0.344, PEX2 = 0.095, PEX3 = -0.020, PEX4 = 0;
  double PKX1 = 21.51, PKX2 = -0.163, PKX3 = 0.245, PHX1 = -0.002, PHX2 = 0.002, PVX1 = 0, PVX2 = 0;
  // Lateral
  double PCY1 = 1.193, PDY1 = -0.990, PDY2 = 0.145, PEY1 = -1.003, PEY2 = -0.537, PEY3 = -0.083;
  double PKY1 = -14.95, PKY2 = 2.130, PHY1 = 0.003, PHY2 = -0.001, PVY1 = 0.045, PVY2 = -0.024;
  double PKY4 = 2.0;  ///< MF 6.1: the curvature of K_ya against load (2 in MF 5.2)
  // Inflation pressure (MF 6.1, 6.2; Besselink et al. 2010): dpi = (INFLPRES - NOMPRES) /
  // NOMPRES, 0 unless both are given (Pa); the coefficients that act at zero camber.
  double NOMPRES = 0, INFLPRES = 0;
  double PPX1 = 0, PPX2 = 0, PPX3 = 0, PPX4 = 0, PPY1 = 0, PPY2 = 0, PPY3 = 0, PPY4 = 0, PPZ1 = 0;
  // Combined slip
  double RBX1 = 12.35, RBX2 = -10.77, RCX1 = 1.092, RHX1 = 0.007, REX1 = 0, REX2 = 0;
  double RBY1 = 6.461, RBY2 = 4.196, RBY3 = -0.015, RCY1 = 1.081, RHY1 = 0.009, RHY2 = 0, REY1 = 0, REY2 = 0;
  double RVY1 = 0.053, RVY2 = -0.073, RVY4 = 35.44, RVY5 = 1.9, RVY6 = -10.71;
  // Aligning moment
  double QBZ1 = 8.964, QBZ2 = -1.106, QBZ3 = -0.842, QBZ9 = 18.47, QBZ10 = 0, QCZ1 = 1.180;
  double QDZ1 = 0.100, QDZ2 = -0.001, QDZ6 = -0.008, QDZ7 = 0, QEZ1 = -1.609, QEZ2 = -0.359, QEZ3 = 0, QEZ4 = 0.174;
  double QHZ1 = 0.007, QHZ2 = -0.002, SSZ1 = 0.043, SSZ2 = 0.001;
  double UNLOADED_RADIUS = 0.313;  ///< R0 of the data set (m), the moment arm scale
  // Camber (inclination gamma; the book's gamma* = sin gamma). MF 5.2 / PAC2002 scale the
  // angle by LGAX, LGAY, LGAZ; MF 6.1 has no such factors and its own camber terms.
  bool mf61 = false;  ///< the MF 6.1/6.2 equations (FITTYP 61, 62), else MF 5.2 / PAC2002
  double PDX3 = 0, RBX3 = 0;
  double PDY3 = 0, PEY4 = 0, PEY5 = 0, PKY3 = 0, PKY5 = 0, PKY6 = 0, PKY7 = 0, PHY3 = 0, PVY3 = 0, PVY4 = 0, PPY5 = 0;
  double RVY3 = 0, RBY4 = 0;
  double QBZ4 = 0, QBZ5 = 0, QBZ6 = 0, QDZ3 = 0, QDZ4 = 0, QDZ8 = 0, QDZ9 = 0, QDZ10 = 0, QDZ11 = 0, QEZ5 = 0;
  double QHZ3 = 0, QHZ4 = 0, SSZ3 = 0, SSZ4 = 0, PPZ2 = 0;
  double LGAX = 1.0, LGAY = 1.0, LGAZ = 1.0, LKYC = 1.0, LKZC = 1.0;
  // Overturning moment (4.E69; MF 5.2 has QSX1-QSX3) and rolling resistance moment (4.E70;
  // MF 5.2 has QSY1-QSY4). QSY1 is the rolling resistance coefficient f_r; QSY7 = 1 keeps
  // M_y proportional to the load when a file does not give it. LONGVL: the reference speed V0.
  double QSX1 = 0, QSX2 = 0, QSX3 = 0, QSX4 = 0, QSX5 = 0, QSX6 = 0, QSX7 = 0, QSX8 = 0, QSX9 = 0, QSX10 = 0,
         QSX11 = 0, QSX12 = 0, QSX13 = 0, QSX14 = 0, PPMX1 = 0;
  double QSY1 = 0.01144053, QSY2 = 0, QSY3 = 0, QSY4 = 0, QSY5 = 0, QSY6 = 0, QSY7 = 1, QSY8 = 0;
  double LMX = 1.0, LVMX = 1.0, LMY = 1.0;
  double LONGVL = 16.7;  ///< m/s
  // Scaling factors (the book's lambdas): nominal load, pure slip (shape, peak, curvature,
  // stiffness, shifts), combined slip, trail, residual moment and the s arm.
  double LFZO = 1.0;
  double LCX = 1.0, LMUX = 1.0, LEX = 1.0, LKX = 1.0, LHX = 1.0, LVX = 1.0;
  double LCY = 1.0, LMUY = 1.0, LEY = 1.0, LKY = 1.0, LHY = 1.0, LVY = 1.0;
  double LXAL = 1.0, LYKA = 1.0, LVYKA = 1.0;
  double LTR = 1.0, LRES = 1.0, LS = 1.0;
};

/// The 205/60R15 data of Pacejka 2006 Table A3.1 (vehicle.md section 4), friction scaled so
/// the peak is `mu` at FNOMIN in both directions (LMUX = mu/1.210, LMUY = mu/0.990).
MagicFormulaCoefficients pacejka2006_205_60R15(double mu = 0.85);

struct SlipForces {
  double Fx = 0, Fy = 0;
  double Mz = 0;  ///< aligning moment about the road normal (N m), ISO signs
};

/// Steady-state forces at load Fz (N, >= 0), longitudinal slip kappa and slip angle alpha
/// (rad, in (-pi/2, pi/2); the formula uses the book's alpha* = tan alpha). The vertical
/// shifts carry the book's degressive friction scaling 10 L / (1 + 9 L) of LMUX, LMUY (4.E8). `offsets` in [0, 1] scales the shifts (SH, SV) that act at zero slip; the tire
/// element fades them at standstill. `gamma` is the inclination angle (rad, ISO: the top of
/// the wheel leaning to the tire's right, a rotation about the contact x axis, as Tire computes it). `direction` is sgn(V_cx), the wheel centre's speed along
/// the contact x axis, which the pneumatic trail and the residual torque carry (the book's
/// 4.E42 and 4.E47): rolling backwards the trail is ahead of the contact centre (the tire
/// element passes a value that goes smoothly through 0 at standstill).
SlipForces magicFormula(const MagicFormulaCoefficients& c, double Fz, double kappa, double alpha, double offsets = 1.0,
                        double direction = 1.0, double gamma = 0.0);
/// The relative inflation pressure dpi (0 when NOMPRES or INFLPRES is not given).
double relativePressure(const MagicFormulaCoefficients& c);
/// The overturning moment M_x about the contact x axis (N m, ISO: positive turns the wheel's
/// top to its right) at load Fz, lateral force Fy (the combined one) and inclination gamma
/// (4.E69 with the 2010 paper's QSX4-QSX14 and PPMX1; Fz0 = FNOMIN unscaled).
double overturningMoment(const MagicFormulaCoefficients& c, double Fz, double Fy, double gamma);
/// The rolling resistance moment M_y about the wheel's left-pointing spin axis (N m; negative
/// for a tire rolling forwards) at load Fz, longitudinal force Fx (combined), inclination
/// gamma and wheel-centre speed Vx (m/s): MF 5.2 -R0 Fz LMY {QSY1 + QSY2 Fx/Fz0 + QSY3 |Vx/V0|
/// + QSY4 (Vx/V0)^4}; MF 6.1 with Fz0 in front, the camber terms QSY5, QSY6 and the load and
/// pressure exponents QSY7, QSY8 (4.E70, 2010 paper A48).
double rollingResistanceMoment(const MagicFormulaCoefficients& c, double Fz, double Fx, double gamma, double Vx);
/// Slip stiffnesses dFx/dkappa and dFy/dalpha at zero slip (N, N/rad).
double longitudinalSlipStiffness(const MagicFormulaCoefficients& c, double Fz);
double corneringStiffness(const MagicFormulaCoefficients& c, double Fz, double gamma = 0.0);
/// The camber the Fx, Fy and Mz equations take: gamma* = sin(gamma), times LGAX, LGAY, LGAZ
/// in MF 5.2 / PAC2002.
double longitudinalCamber(const MagicFormulaCoefficients& c, double gamma);
double lateralCamber(const MagicFormulaCoefficients& c, double gamma);
double aligningCamber(const MagicFormulaCoefficients& c, double gamma);

}  // namespace odyn
