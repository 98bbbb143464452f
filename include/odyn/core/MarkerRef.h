#pragma once
// MarkerRef: a marker named in a model, "body.marker", before the model resolves it.
#include <string>

namespace odyn {

/// A reference to a marker by name, written "body.marker" (ground is "ground.<marker>").
struct MarkerRef {
  std::string body;
  std::string marker;
  /// Parses "body.marker"; throws std::invalid_argument when there is no single '.'.
  static MarkerRef parse(const std::string& text);
  std::string str() const { return body + "." + marker; }
};

}  // namespace odyn
