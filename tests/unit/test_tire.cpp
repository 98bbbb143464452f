// The Magic Formula tire against the properties vehicle.md section 4 computed independently
// for the 205/60R15 set (scaled to mu = 0.85), and the tire element's contact kinematics.
#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <fstream>
#include <sstream>

#include "odyn/math/Rotation.h"
#include "odyn/system/Evaluation.h"
#include "odyn/core/Error.h"
#include "odyn/io/ModelFile.h"
#include "TestFiles.h"
#include "odyn/vehicle/Tire.h"
#include "odyn/vehicle/TirFile.h"

using namespace odyn;

TEST(MagicFormula, SlipStiffnessesAndPeakFrictionMatchVehicleMd) {
  const auto c = pacejka2006_205_60R15(0.85);
  // Rear (2737 N) and front (4281 N) static loads; vehicle.md gives 3 significant digits.
  EXPECT_NEAR(longitudinalSlipStiffness(c, 2737) / 54.6e3, 1.0, 5e-3);
  EXPECT_NEAR(longitudinalSlipStiffness(c, 4281) / 93.6e3, 1.0, 5e-3);
  EXPECT_NEAR(std::abs(corneringStiffness(c, 2737)) / 34.8e3, 1.0, 5e-3);
  EXPECT_NEAR(std::abs(corneringStiffness(c, 4281)) / 48.0e3, 1.0, 5e-3);
  for (auto [Fz, mu] : {std::pair{2737.0, 0.858}, std::pair{4281.0, 0.848}}) {
    double best = 0, kBest = 0;
    for (double k = 0; k < 0.4; k += 1e-4) {
      const double fx = magicFormula(c, Fz, k, 0.0).Fx / Fz;
      if (fx > best) { best = fx; kBest = k; }
    }
    EXPECT_NEAR(best, mu, 1.5e-3) << Fz;
    EXPECT_GT(kBest, 0.09);
    EXPECT_LT(kBest, 0.12);
  }
  // At FNOMIN the friction scaling gives peak mu = 0.85 exactly (the D factor).
  double peak = 0;
  for (double k = 0; k < 0.4; k += 1e-5) peak = std::max(peak, magicFormula(c, 4000, k, 0.0, 0.0).Fx / 4000);
  EXPECT_NEAR(peak, 0.85, 1e-6);
}

TEST(MagicFormula, CombinedSlipReducesBothForcesAndSignsAreRestoring) {
  const auto c = pacejka2006_205_60R15(0.85);
  const SlipForces pureX = magicFormula(c, 4000, 0.05, 0.0, 0.0), pureY = magicFormula(c, 4000, 0.0, 0.05, 0.0);
  const SlipForces both = magicFormula(c, 4000, 0.05, 0.05, 0.0);
  EXPECT_GT(pureX.Fx, 0);          // driving slip pushes forward
  EXPECT_LT(pureY.Fy, 0);          // sliding to the left (alpha > 0) is resisted to the right
  EXPECT_LT(both.Fx, pureX.Fx);
  EXPECT_LT(std::abs(both.Fy), std::abs(pureY.Fy));
  // Friction ellipse: the combined force never exceeds the peak friction by much.
  EXPECT_LT(std::hypot(both.Fx, both.Fy), 0.9 * 4000);
  EXPECT_EQ(magicFormula(c, 0.0, 0.1, 0.1).Fx, 0.0);  // no load, no force
}

namespace {
struct WheelOnRoad {
  Model m;
  const Tire* tire;
  WheelOnRoad(double height, const Vec3& v, const Vec3& omega, TireParameters tp = {}, double x = 0.0,
              const Vec3& axle = Vec3::UnitY()) {
    BodyProperties p;
    p.mass = 19.2;
    p.inertia = Vec3(0.517, 0.91, 0.517).asDiagonal();
    p.position = Vec3(x, 0, height);
    p.velocity = v;
    p.angularVelocity = omega;
    m.addBody("wheel", p).addMarker("hub", Vec3::Zero(), frameFromZX(axle, Vec3::UnitX()));
    tire = &m.add<Tire>("tire", MarkerRef{"wheel", "hub"}, tp);
    m.finalize();
  }
  Tire::Contact contact() {
    Workspace ws(m);
    updateKinematics(m, m.initialCoordinates(), m.initialVelocities(), ws);
    return tire->contact(KinematicsView(ws.kin, ws.modes));
  }
  Vec Q() {
    Workspace ws(m);
    updateKinematics(m, m.initialCoordinates(), m.initialVelocities(), ws);
    evaluateForces(m, 0, ws);
    return ws.Q;
  }
};
}  // namespace

TEST(TireElement, AtRestCarriesItsDeflectionAndNothingInPlane) {
  WheelOnRoad w(0.320, Vec3::Zero(), Vec3::Zero());
  const auto c = w.contact();
  ASSERT_TRUE(c.inContact);
  EXPECT_NEAR(c.Fz, 200e3 * (0.3414 - 0.320), 1e-9);
  EXPECT_NEAR(c.kappa, 0.0, 1e-15);
  EXPECT_NEAR(c.alpha, 0.0, 1e-15);
  EXPECT_NEAR(c.Fx, 0.0, 1e-9);  // shifts faded out at standstill
  EXPECT_NEAR(c.Fy, 0.0, 1e-9);
  const Vec Q = w.Q();
  EXPECT_NEAR(Q[2], c.Fz, 1e-9);
  // The load acts at the contact point below the centre: no moment about the centre.
  EXPECT_LT(Q.tail<3>().norm(), 1e-9);
}

TEST(TireElement, LeavesTheRoadAboveItsFreeRadius) {
  WheelOnRoad w(0.35, Vec3(5, 0, 0), Vec3(0, 10, 0));
  EXPECT_FALSE(w.contact().inContact);
  EXPECT_LT(w.Q().norm(), 1e-15);
}

TEST(TireElement, DrivingAndSideSlipGiveTheFormulaForces) {
  // Rolling at 20 m/s, spinning 5 % fast and drifting left at 0.5 m/s.
  const double rho = 0.320, v = 20.0;
  WheelOnRoad w(rho, Vec3(v, 0.5, 0), Vec3(0, 1.05 * v / rho, 0));
  const auto c = w.contact();
  ASSERT_TRUE(c.inContact);
  EXPECT_NEAR(c.kappa, 0.05, 1e-12);
  EXPECT_NEAR(c.alpha, std::atan(0.5 / v), 1e-12);
  const SlipForces f = magicFormula(pacejka2006_205_60R15(0.85), c.Fz, 0.05, std::atan(0.5 / v));
  EXPECT_NEAR(c.Fx, f.Fx, 1e-9);
  EXPECT_NEAR(c.Fy, f.Fy, 1e-9);
  EXPECT_GT(c.Fx, 1000);
  EXPECT_LT(c.Fy, -100);
  const Vec Q = w.Q();
  EXPECT_NEAR(Q[0], c.Fx, 1e-9);
  EXPECT_NEAR(Q[1], c.Fy, 1e-9);
}

TEST(TireElement, RightSideTireMirrorsTheLateralForce) {
  // Same slip seen from a left and a right tire: Fy_right(alpha) = -Fy_left(-alpha), so the
  // ply-steer and conicity offsets cancel across an axle rolling straight.
  const double rho = 0.320, v = 20.0;
  TireParameters right;
  right.mirrored = true;
  for (double vy : {0.0, 0.3, -0.7}) {
    WheelOnRoad l(rho, Vec3(v, -vy, 0), Vec3(0, v / rho, 0)), r(rho, Vec3(v, vy, 0), Vec3(0, v / rho, 0), right);
    const auto cl = l.contact(), cr = r.contact();
    EXPECT_NEAR(cr.Fy, -cl.Fy, 1e-9) << vy;
    EXPECT_NEAR(cr.Fx, cl.Fx, 1e-9) << vy;
    EXPECT_NEAR(cr.Mz, -cl.Mz, 1e-9) << vy;
    if (vy == 0.0) {
      EXPECT_GT(std::abs(cl.Fy), 10.0);  // the offsets are there
    }
  }
}

TEST(TireElement, RoadProfileRaisesTheContactByTheBumpHeight) {
  const double rho = 0.320, h = 0.04, L = 0.5;
  TireParameters bump;
  bump.roadProfile = std::make_shared<CosineBump>(1.0, L, h);
  // Before the bump the road is flat; on its crest (slope 0) the deflection grows by h.
  WheelOnRoad flat(rho, Vec3::Zero(), Vec3::Zero(), bump, 0.5), crest(rho, Vec3::Zero(), Vec3::Zero(), bump, 1.0 + L / 2);
  EXPECT_NEAR(flat.contact().deflection, 0.3414 - rho, 1e-12);
  EXPECT_NEAR(crest.contact().deflection, 0.3414 - rho + h, 1e-12);
  EXPECT_NEAR(crest.contact().point.z(), h, 1e-12);
  // On the rising flank the normal tilts back and the load pushes the wheel backwards.
  WheelOnRoad flank(rho, Vec3::Zero(), Vec3::Zero(), bump, 1.0 + L / 4);
  const auto c = flank.contact();
  const double slope = bump.roadProfile->derivative(1.0 + L / 4);
  EXPECT_NEAR(slope, h * M_PI / L, 1e-12);
  EXPECT_NEAR(c.normal.x(), -slope / std::hypot(1.0, slope), 1e-12);
  EXPECT_LT(flank.Q()[0], 0.0);
}

TEST(RoadProfile, CosineBumpIsSmoothAndHasTheGivenShape) {
  const CosineBump b(2.0, 0.4, -0.03);  // a pothole
  EXPECT_EQ(b.value(1.9), 0.0);
  EXPECT_EQ(b.value(2.5), 0.0);
  EXPECT_NEAR(b.value(2.2), -0.03, 1e-15);
  for (double x : {2.05, 2.13, 2.31}) {
    const double e = 1e-6;
    EXPECT_NEAR(b.derivative(x), (b.value(x + e) - b.value(x - e)) / (2 * e), 1e-7);
    EXPECT_NEAR(b.secondDerivative(x), (b.derivative(x + e) - b.derivative(x - e)) / (2 * e), 1e-5);
  }
}

TEST(MagicFormula, AligningMomentHasTheBooksTrailAndArm) {
  const auto c = pacejka2006_205_60R15(0.85);
  // Without the zero-slip shifts the residual torque vanishes and, at small slip angles, the
  // pneumatic trail -Mz/Fy is Dt = Fz (R0/Fz0)(QDZ1 + QDZ2 dfz): 31.3 mm at 4000 N.
  for (auto [Fz, t] : {std::pair{4000.0, 0.0313}, std::pair{3000.0, 3000 * 0.313 / 4000 * (0.100 + 0.001 * 0.25)}}) {
    const SlipForces f = magicFormula(c, Fz, 0.0, 1e-4, 0.0);
    EXPECT_NEAR(-f.Mz / f.Fy, t, 1e-6 * t) << Fz;
  }
  // Restoring for small slip angles (ISO: alpha > 0 gives Fy < 0 and Mz > 0), peaking well
  // before the lateral force does, and changing sign at large slip (the trail goes negative).
  double mzPeak = 0, aMz = 0, fyPeak = 0, aFy = 0;
  for (double a = 0.001; a < 0.3; a += 0.001) {
    const SlipForces f = magicFormula(c, 4000, 0.0, a);
    if (f.Mz > mzPeak) { mzPeak = f.Mz; aMz = a; }
    if (-f.Fy > fyPeak) { fyPeak = -f.Fy; aFy = a; }
  }
  EXPECT_GT(mzPeak, 20.0);
  EXPECT_LT(aMz, 0.5 * aFy);
  EXPECT_LT(magicFormula(c, 4000, 0.0, 0.3).Mz, 0.0);
  // Combined slip at alpha = 0 (no shifts): only the arm s = R0 (SSZ1 + SSZ2 Fy / Fz0) of Fx.
  const SlipForces d = magicFormula(c, 4000, 0.05, 0.0, 0.0);
  EXPECT_NEAR(d.Mz, 0.313 * (0.043 + 0.001 * d.Fy / 4000) * d.Fx, 1e-9 * std::abs(d.Mz));
}

namespace {
std::string writeTemp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}
}  // namespace

TEST(TirFile, TheShippedFileIsTheBooksDataSet) {
  const TirData d = readTirFile(std::string(ODYN_SOURCE_DIR) + "/models/tires/pacejka2006_205_60R15.tir");
  MagicFormulaCoefficients book = pacejka2006_205_60R15(0.85);
  MagicFormulaCoefficients file = d.mf;
  file.LMUX = 0.85 / 1.210;  // the file is unscaled; the model scales it to mu 0.85
  file.LMUY = 0.85 / 0.990;
  for (double Fz : {2000.0, 4000.0, 6000.0})
    for (double k : {-0.2, -0.03, 0.0, 0.05, 0.3})
      for (double a : {-0.2, -0.02, 0.0, 0.01, 0.1}) {
        const SlipForces x = magicFormula(book, Fz, k, a), y = magicFormula(file, Fz, k, a);
        EXPECT_EQ(x.Fx, y.Fx);
        EXPECT_EQ(x.Fy, y.Fy);
        EXPECT_EQ(x.Mz, y.Mz);
      }
  EXPECT_EQ(d.verticalStiffness.value_or(0), 200e3);
  EXPECT_EQ(d.verticalDamping.value_or(0), 300);
  EXPECT_EQ(d.unloadedRadius.value_or(0), 0.313);
  EXPECT_NEAR(d.mf.QSY1, 0.01144053, 1e-15);
}

TEST(TirFile, RejectsWhatOdynsFormulaDoesNotModelWithFileAndLine) {
  const std::string base = "[DIMENSION]\nUNLOADED_RADIUS = 0.3\n[VERTICAL]\nFNOMIN = 4000\n"
                           "[LONGITUDINAL_COEFFICIENTS]\nPCX1 = 1.6\nPDX1 = 1.2\nPKX1 = 20\n"
                           "[LATERAL_COEFFICIENTS]\nPCY1 = 1.2\nPDY1 = -1\nPKY1 = -15\n";
  EXPECT_NO_THROW(readTirFile(writeTemp("ok.tir", base + "PDY3 = -11 $ camber only: ignored\n")));
  auto message = [&](const std::string& name, const std::string& extra) {
    try {
      readTirFile(writeTemp(name, base + extra));
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("turn.tir", "PHY1 = 0\n[TURNSLIP_COEFFICIENTS]\nPDXP1 = 0.4\n[ALIGNING_COEFFICIENTS]\nQDZ10 = 0\nQBZ8 = 1.5\n")
                .find("turn.tir:18:1: coefficient QBZ8 = 1.5 is not supported"),
            std::string::npos);
  EXPECT_NE(message("scale.tir", "[SCALING_COEFFICIENTS]\nLKX = 0.8\nLMX = 0.8\nLMUV = 0.8\n").find("scale.tir:16:1: scaling factor LMUV"),
            std::string::npos);
  EXPECT_NE(message("unit.tir", "[UNITS]\nLENGTH = 'furlong'\n").find("unit.tir:14:10: unknown LENGTH unit 'furlong'"),
            std::string::npos);
  EXPECT_NE(message("deg.tir", "[UNITS]\nANGLE = 'Degrees'\n").find("deg.tir:14:9: ANGLE = 'degrees' is not supported"),
            std::string::npos);
  EXPECT_NE(message("num.tir", "PEY1 = abc\n").find("num.tir:13:8: PEY1: expected a number"), std::string::npos);
  EXPECT_NE(message("twice.tir", "PCY1 = 1.3\n").find("twice.tir:13:1: PCY1 is given twice"), std::string::npos);
  EXPECT_NE(message("fittyp.tir", "[MODEL]\nFITTYP = 7\n").find("fittyp.tir:14:1: FITTYP = 7 is not a Magic Formula odyn knows"),
            std::string::npos);
  EXPECT_TRUE(readTirFile(writeTemp("mf61.tir", "[MODEL]\nFITTYP = 61\n" + base)).mf.mf61);
  EXPECT_FALSE(readTirFile(writeTemp("mf52.tir", "[MODEL]\nFITTYP = 6\n" + base)).mf.mf61);
  EXPECT_NE(message("junk.tir", "  PEY1 = 1.2abc\n").find("junk.tir:13:10: PEY1: expected a number"), std::string::npos);
  // Required entries, the contour table and the tire side.
  try {
    readTirFile(writeTemp("nofz.tir", "[DIMENSION]\nUNLOADED_RADIUS = 0.3\n[LONGITUDINAL_COEFFICIENTS]\nPCX1 = 1\n"));
    ADD_FAILURE() << "no FNOMIN accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("FNOMIN must be given"), std::string::npos) << e.what();
  }
  const TirData right = readTirFile(writeTemp("right.tir", "[MODEL]\nTYRESIDE = 'Right'\n" + base +
                                                               "[SHAPE]\n{radial width}\n 1.0 0.0\n 1.0 0.4\n"));
  EXPECT_TRUE(right.rightSide);
  EXPECT_FALSE(readTirFile(writeTemp("left.tir", base)).rightSide);
}

// A left tire of a part included with mirror_y has its hub axis pointing right, and the
// reader makes it a right tire with spin_axis right. It must load the wheel exactly as a right
// tire on a hub pointing left, aligning moment included.
TEST(TireElement, MirroredHubIsTheOtherSidesTire) {
  const double rho = 0.320, v = 20.0;
  TireParameters right, mirroredLeft;
  right.mirrored = true;
  mirroredLeft.mirrored = true;
  mirroredLeft.spinAxisRight = true;
  const Vec3 spin(0, v / rho, 0), slide(v, 0.6, 0);
  WheelOnRoad a(rho, slide, spin, right), b(rho, slide, spin, mirroredLeft, 0.0, -Vec3::UnitY());
  const auto ca = a.contact();
  ASSERT_TRUE(ca.inContact);
  EXPECT_GT(std::abs(ca.Mz), 10.0);
  const Vec Qa = a.Q(), Qb = b.Q();
  // Both wheel bodies are unrotated (only the hub markers differ), so Q compares directly.
  EXPECT_LT((Qa - Qb).norm(), 1e-9 * Qa.norm()) << Qa.transpose() << "\n" << Qb.transpose();
}

// [UNITS]: the shipped file rewritten in millimetres and kilonewtons reads to the same SI
// data (to rounding of the unit factors) and so gives the same forces.
TEST(TirFile, UnitsSectionConvertsTheDimensionalEntriesToSi) {
  const std::string shipped = std::string(ODYN_SOURCE_DIR) + "/models/tires/pacejka2006_205_60R15.tir";
  std::ifstream in(shipped);
  std::stringstream text;
  text << in.rdbuf();
  std::string mm = text.str();
  auto replace = [&](const std::string& from, const std::string& to) {
    const auto at = mm.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    mm.replace(at, from.size(), to);
  };
  replace("LENGTH                   ='meter'", "LENGTH = 'mm'");
  replace("FORCE                    ='newton'", "FORCE = 'KN'");
  replace("TIME                     ='second'", "TIME = 'millisecond'");
  replace("UNLOADED_RADIUS          =0.313", "UNLOADED_RADIUS = 313");
  replace("WIDTH                    =0.205", "WIDTH = 205");
  replace("FNOMIN                   =4000", "FNOMIN = 4");
  replace("VERTICAL_STIFFNESS       =200000", "VERTICAL_STIFFNESS = 0.2");   // kN/mm
  replace("VERTICAL_DAMPING         =300", "VERTICAL_DAMPING = 0.3");        // kN ms/mm
  const TirData si = readTirFile(shipped), converted = readTirFile(writeTemp("in_mm.tir", mm));
  auto same = [](double a, double b) { return std::abs(a - b) <= 1e-14 * std::abs(a); };
  EXPECT_TRUE(same(si.mf.FNOMIN, converted.mf.FNOMIN)) << converted.mf.FNOMIN;
  EXPECT_TRUE(same(si.mf.UNLOADED_RADIUS, converted.mf.UNLOADED_RADIUS)) << converted.mf.UNLOADED_RADIUS;
  EXPECT_TRUE(same(*si.unloadedRadius, *converted.unloadedRadius));
  EXPECT_TRUE(same(*si.width, *converted.width)) << *converted.width;
  EXPECT_TRUE(same(*si.verticalStiffness, *converted.verticalStiffness)) << *converted.verticalStiffness;
  EXPECT_TRUE(same(*si.verticalDamping, *converted.verticalDamping)) << *converted.verticalDamping;
  for (double Fz : {1500.0, 4000.0, 7000.0})
    for (double k : {-0.2, 0.0, 0.05})
      for (double a : {-0.1, 0.0, 0.03}) {
        const SlipForces x = magicFormula(si.mf, Fz, k, a), y = magicFormula(converted.mf, Fz, k, a);
        EXPECT_NEAR(x.Fx, y.Fx, 1e-10 * Fz);
        EXPECT_NEAR(x.Fy, y.Fy, 1e-10 * Fz);
        EXPECT_NEAR(x.Mz, y.Mz, 1e-10 * Fz);
      }
}

// The scaling factors act as the book's lambdas: LKX and LKY scale the slip stiffnesses,
// LMUX and LMUY the peaks, LFZO the nominal load of the load dependence, LCX the shape (its
// peak stays at D), LHX the horizontal shift.
TEST(MagicFormula, ScalingFactorsScaleTheirQuantities) {
  const MagicFormulaCoefficients base = pacejka2006_205_60R15(1.0);
  const double Fz = 5200;
  auto scaled = [&](double MagicFormulaCoefficients::*lambda, double value) {
    MagicFormulaCoefficients c = base;
    c.*lambda = value;
    return c;
  };
  EXPECT_NEAR(longitudinalSlipStiffness(scaled(&MagicFormulaCoefficients::LKX, 0.7), Fz), 0.7 * longitudinalSlipStiffness(base, Fz), 1e-9);
  EXPECT_NEAR(corneringStiffness(scaled(&MagicFormulaCoefficients::LKY, 1.3), Fz), 1.3 * corneringStiffness(base, Fz), 1e-9);
  // LFZO: the scaled tire at FNOMIN * LFZO is the base tire at FNOMIN, up to the Fz factor.
  const MagicFormulaCoefficients big = scaled(&MagicFormulaCoefficients::LFZO, 1.25);
  EXPECT_NEAR(corneringStiffness(big, 1.25 * 4000), 1.25 * corneringStiffness(base, 4000), 1e-8);
  EXPECT_NEAR(longitudinalSlipStiffness(big, 1.25 * 4000), 1.25 * longitudinalSlipStiffness(base, 4000), 1e-8);
  // The pure-slip peaks over a fine slip sweep (offsets off, so the peak is D exactly).
  auto peakFx = [&](const MagicFormulaCoefficients& c) {
    double m = 0;
    for (int i = 1; i <= 20000; ++i) m = std::max(m, magicFormula(c, Fz, 1.0 * i / 20000, 0.0, 0.0).Fx);
    return m;
  };
  const double d0 = peakFx(base);
  EXPECT_NEAR(peakFx(scaled(&MagicFormulaCoefficients::LMUX, 0.6 * base.LMUX)), 0.6 * d0, 1e-6 * d0);
  EXPECT_NEAR(peakFx(scaled(&MagicFormulaCoefficients::LCX, 0.9)), d0, 1e-6 * d0);
  // LHX scales the horizontal shift: Fx at kappa = -SHx is SVx (0 for this data set).
  const MagicFormulaCoefficients shifted = scaled(&MagicFormulaCoefficients::LHX, 3.0);
  const double dfz = (Fz - 4000.0) / 4000.0, SHx = 3.0 * (base.PHX1 + base.PHX2 * dfz);
  EXPECT_NEAR(magicFormula(shifted, Fz, -SHx, 0.0).Fx, 0.0, 1e-9);
  EXPECT_GT(std::abs(magicFormula(base, Fz, -SHx, 0.0).Fx), 1.0);
}

// An MF 6.1 file at an inflation pressure other than nominal: the pressure terms act (its
// forces against the independent Python are in magic_formula_matches_independent_python), the
// vertical stiffness is c_z0 (1 + PFZ1 dpi), and the tire element's inflation_pressure
// overrides INFLPRES: at NOMPRES the pressure terms vanish.
TEST(TirFile, InflationPressureOfAnMf61File) {
  const std::string tir = std::string(ODYN_SOURCE_DIR) + "/tests/data/tires/supplier_mf61.tir";
  const TirData d = readTirFile(tir);
  EXPECT_EQ(d.mf.NOMPRES, 220000);
  EXPECT_EQ(d.mf.INFLPRES, 250000);
  EXPECT_EQ(d.mf.PKY4, 2.05);
  EXPECT_NEAR(relativePressure(d.mf), 30000.0 / 220000.0, 1e-15);
  EXPECT_EQ(d.verticalStiffnessPressureFactor, 0.7098);
  MagicFormulaCoefficients nominal = d.mf;
  nominal.INFLPRES = nominal.NOMPRES;
  EXPECT_GT(std::abs(magicFormula(d.mf, 4000, 0.05, 0.03).Fy - magicFormula(nominal, 4000, 0.05, 0.03).Fy), 10.0);
  auto tireOf = [&](const std::string& extra) {
    const std::string model = test::writeTestModel("tire", "pressure",
        "bodies:\n  - {name: wheel, mass: 19.2, inertia: [0.517, 0.91, 0.517], position: [0, 0, 0.3],\n"
        "     markers: [{name: hub, point: [0, 0, 0], z_axis: [0, 1, 0], x_axis: [1, 0, 0]}]}\n"
        "forces: [{name: tire, type: tire, hub: wheel.hub, tir: " + tir + extra + "}]\n");
    LoadedModel lm = loadModelFile(model);
    const auto* t = dynamic_cast<const Tire*>(lm.model->forces().front().get());
    EXPECT_NE(t, nullptr);
    return t ? t->parameters() : TireParameters{};
  };
  const TireParameters atFile = tireOf(""), atNominal = tireOf(", inflation_pressure: 220000");
  EXPECT_NEAR(atFile.verticalStiffness, 200000 * (1 + 0.7098 * 30000.0 / 220000.0), 1e-9);
  EXPECT_EQ(atNominal.verticalStiffness, 200000);
  EXPECT_EQ(atNominal.mf.INFLPRES, 220000);
  for (double a : {-0.1, 0.02, 0.2}) EXPECT_EQ(magicFormula(atNominal.mf, 4000, 0.05, a).Fy, magicFormula(nominal, 4000, 0.05, a).Fy);
}

// Camber from the wheel's pose: a wheel whose axle is tilted by gamma about the forward axis
// (ISO inclination, the top leaning to the right for gamma > 0) reads that inclination and
// gets the formula's forces and moments at it; the camber thrust pushes towards the lean; the
// element applies the overturning moment about the contact x axis and the rolling resistance
// moment about the axle; a right tire with the mirrored pose gets the mirrored loads.
TEST(TireElement, CamberComesFromTheWheelPoseAndTheMomentsAct) {
  TireParameters tp;
  tp.mf = readTirFile(std::string(ODYN_SOURCE_DIR) + "/tests/data/tires/supplier_mf61.tir").mf;
  const double rho = 0.320, v = 20.0, vy = 0.4;
  double thrustAtZero = 0;
  for (double gamma : {0.0, -0.05, 0.03, 0.08}) {
    const Vec3 axle(0, std::cos(gamma), std::sin(gamma));
    // The centre's height that puts the road at rho along the wheel plane: rho cos(gamma).
    WheelOnRoad w(rho * std::cos(gamma), Vec3(v, vy, 0), Vec3(v / rho * axle), tp, 0.0, axle);
    const auto c = w.contact();
    ASSERT_TRUE(c.inContact);
    EXPECT_NEAR(c.gamma, gamma, 1e-12);
    EXPECT_NEAR(c.rho, rho, 1e-12);
    const SlipForces f = magicFormula(tp.mf, c.Fz, c.kappa, c.alpha, 1.0, 1.0, gamma);
    EXPECT_NEAR(c.Fx, f.Fx, 1e-9 * std::abs(f.Fx) + 1e-9);
    EXPECT_NEAR(c.Fy, f.Fy, 1e-9 * std::abs(f.Fy));
    EXPECT_NEAR(c.Mz, f.Mz, 1e-9 * std::abs(f.Mz));
    const Vec3 xc = axle.cross(Vec3::UnitZ()).normalized();
    EXPECT_NEAR(c.Mx, overturningMoment(tp.mf, c.Fz, f.Fy, gamma), 1e-12 * c.Fz);
    EXPECT_NEAR(c.My, rollingResistanceMoment(tp.mf, c.Fz, f.Fx, gamma, Vec3(v, vy, 0).dot(xc)), 1e-12 * c.Fz);
    EXPECT_LT(c.My, 0.0);
    if (gamma == 0.0) thrustAtZero = c.Fy;
    if (gamma > 0) {
      EXPECT_LT(c.Fy, thrustAtZero - 50 * gamma / 0.03);  // towards the lean, the right
    }
    if (gamma < 0) {
      EXPECT_GT(c.Fy, thrustAtZero + 50);
    }
    // The wheel body is unrotated (only its hub marker is tilted): Q's rotational part is
    // the moment about the centre in global axes.
    const Vec Q = w.Q();
    const Vec3 n = Vec3::UnitZ(), yc = n.cross(xc), C(0, 0, rho * std::cos(gamma));
    const Vec3 F = c.Fx * xc + c.Fy * yc + c.Fz * n;
    const double spin = v / rho;
    // Q carries the gyroscopic moment -omega x J omega as well.
    const Vec3 omega = spin * axle, Jomega = Vec3(0.517, 0.91, 0.517).cwiseProduct(omega);
    const Vec3 M = (c.point - C).cross(F) + c.Mz * n + c.Mx * xc + c.My * std::tanh(spin / 0.5) * axle -
                   omega.cross(Jomega);
    EXPECT_LT((Q.head<3>() - F).norm(), 1e-9 * F.norm());
    EXPECT_LT((Q.tail<3>() - M).norm(), 1e-9 * F.norm()) << Q.tail<3>().transpose() << " vs " << M.transpose();
    // The right tire in the mirrored pose and motion: the mirrored loads.
    TireParameters right = tp;
    right.mirrored = true;
    const Vec3 axleR(0, std::cos(gamma), -std::sin(gamma));
    WheelOnRoad r(rho * std::cos(gamma), Vec3(v, -vy, 0), Vec3(v / rho * axleR), right, 0.0, axleR);
    const auto cr = r.contact();
    EXPECT_NEAR(cr.gamma, -gamma, 1e-12);
    EXPECT_NEAR(cr.Fx, c.Fx, 1e-9 * std::abs(c.Fx) + 1e-9);
    EXPECT_NEAR(cr.Fy, -c.Fy, 1e-9 * std::abs(c.Fy));
    EXPECT_NEAR(cr.Mz, -c.Mz, 1e-9 * std::abs(c.Mz));
    EXPECT_NEAR(cr.Mx, -c.Mx, 1e-9 * std::abs(c.Mx) + 1e-12);
    EXPECT_NEAR(cr.My, c.My, 1e-9 * std::abs(c.My));
  }
}
