#include "odyn/powertrain/PowertrainElement.h"

#include "odyn/system/Model.h"

namespace odyn {

std::string PowertrainElement::stateName(int k) const { return "state" + std::to_string(k); }
std::string PowertrainElement::stateUnit(int) const { return "-"; }
void PowertrainElement::initialStates(double* z0) const {
  for (int k = 0; k < numStates(); ++k) z0[k] = 0.0;
}

const PowertrainElement* findPowertrainElement(const Model& model, const std::string& name) {
  for (const auto& e : model.powertrain())
    if (e->name() == name) return e.get();
  return nullptr;
}

}  // namespace odyn
