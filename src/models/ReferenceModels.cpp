#include "odyn/models/ReferenceModels.h"

#include <cmath>
#include <numbers>
#include <string>

#include "odyn/math/Rotation.h"
#include "odyn/multibody/constraints/Drivers.h"
#include "odyn/multibody/constraints/Joints.h"
#include "odyn/multibody/forces/Gravity.h"
#include "odyn/multibody/forces/PointLoads.h"
#include "odyn/multibody/forces/SpringDamper.h"

namespace odyn::models {

namespace {
Quat aboutZ(double angle) { return quatFromAxisAngle(Vec3::UnitZ(), angle); }
BodyProperties planarBody(double mass, double izz, const Vec3& r, double angle) {
  BodyProperties p;
  p.mass = mass;
  p.inertia = Vec3(izz, izz, izz).asDiagonal();  // out-of-plane moments do not matter
  p.position = r;
  p.orientation = aboutZ(angle);
  return p;
}
}  // namespace

std::unique_ptr<Model> drivenSliderCrank(const SliderCrankData& d) {
  auto model = std::make_unique<Model>();
  Model& m = *model;
  const double th = d.theta0;
  const Vec3 tip(d.crank * std::cos(th), d.crank * std::sin(th), 0);
  const double x = d.crank * std::cos(th) + std::sqrt(d.rod * d.rod - std::pow(d.crank * std::sin(th), 2));
  const double psi = std::atan2(-tip.y(), x - tip.x());
  Body& crank = m.addBody("crank", planarBody(1.0, 0.01, tip / 2, th));
  Body& rod = m.addBody("rod", planarBody(2.0, 0.2, (tip + Vec3(x, 0, 0)) / 2, psi));
  BodyProperties ps = planarBody(0.5, 0.01, Vec3(x, 0, 0), 0.0);
  Body& slider = m.addBody("slider", ps);
  m.ground().addMarker("O", Vec3::Zero());
  m.ground().addMarker("rail", Vec3::Zero(), frameFromZX(Vec3::UnitX(), Vec3::UnitY()));
  crank.addMarker("O", Vec3(-d.crank / 2, 0, 0));
  crank.addMarker("tip", Vec3(d.crank / 2, 0, 0));
  rod.addMarker("A", Vec3(-d.rod / 2, 0, 0));
  rod.addMarker("B", Vec3(d.rod / 2, 0, 0));
  slider.addMarker("pin", Vec3::Zero());
  slider.addMarker("rail", Vec3::Zero(), frameFromZX(Vec3::UnitX(), Vec3::UnitY()));
  m.add<RevoluteJoint>("crank_pivot", MarkerRef{"ground", "O"}, MarkerRef{"crank", "O"});
  m.add<RotationDriver>("crank_drive", MarkerRef{"ground", "O"}, MarkerRef{"crank", "O"},
                        linear(d.theta0, d.omega));
  m.add<RevoluteJoint>("crank_rod", MarkerRef{"crank", "tip"}, MarkerRef{"rod", "A"});
  m.add<RevoluteJoint>("rod_slider", MarkerRef{"rod", "B"}, MarkerRef{"slider", "pin"});
  m.add<TranslationalJoint>("slider_rail", MarkerRef{"ground", "rail"}, MarkerRef{"slider", "rail"});
  m.add<Gravity>("gravity", Vec3(0, -9.81, 0));
  m.finalize();
  return model;
}

std::array<double, 7> andrewsInitialAngles() {
  return {-0.0617138900142764496358948458001, 0.0, 0.455279819163070380255912382449,
          0.222668390165885884674473185609,   0.487364979543842550225598953530,
          -0.222668390165885884674473185609,  1.23054744454982119249735015568};
}

std::unique_ptr<Model> andrewsMechanism() {
  // Parameters of the test set (Ex_andrews.f), SI units.
  const double m1 = .04325, m2 = .00365, m3 = .02373, m4 = .00706, m5 = .07050, m6 = .00706,
               m7 = .05498;
  const double i1 = 2.194e-6, i2 = 4.410e-7, i3 = 5.255e-6, i4 = 5.667e-7, i5 = 1.169e-5,
               i6 = 5.667e-7, i7 = 1.912e-5;
  const double xa = -.06934, ya = -.00227, xb = -.03635, yb = .03273, xc = .014, yc = .072;
  const double d = .028, da = .0115, e = .02, ea = .01421, rr = .007, ra = .00092;
  const double ss = .035, sa = .01874, sb = .01043, sc = .018, sd = .02, ta = .02308,
               tb = .00916, u = .04, ua = .01228, ub = .00449, zf = .02, zt = .04, fa = .01421;
  const double c0 = 4530, l0 = .07785, mom = .033;

  const auto q = andrewsInitialAngles();
  const double beta = q[0], Theta = q[1], gam = q[2], Phi = q[3], delta = q[4], Omega = q[5],
               eps = q[6];
  // Absolute body angles.
  const double p1 = beta, p2 = beta + Theta, p3 = gam, p4 = Phi + delta, p5 = delta,
               p6 = Omega + eps, p7 = eps;
  auto ev = [](double a) { return Vec3(std::cos(a), std::sin(a), 0); };
  auto nv = [](double a) { return Vec3(std::sin(a), -std::cos(a), 0); };
  const Vec3 A(xa, ya, 0), B(xb, yb, 0), C(xc, yc, 0);
  const Vec3 F = rr * ev(p1), G = A + zt * ev(p5), H = A + u * nv(p7);

  auto model = std::make_unique<Model>();
  Model& m = *model;
  m.addBody("b1", planarBody(m1, i1, ra * ev(p1), p1));
  m.addBody("b2", planarBody(m2, i2, F - da * ev(p2), p2));
  m.addBody("b3", planarBody(m3, i3, B + sa * ev(p3) + sb * nv(p3), p3));
  m.addBody("b4", planarBody(m4, i4, G + (e - ea) * nv(p4), p4));
  m.addBody("b5", planarBody(m5, i5, A + ta * ev(p5) + tb * nv(p5), p5));
  m.addBody("b6", planarBody(m6, i6, H + (zf - fa) * ev(p6), p6));
  m.addBody("b7", planarBody(m7, i7, A + ua * ev(p7) + ub * nv(p7), p7));
  auto body = [&](const char* n) -> Body& { return *m.findBody(n); };
  // Body-frame points (origin at the CoM, x along e(angle), n = -y).
  body("b1").addMarker("O", Vec3(-ra, 0, 0));
  body("b1").addMarker("F", Vec3(rr - ra, 0, 0));
  body("b2").addMarker("F", Vec3(da, 0, 0));
  body("b2").addMarker("E", Vec3(da - d, 0, 0));
  body("b3").addMarker("B", Vec3(-sa, sb, 0));
  body("b3").addMarker("E", Vec3(-sa, sb - ss, 0));
  body("b3").addMarker("D", Vec3(sd - sa, sb - sc, 0));
  body("b4").addMarker("G", Vec3(0, e - ea, 0));
  body("b4").addMarker("E", Vec3(0, -ea, 0));
  body("b5").addMarker("A", Vec3(-ta, tb, 0));
  body("b5").addMarker("G", Vec3(zt - ta, tb, 0));
  body("b6").addMarker("H", Vec3(fa - zf, 0, 0));
  body("b6").addMarker("E", Vec3(fa, 0, 0));
  body("b7").addMarker("A", Vec3(-ua, ub, 0));
  body("b7").addMarker("H", Vec3(-ua, ub - u, 0));
  m.ground().addMarker("O", Vec3::Zero());
  m.ground().addMarker("A", A);
  m.ground().addMarker("B", B);
  m.ground().addMarker("C", C);
  auto rev = [&](const char* n, const char* bi, const char* mi, const char* bj, const char* mj) {
    m.add<RevoluteJoint>(n, MarkerRef{bi, mi}, MarkerRef{bj, mj});
  };
  rev("O1", "ground", "O", "b1", "O");
  rev("F12", "b1", "F", "b2", "F");
  rev("B3", "ground", "B", "b3", "B");
  rev("A5", "ground", "A", "b5", "A");
  rev("G45", "b5", "G", "b4", "G");
  rev("A7", "ground", "A", "b7", "A");
  rev("H67", "b7", "H", "b6", "H");
  // Phi = E(b2) - E(other) = the test set's g, so lambda matches its sign convention.
  rev("E23", "b3", "E", "b2", "E");
  rev("E24", "b4", "E", "b2", "E");
  rev("E26", "b6", "E", "b2", "E");
  SpringDamperParameters sp;
  sp.stiffness = c0;
  sp.freeLength = l0;
  m.add<SpringDamper>("spring", MarkerRef{"ground", "C"}, MarkerRef{"b3", "D"}, sp);
  m.add<PointTorque>("drive", MarkerRef{"b1", "O"}, Vec3::UnitZ(), constant(mom));
  m.finalize();
  return model;
}

std::unique_ptr<Model> revolutePendulum() {
  auto model = std::make_unique<Model>();
  Model& m = *model;
  BodyProperties p;
  p.mass = 1.0;
  p.inertia = Vec3(0.04, 0.1, 0.1).asDiagonal();
  p.position = Vec3(2, 0, 0);
  Body& pend = m.addBody("pendulum", p);
  const Mat3 axisY = frameFromZX(Vec3::UnitY(), Vec3::UnitZ());
  pend.addMarker("pivot", Vec3(-2, 0, 0), axisY);
  m.ground().addMarker("pivot", Vec3::Zero(), axisY);
  m.add<RevoluteJoint>("rev", MarkerRef{"pendulum", "pivot"}, MarkerRef{"ground", "pivot"});
  m.add<Gravity>("gravity", Vec3(0, 0, -9.80665));
  m.finalize();
  return model;
}

std::unique_ptr<Model> parallelFourBar() {
  auto model = std::make_unique<Model>();
  Model& m = *model;
  const Vec3 A(0, 0, 0), B(0.5, 1.0, 0), C(3.0, 2.0, 0), D(4.0, 0, 0);
  auto link = [&](const char* name, const Vec3& P, const Vec3& Q, double mass) -> Body& {
    BodyProperties p;
    p.mass = mass;
    const double L = (Q - P).norm();
    p.inertia = Vec3(0.01 * mass, mass * L * L / 12, mass * L * L / 12).asDiagonal();
    p.position = (P + Q) / 2;
    p.orientation = quatFromAxisAngle(Vec3::UnitZ(), std::atan2(Q.y() - P.y(), Q.x() - P.x()));
    Body& b = m.addBody(name, p);
    b.addMarkerGlobal("p", P);
    b.addMarkerGlobal("q", Q);
    return b;
  };
  link("crank", A, B, 1.0);
  link("coupler", B, C, 2.0);
  link("rocker", D, C, 1.5);
  m.ground().addMarker("A", A);
  m.ground().addMarker("D", D);
  m.add<RevoluteJoint>("rA", MarkerRef{"ground", "A"}, MarkerRef{"crank", "p"});
  m.add<RevoluteJoint>("rB", MarkerRef{"crank", "q"}, MarkerRef{"coupler", "p"});
  m.add<RevoluteJoint>("rC", MarkerRef{"coupler", "q"}, MarkerRef{"rocker", "q"});
  m.add<RevoluteJoint>("rD", MarkerRef{"ground", "D"}, MarkerRef{"rocker", "p"});
  m.add<Gravity>("gravity", Vec3(0, -9.81, 0));
  m.finalize();
  return model;
}

std::unique_ptr<Model> parallelCrankChain(int n, double omega0) {
  auto model = std::make_unique<Model>();
  Model& m = *model;
  // A unit slender rod of 1 kg along its body x axis.
  auto rod = [&](const std::string& name, const Vec3& P, double angle, const Vec3& vCoM, double omegaZ) -> Body& {
    BodyProperties p;
    p.mass = 1.0;
    p.inertia = Vec3(1e-3, 1.0 / 12, 1.0 / 12).asDiagonal();
    const Vec3 axis(std::cos(angle), std::sin(angle), 0);
    p.position = P + 0.5 * axis;
    p.orientation = aboutZ(angle);
    p.velocity = vCoM;
    p.angularVelocity = Vec3(0, 0, omegaZ);  // body z is global z
    Body& b = m.addBody(name, p);
    b.addMarkerGlobal("p", P);
    b.addMarkerGlobal("q", P + axis);
    return b;
  };
  const double half = std::numbers::pi / 2;
  // Crank tip velocity omega0 z x (0, 1, 0) = (-omega0, 0, 0); the couplers translate with it.
  const Vec3 tip(-omega0, 0, 0);
  // Names by append: GCC 12 warns falsely (-Wrestrict) on "literal" + std::to_string(i).
  auto named = [](std::string prefix, int i) { return prefix.append(std::to_string(i)); };
  for (int i = 0; i <= n; ++i) {
    const std::string crank = named("crank", i), pin = named("O", i);
    rod(crank, Vec3(i, 0, 0), half, 0.5 * tip, omega0);
    m.ground().addMarker(pin, Vec3(i, 0, 0));
    m.add<RevoluteJoint>(named("rO", i), MarkerRef{"ground", pin}, MarkerRef{crank, "p"});
  }
  for (int i = 1; i <= n; ++i) {
    const std::string coupler = named("coupler", i);
    rod(coupler, Vec3(i - 1, 1, 0), 0.0, tip, 0.0);
    m.add<RevoluteJoint>(named("rA", i), MarkerRef{named("crank", i - 1), "q"}, MarkerRef{coupler, "p"});
    m.add<RevoluteJoint>(named("rB", i), MarkerRef{coupler, "q"}, MarkerRef{named("crank", i), "q"});
  }
  m.add<Gravity>("gravity", Vec3(0, -9.81, 0));
  m.finalize();
  return model;
}

std::unique_ptr<Model> bennettLinkage(double theta1, double a, double alpha, double beta) {
  auto model = std::make_unique<Model>();
  Model& m = *model;
  const double b = a * std::sin(beta) / std::sin(alpha);
  const double K = std::sin((beta + alpha) / 2) / std::sin((beta - alpha) / 2);
  const double theta2 = 2 * std::atan(K / std::tan(theta1 / 2));
  const double theta[4] = {theta1, theta2, -theta1, -theta2}, len[4] = {a, b, a, b}, twist[4] = {alpha, beta, alpha, beta};
  // Joint frames F_i (z: joint i's axis) and link frames B_i = F_i Rz(theta_i) (x: along
  // link i to joint i + 1); F_{i+1} = B_i Tx(len_i) Rx(twist_i).
  Mat3 F[5], B[4];
  Vec3 p[5];
  F[0] = Mat3::Identity();
  p[0] = Vec3::Zero();
  for (int i = 0; i < 4; ++i) {
    B[i] = F[i] * rotationMatrix(quatFromAxisAngle(Vec3::UnitZ(), theta[i]));
    p[i + 1] = p[i] + len[i] * B[i].col(0);
    F[i + 1] = B[i] * rotationMatrix(quatFromAxisAngle(Vec3::UnitX(), twist[i]));
  }
  auto named = [](std::string prefix, int i) { return prefix.append(std::to_string(i)); };
  for (int i = 0; i < 3; ++i) {  // links 1..3 move; link 4 is the ground
    BodyProperties bp;
    bp.mass = 1.0;
    bp.inertia = Vec3(1e-3, len[i] * len[i] / 12, len[i] * len[i] / 12).asDiagonal();
    bp.position = 0.5 * (p[i] + p[i + 1]);
    bp.orientation = quatFromMatrix(B[i]);
    Body& body = m.addBody(named("link", i + 1), bp);
    body.addMarkerGlobal("a", p[i], F[i]);
    body.addMarkerGlobal("b", p[i + 1], F[i + 1]);
  }
  m.ground().addMarker("j1", p[0], F[0]);
  m.ground().addMarker("j4", p[3], F[3]);
  m.add<RevoluteJoint>("r1", MarkerRef{"ground", "j1"}, MarkerRef{"link1", "a"});
  m.add<RevoluteJoint>("r2", MarkerRef{"link1", "b"}, MarkerRef{"link2", "a"});
  m.add<RevoluteJoint>("r3", MarkerRef{"link2", "b"}, MarkerRef{"link3", "a"});
  m.add<RevoluteJoint>("r4", MarkerRef{"link3", "b"}, MarkerRef{"ground", "j4"});
  m.add<Gravity>("gravity", Vec3(0, 0, -9.81));
  m.finalize();
  return model;
}

std::unique_ptr<Model> haugSliderCrank() {
  auto model = std::make_unique<Model>();
  Model& m = *model;
  const double a = 0.5, q0 = std::numbers::pi / 2, p0 = std::asin(-a), x0 = std::cos(p0);
  BodyProperties crank;
  crank.mass = 1.0;
  crank.inertia = Vec3(1.0, 1.0, 1.0).asDiagonal();  // J1 = 1 about z; x, y carry no load
  crank.orientation = aboutZ(q0);
  BodyProperties rod;
  rod.mass = 1.0;
  rod.inertia = Vec3(2.0, 2.0, 2.0).asDiagonal();  // J2 = 2 about z
  rod.position = Vec3(x0, 0, 0);
  rod.orientation = aboutZ(p0);
  Body& c = m.addBody("crank", crank);
  Body& r = m.addBody("rod", rod);
  c.addMarker("pivot", Vec3::Zero());
  c.addMarker("tip", Vec3(a, 0, 0));
  c.addMarker("mid", Vec3(a / 2, 0, 0));
  r.addMarker("tip", Vec3(-1, 0, 0));
  r.addMarker("end", Vec3::Zero());
  r.addMarker("mid", Vec3(-0.5, 0, 0));
  r.addMarker("load", Vec3(1, 0, 0));  // where the test problem's generalized force acts
  m.ground().addMarker("O", Vec3::Zero());
  m.ground().addMarker("xaxis", Vec3::Zero(), frameFromZX(Vec3::UnitX(), Vec3::UnitY()));
  m.add<RevoluteJoint>("crank_pivot", MarkerRef{"ground", "O"}, MarkerRef{"crank", "pivot"});
  m.add<RevoluteJoint>("crank_rod", MarkerRef{"crank", "tip"}, MarkerRef{"rod", "tip"});
  m.add<PointOnLineJoint>("slider", MarkerRef{"ground", "xaxis"}, MarkerRef{"rod", "end"});
  SpringDamperParameters sd;
  sd.stiffness = 1.0;
  sd.damping = 1.0;
  sd.freeLength = 1.0;
  m.add<SpringDamper>("tsda", MarkerRef{"crank", "mid"}, MarkerRef{"rod", "mid"}, sd);
  m.add<PointForce>("push", MarkerRef{"rod", "load"}, Vec3::UnitX(), constant(1.0));
  m.finalize();
  return model;
}

std::unique_ptr<Model> simplePendulum(double x0) {
  auto model = std::make_unique<Model>();
  Model& m = *model;
  BodyProperties bob;
  bob.mass = 1.0;
  bob.inertia = 1e-3 * Mat3::Identity();
  bob.position = Vec3(x0, 0, 0);
  m.addBody("bob", bob).addMarker("c", Vec3::Zero());
  m.ground().addMarker("O", Vec3::Zero());
  m.add<DistanceConstraint>("link", MarkerRef{"ground", "O"}, MarkerRef{"bob", "c"}, std::abs(x0));
  m.add<Gravity>("gravity", Vec3(0, -9.81, 0));
  m.finalize();
  return model;
}

std::unique_ptr<Model> sphericalChain(int n) {
  auto model = std::make_unique<Model>();
  Model& m = *model;
  m.ground().addMarker("top", Vec3::Zero());
  const double L = 0.5;
  for (int k = 0; k < n; ++k) {
    BodyProperties p;
    p.mass = 1.0;
    p.inertia = Vec3(0.001, 0.021, 0.021).asDiagonal();
    p.position = Vec3((k + 0.5) * L, 0, 0);
    Body& b = m.addBody("link" + std::to_string(k), p);
    b.addMarker("a", Vec3(-L / 2, 0, 0));
    b.addMarker("b", Vec3(L / 2, 0, 0));
    const MarkerRef prev = k == 0 ? MarkerRef{"ground", "top"} : MarkerRef{"link" + std::to_string(k - 1), "b"};
    m.add<SphericalJoint>("sph" + std::to_string(k), prev, MarkerRef{b.name(), "a"});
  }
  m.add<Gravity>("gravity", Vec3(0, 0, -9.81));
  m.finalize();
  return model;
}

// Axes alternate between y and z, so the chain moves in 3-D; each link is tilted out of the
// plane by the joints' own twist about x (none at the start: it hangs horizontal along +x).
std::unique_ptr<Model> revoluteChain(int n) {
  auto model = std::make_unique<Model>();
  Model& m = *model;
  const double L = 0.5;
  const Mat3 axisY = frameFromZX(Vec3::UnitY(), Vec3::UnitZ()), axisZ = Mat3::Identity();
  m.ground().addMarker("top", Vec3::Zero(), axisY);
  for (int k = 0; k < n; ++k) {
    BodyProperties p;
    p.mass = 1.0;
    p.inertia = Vec3(0.001, 0.021, 0.021).asDiagonal();
    p.position = Vec3((k + 0.5) * L, 0, 0);
    Body& b = m.addBody("link" + std::to_string(k), p);
    const Mat3& axis = k % 2 == 0 ? axisY : axisZ;
    b.addMarker("a", Vec3(-L / 2, 0, 0), axis);
    b.addMarker("b", Vec3(L / 2, 0, 0), k % 2 == 0 ? axisZ : axisY);
    const MarkerRef prev = k == 0 ? MarkerRef{"ground", "top"} : MarkerRef{"link" + std::to_string(k - 1), "b"};
    m.add<RevoluteJoint>("rev" + std::to_string(k), MarkerRef{b.name(), "a"}, prev);
  }
  m.add<Gravity>("gravity", Vec3(0, 0, -9.81));
  m.finalize();
  return model;
}

}  // namespace odyn::models
