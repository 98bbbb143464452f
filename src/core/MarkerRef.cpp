#include "odyn/core/MarkerRef.h"

#include <stdexcept>

namespace odyn {

MarkerRef MarkerRef::parse(const std::string& text) {
  const auto dot = text.find('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == text.size() ||
      text.find('.', dot + 1) != std::string::npos)
    throw std::invalid_argument("marker reference '" + text + "' is not of the form body.marker");
  return {text.substr(0, dot), text.substr(dot + 1)};
}

}  // namespace odyn
