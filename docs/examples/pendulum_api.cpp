// docs/api.md's worked example: build a pendulum in code, check its DOF, integrate it with
// both integrators and compare with the period of the exact solution. Built and run by CTest.
#include <cmath>
#include <cstdio>

#include "odyn/integrators/IdaIntegrator.h"
#include "odyn/integrators/PeceIntegrator.h"
#include "odyn/math/Rotation.h"
#include "odyn/multibody/constraints/Joints.h"
#include "odyn/multibody/forces/Gravity.h"
#include "odyn/system/KinematicAnalysis.h"

using namespace odyn;

// Records the first time the bob comes back to x = +L after its release.
struct PeriodMeter final : OutputSink {
  double previousX = 1.0, period = NAN, lastT = 0.0;
  bool wentBack = false;
  void output(const State& s, DynamicSystem&) override {
    const double x = s.q[0];
    if (x < 0) wentBack = true;
    if (wentBack && std::isnan(period) && x < previousX && previousX > 0.99) period = lastT;
    previousX = x;
    lastT = s.t;
  }
};

int main() {
  // 1. The model: elements by name, markers on bodies, then finalize() (Fig. 2 lifecycle).
  Model m;
  BodyProperties bob;
  bob.mass = 1.0;
  bob.inertia = 1e-3 * Mat3::Identity();
  bob.position = Vec3(1, 0, 0);
  // The pivot marker sits 1 m from the CoM, at the global origin; its z axis is the hinge.
  m.addBody("bob", bob).addMarker("pivot", Vec3(-1, 0, 0), frameFromZ(Vec3::UnitZ()));
  m.ground().addMarker("O", Vec3::Zero());
  m.add<RevoluteJoint>("pivot", MarkerRef{"ground", "O"}, MarkerRef{"bob", "pivot"});
  m.add<Gravity>("gravity", Vec3(0, -9.81, 0));
  m.finalize();

  // 2. Degrees of freedom at the assembled pose.
  Workspace ws(m);
  State s = m.initialState();
  const AssemblyResult a = assemblePositions(m, s, ws);
  std::printf("%s", a.dof.str().c_str());

  // 3. Integrate 3 s with each integrator. A point mass would swing with the A01 period
  //    2.367841947576237 s; the bob's own 1e-3 kg m^2 about its CoM lengthens it by sqrt(1.001).
  const double exact = 2.367841947576237 * std::sqrt(1.001);
  int failures = a.dof.dof == 1 ? 0 : 1;
  IntegratorOptions opt;
  opt.rtol = opt.atol = 1e-10;
  PeceIntegrator pece(opt);
  IdaIntegrator ida(opt);
  for (Integrator* integ : {static_cast<Integrator*>(&pece), static_cast<Integrator*>(&ida)}) {
    DynamicSystem sys(m, LinearAlgebra::Sparse);
    State x = m.initialState();
    PeriodMeter meter;
    const RunResult r = integ->run(sys, x, 3.0, 1e-3, &meter, {});
    std::printf("%s: %s, %ld steps, period %.6f s\n", integ->name().c_str(), r.message.c_str(), r.stats.steps, meter.period);
    if (!r.completed || !(std::abs(meter.period - exact) < 1e-3)) ++failures;  // 1 ms output spacing
  }
  return failures;
}
