#include "odyn/powertrain/WheelDrive.h"

#include "odyn/multibody/Body.h"
#include "odyn/system/Model.h"

namespace odyn {

WheelFinalDrive::WheelFinalDrive(std::string name, std::string input, std::string inputPort, DrivenWheel left,
                                 DrivenWheel right, double ratio, double efficiency)
    : LossyTie(std::move(name), efficiency), inName_(std::move(input)), inPort_(std::move(inputPort)),
      w_{std::move(left), std::move(right)}, ratio_(ratio) {}

void WheelFinalDrive::resolveReferences(const Model& model) {
  in_ = resolveSpeedState(model, *this, inName_, inPort_);
  for (int k = 0; k < 2; ++k) {
    hub_[k] = &model.resolveMarker(w_[k].hub, *this);
    carrier_[k] = &model.resolveMarker(w_[k].carrier, *this);
    if (w_[k].reaction.empty()) {
      reaction_[k] = carrier_[k]->body;
    } else {
      reaction_[k] = model.findBody(w_[k].reaction);
      if (!reaction_[k]) fail("refers to body '" + w_[k].reaction + "', which does not exist");
    }
    if (hub_[k]->body->isGround()) fail("a driven wheel's hub marker must be on a wheel body");
  }
}

void WheelFinalDrive::initialize() {
  if (!(ratio_ > 0)) fail("ratio must be positive, got " + std::to_string(ratio_));
  checkEfficiency();
}

double WheelFinalDrive::wheelSpin(const PowertrainContext& ctx, int k) const {
  const BodyKinematics& w = ctx.bodies->of(*hub_[k]->body);
  const BodyKinematics& c = ctx.bodies->of(*carrier_[k]->body);
  const Vec3 h = w.A * hub_[k]->axisH();
  return h.dot(w.omegaGlobal() - c.omegaGlobal());
}

void WheelFinalDrive::writeRows(const PowertrainContext& ctx, PowertrainRowWriter& wr) const {
  const double half = 0.5 * ratio_, e = efficiencyFactor(ctx);
  wr.coefficient(0, in_, 1.0, 1.0);
  double g = ctx.state(in_), gamma = 0.0;
  for (int k = 0; k < 2; ++k) {
    const BodyKinematics& w = ctx.bodies->of(*hub_[k]->body);
    const BodyKinematics& c = ctx.bodies->of(*carrier_[k]->body);
    const BodyKinematics& r = ctx.bodies->of(*reaction_[k]);
    const Vec3 h = w.A * hub_[k]->axisH();
    // d(phi')/d(omega'_wheel) = (A_w^T h)^T, d(phi')/d(omega'_carrier) = -(A_c^T h)^T.
    Row6 pw = Row6::Zero(), pc = Row6::Zero(), rw = Row6::Zero(), rr = Row6::Zero();
    pw.tail<3>() = -half * (w.A.transpose() * h).transpose();
    pc.tail<3>() = half * (c.A.transpose() * h).transpose();
    // Loads (Q - R^T lambda): +eta i_f/2 lambda about h on the wheel, -i_f/2 lambda on the reaction body.
    rw.tail<3>() = -e * half * (w.A.transpose() * h).transpose();
    rr.tail<3>() = half * (r.A.transpose() * h).transpose();
    wr.bodyCoefficient(0, *hub_[k]->body, pw, rw);
    wr.bodyCoefficient(0, *carrier_[k]->body, pc, Row6::Zero());
    wr.bodyCoefficient(0, *reaction_[k], Row6::Zero(), rr);
    g -= half * wheelSpin(ctx, k);
    // gamma: the velocity-dependent part of d/dt phi' is (omega_w x h).(omega_w - omega_c).
    const Vec3 ww = w.omegaGlobal(), wc = c.omegaGlobal();
    gamma += half * ww.cross(h).dot(ww - wc);
  }
  wr.gamma(0, gamma);
  wr.value(0, g);
}

double WheelFinalDrive::channelValue(const PowertrainContext& ctx, int k) const {
  if (k == 0) return ctx.multiplier(rowIndex(0));
  return ctx.bodies ? 0.5 * (wheelSpin(ctx, 0) + wheelSpin(ctx, 1)) : 0.0;
}

}  // namespace odyn
