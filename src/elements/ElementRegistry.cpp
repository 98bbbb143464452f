#include "odyn/elements/ElementRegistry.h"

#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

namespace odyn {

std::string defaultText(double value) {
  char buf[32];
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, value);
    if (std::strtod(buf, nullptr) == value) break;
  }
  return buf;
}

const KeySpec* ElementKind::key(const std::string& name) const {
  for (const auto& k : keys)
    if (k.name == name) return &k;
  return nullptr;
}

void ElementRegistry::add(ElementKind kind) {
  if (find(kind.section, kind.kind)) throw std::logic_error("element kind registered twice: " + kind.section + "/" + kind.kind);
  kinds_.push_back(std::make_unique<ElementKind>(std::move(kind)));
}

const ElementKind* ElementRegistry::find(const std::string& section, const std::string& kind) const {
  for (const auto& k : kinds_)
    if (k->section == section && k->kind == kind) return k.get();
  return nullptr;
}

std::vector<const ElementKind*> ElementRegistry::kinds(const std::string& section) const {
  std::vector<const ElementKind*> out;
  for (const auto& k : kinds_)
    if (k->section == section) out.push_back(k.get());
  return out;
}

std::vector<const ElementKind*> ElementRegistry::all() const {
  std::vector<const ElementKind*> out;
  for (const auto& k : kinds_) out.push_back(k.get());
  return out;
}

std::vector<std::string> ElementRegistry::kindNames(const std::string& section) const {
  std::vector<std::string> out;
  for (const ElementKind* k : kinds(section)) out.push_back(k->kind);
  return out;
}

std::string ElementRegistry::kindList(const std::string& section) const {
  std::string out;
  for (const ElementKind* k : kinds(section)) out += (out.empty() ? "" : ", ") + k->kind;
  return out;
}

namespace {
const char* typeName(KeyType t) {
  switch (t) {
    case KeyType::Number: return "number";
    case KeyType::Integer: return "integer";
    case KeyType::Boolean: return "true/false";
    case KeyType::Text: return "word";
    case KeyType::Vector: return "[x, y, z]";
    case KeyType::Direction: return "direction [x, y, z]";
    case KeyType::Function: return "function of time";
    case KeyType::Profile: return "function of distance";
    case KeyType::Table: return "table";
    case KeyType::Marker: return "marker (body.marker)";
    case KeyType::Body: return "body";
    case KeyType::Element: return "element name";
    case KeyType::ElementOrMarker: return "element or marker";
    case KeyType::ForceList: return "list of forces";
    case KeyType::File: return "file";
    case KeyType::Side: return "left/right";
    case KeyType::NumberOrMap: return "number or map";
  }
  return "?";
}
}  // namespace

std::string ElementRegistry::describe(const ElementKind& k) {
  std::ostringstream os;
  os << k.section << " type " << k.kind << ": " << k.summary << "\n";
  os << "  name (required), type: " << k.kind << "\n";
  for (const KeySpec& s : k.keys) {
    os << "  " << s.name << " (" << typeName(s.type);
    if (!s.unit.empty()) os << ", " << s.unit;
    os << "): ";
    if (s.required()) os << "required";
    else if (s.defaultValue == "none") os << "optional";
    else os << "default " << s.defaultValue;
    if (!s.fields.empty()) {
      os << "; fields";
      for (const auto& f : s.fields) os << " " << f;
    }
    if (!s.description.empty()) os << ". " << s.description;
    os << "\n";
  }
  return os.str();
}

}  // namespace odyn
