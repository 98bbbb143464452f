#include "odyn/vehicle/RollingStart.h"

#include "odyn/multibody/Body.h"
#include "odyn/system/Evaluation.h"
#include "odyn/system/KinematicAnalysis.h"
#include "odyn/vehicle/Tire.h"

namespace odyn {

void rollingStart(const Model& model, State& state, Workspace& ws, const Vec3& velocity) {
  for (const auto& b : model.bodies()) {
    if (b->isGround()) continue;
    const int o = b->velocityOffset();
    state.v.segment<3>(o) = velocity;
    state.v.segment<3>(o + 3).setZero();
  }
  updateKinematics(model, state.q, state.v, ws);
  const KinematicsView kin(ws.kin, ws.modes);
  for (const auto& f : model.forces()) {
    const auto* tire = dynamic_cast<const Tire*>(f.get());
    if (!tire) continue;
    const Tire::Contact c = tire->contact(kin);
    if (!(c.rho > 0)) continue;
    const BodyKinematics& w = kin.of(*tire->hub().body);
    const Vec3 a = (w.A * tire->hub().axisH()).normalized();
    const Vec3 xc = a.cross(c.normal).normalized();
    // Zero slip: the contact point's material velocity vanishes, omega x (-rho d) = -V_x xc.
    const Vec3 omegaGlobal = (velocity.dot(xc) / c.rho) * a;
    state.v.segment<3>(tire->hub().body->velocityOffset() + 3) = w.A.transpose() * omegaGlobal;
  }
  solveVelocities(model, state, ws);
}

}  // namespace odyn
