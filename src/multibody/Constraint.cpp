#include "odyn/multibody/Constraint.h"

#include "odyn/elements/ElementDirectory.h"
#include "odyn/multibody/Body.h"
#include "odyn/multibody/Force.h"

namespace odyn {

Constraint::Constraint(std::string name, MarkerRef markerI, MarkerRef markerJ)
    : PObject(std::move(name)), refI_(std::move(markerI)), refJ_(std::move(markerJ)) {}

const Body& Constraint::bodyI() const { return *markerI_->body; }
const Body& Constraint::bodyJ() const { return *markerJ_->body; }

void Constraint::resolveReferences(const ElementDirectory& model) {
  markerI_ = &model.resolveMarker(refI_, *this);
  markerJ_ = &model.resolveMarker(refJ_, *this);
  if (markerI_->body == markerJ_->body)
    fail("both markers are on body '" + markerI_->body->name() + "'");
}

}  // namespace odyn
