#include "odyn/system/Channels.h"

#include "odyn/math/Rotation.h"
#include "odyn/system/Evaluation.h"
#include "odyn/system/KinematicAnalysis.h"

namespace odyn {

ChannelSet::ChannelSet(const Model& model) : model_(model) {
  channels_.push_back({"time", "s"});
  for (const auto& b : model.bodies()) {
    if (b->isGround()) continue;
    const std::string n = b->name() + ".";
    for (const char* c : {"x", "y", "z"}) channels_.push_back({n + c, "m"});
    if (b->rotates())
      for (const char* c : {"e0", "e1", "e2", "e3"}) channels_.push_back({n + c, "-"});
    for (const char* c : {"vx", "vy", "vz"}) channels_.push_back({n + c, "m/s"});
    if (b->rotates())
      for (const char* c : {"wx", "wy", "wz"}) channels_.push_back({n + c + std::string("_body"), "rad/s"});
    for (const char* c : {"ax", "ay", "az"}) channels_.push_back({n + c, "m/s^2"});
    if (b->rotates()) {
      for (const char* c : {"alphax_body", "alphay_body", "alphaz_body"}) channels_.push_back({n + c, "rad/s^2"});
      for (const char* c : {"roll", "pitch", "yaw"}) channels_.push_back({n + c, "rad"});
    }
  }
  for (const auto& c : model.constraints()) {
    const std::string n = c->name() + ".";
    for (const char* k : {"fx", "fy", "fz"}) channels_.push_back({n + k, "N"});
    for (const char* k : {"tx", "ty", "tz"}) channels_.push_back({n + k, "N m"});
  }
  // Joint space: each free relative coordinate, its rate and its acceleration.
  for (const auto& c : model.constraints())
    for (int k = 0; k < c->numJointCoordinates(); ++k) {
      const std::string n = c->name() + "." + c->jointCoordinateName(k);
      const bool angle = c->jointCoordinateIsAngle(k);
      channels_.push_back({n, angle ? "rad" : "m"});
      channels_.push_back({n + "_rate", angle ? "rad/s" : "m/s"});
      channels_.push_back({n + "_acceleration", angle ? "rad/s^2" : "m/s^2"});
    }
  for (const auto& c : model.constraints())
    for (int k = 0; k < c->numImposedValues(); ++k) channels_.push_back({c->name() + "." + c->imposedName(k), c->imposedUnit(k)});
  for (const auto& f : model.forces())
    for (int k = 0; k < f->numChannels(); ++k) channels_.push_back({f->name() + "." + f->channelName(k), f->channelUnit(k)});
  for (const auto& s : model.sensors())
    for (int k = 0; k < s->numChannels(); ++k) channels_.push_back({s->name() + "." + s->channelName(k), s->channelUnit(k)});
  for (const auto& e : model.powertrain()) {
    for (int k = 0; k < e->numStates(); ++k) channels_.push_back({e->name() + "." + e->stateName(k), e->stateUnit(k)});
    for (int k = 0; k < e->numChannels(); ++k) channels_.push_back({e->name() + "." + e->channelName(k), e->channelUnit(k)});
  }
  for (const auto& e : model.powertrain())
    if (e->numModes() > 0) channels_.push_back({e->name() + ".mode", "-"});
  channels_.push_back({"violation.position", "m"});
  channels_.push_back({"violation.velocity", "m/s"});
}

void ChannelSet::appendJointCoordinates(const Workspace& ws, std::vector<double>& row) const {
  // The part of a body's acceleration a row's block multiplies (a point mass has 3 entries).
  auto times = [&](const Row6& d, const Body& b) {
    if (b.isGround()) return 0.0;
    const int o = b.velocityOffset();
    return b.rotates() ? d.dot(vdot_.segment<6>(o)) : d.head<3>().dot(vdot_.segment<3>(o));
  };
  for (const auto& c : model_.constraints())
    for (int k = 0; k < c->numJointCoordinates(); ++k) {
      const JointCoordinate j = c->jointCoordinate(ConstraintContext{ws.kin, ws.modes}, k);
      row.push_back(j.value);
      row.push_back(j.rate);
      row.push_back(j.ddot0 + times(j.dI, c->body(0)) + times(j.dJ, c->body(1)));
    }
}

int ChannelSet::find(const std::string& name) const {
  for (std::size_t k = 0; k < channels_.size(); ++k)
    if (channels_[k].name == name) return static_cast<int>(k);
  return -1;
}

void ChannelSet::evaluate(const State& s, DynamicSystem& sys, std::vector<double>& row) {
  row.clear();
  row.push_back(s.t);
  const auto [pv, vv] = sys.violations(s.t, s.q, s.v);
  // Accelerations and multipliers at the output point (eq. 7 with the active rows).
  Vec lamActive, zdot, lamPt;
  sys.setModes(s.modes);
  sys.rates(s.t, s.q, s.v, s.z, vdot_, lamActive, zdot, lamPt);
  const Workspace& ws = sys.workspace();
  lambda_ = Vec::Zero(model_.numEquations());
  for (int r = 0; r < model_.numEquations(); ++r)
    if (ws.reducedRow[static_cast<std::size_t>(r)] >= 0) lambda_[r] = lamActive[ws.reducedRow[static_cast<std::size_t>(r)]];
  for (const auto& b : model_.bodies()) {
    if (b->isGround()) continue;
    const int oq = b->coordinateOffset(), ov = b->velocityOffset();
    for (int i = 0; i < b->numCoordinates(); ++i) row.push_back(s.q[oq + i]);
    for (int i = 0; i < b->numVelocities(); ++i) row.push_back(s.v[ov + i]);
    for (int i = 0; i < 3; ++i) row.push_back(vdot_[ov + i]);
    if (b->rotates()) {
      for (int i = 3; i < 6; ++i) row.push_back(vdot_[ov + i]);
      const Vec3 rpy = rollPitchYaw(rotationMatrix(Quat(s.q.segment<4>(oq + 3))));
      for (int i = 0; i < 3; ++i) row.push_back(rpy[i]);
    }
  }
  // Reactions of redundant rows: the minimum-norm distribution, continuous when the rows
  // are chosen anew during a run (KinematicAnalysis.h).
  lambda_ = minimumNormMultipliers(model_, ws, lambda_);
  for (const auto& r : computeReactions(model_, ws, lambda_)) {
    for (int i = 0; i < 3; ++i) row.push_back(r.forceGlobal[i]);
    for (int i = 0; i < 3; ++i) row.push_back(r.torqueGlobal[i]);
  }
  appendJointCoordinates(ws, row);
  for (const auto& c : model_.constraints())
    for (int k = 0; k < c->numImposedValues(); ++k) row.push_back(c->imposedValue(s.t, k));
  {
    KinematicsView kin(ws.kin, ws.modes);
    kin.setAccelerations(&vdot_);
    for (const auto& f : model_.forces())
      for (int k = 0; k < f->numChannels(); ++k) row.push_back(f->channelValue(kin, s.t, k));
    for (const auto& sensor : model_.sensors())
      for (int k = 0; k < sensor->numChannels(); ++k) row.push_back(sensor->channelValue(kin, s.t, k));
  }
  if (model_.numPowertrainStates() > 0) {
    const PowertrainContext ctx = sys.powertrain().context(s.t, s.z, s.modes, &lamPt, &zdot, nullptr);
    for (const auto& e : model_.powertrain()) {
      for (int k = 0; k < e->numStates(); ++k) row.push_back(s.z[e->stateIndex(k)]);
      for (int k = 0; k < e->numChannels(); ++k) row.push_back(e->channelValue(ctx, k));
    }
    for (const auto& e : model_.powertrain())
      if (e->numModes() > 0) row.push_back(s.modes[static_cast<std::size_t>(e->modeOffset())]);
  }
  row.push_back(pv);
  row.push_back(vv);
}

}  // namespace odyn
