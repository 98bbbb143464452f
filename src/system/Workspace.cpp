#include "odyn/system/Workspace.h"

#include "odyn/core/Error.h"
#include "odyn/system/Model.h"

namespace odyn {

Workspace::Workspace(const Model& model) {
  if (!model.finalized()) throw Error("Workspace: the model must be finalized first");
  kin.resize(model.bodies().size());
  for (const auto& b : model.bodies()) {
    auto& k = kin[static_cast<std::size_t>(b->index())];
    k.body = b.get();
    k.ground = b->isGround();
  }
  eqs.resize(model.constraints().size());
  for (std::size_t c = 0; c < eqs.size(); ++c) eqs[c].resize(model.constraints()[c]->numEquations());
  const int m = model.numEquations();
  phi = Vec::Zero(m);
  nu = Vec::Zero(m);
  gamma = Vec::Zero(m);
  Q = Vec::Zero(model.numVelocities());
  modes = model.initialModes();
  activateAllRows();
}

void Workspace::activateAllRows() { setActiveRows(std::vector<char>(phi.size(), 1)); }

void Workspace::setActiveRows(const std::vector<char>& mask) {
  activeRow = mask;
  reducedRow.assign(mask.size(), -1);
  numActive = 0;
  for (std::size_t r = 0; r < mask.size(); ++r)
    if (mask[r]) reducedRow[r] = numActive++;
}

}  // namespace odyn
