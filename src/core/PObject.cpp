#include "odyn/core/PObject.h"

#include "odyn/core/Error.h"

namespace odyn {

PObject::PObject(std::string name) : name_(std::move(name)) {}

void PObject::fail(const std::string& what) const {
  throw ModelError(std::string(kind()), name_, what);
}

}  // namespace odyn
