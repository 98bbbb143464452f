#include "odyn/powertrain/PowertrainElement.h"



namespace odyn {

std::string PowertrainElement::stateName(int k) const { return "state" + std::to_string(k); }
std::string PowertrainElement::stateUnit(int) const { return "-"; }
void PowertrainElement::initialStates(double* z0) const {
  for (int k = 0; k < numStates(); ++k) z0[k] = 0.0;
}

const PowertrainElement* findPowertrainElement(const ElementDirectory& model, const std::string& name) {
  return dynamic_cast<const PowertrainElement*>(model.findElement(name));
}

}  // namespace odyn
