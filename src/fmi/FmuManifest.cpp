#include "odyn/fmi/FmuManifest.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "FmiText.h"
#include "odyn/core/Error.h"

namespace odyn {

namespace {

const char* kindName(FmuVariable::Kind k) {
  switch (k) {
    case FmuVariable::Kind::Input: return "input";
    case FmuVariable::Kind::Output: return "output";
    case FmuVariable::Kind::Parameter: return "parameter";
  }
  return "output";
}

constexpr const char* kMagic = "odyn-fmu-manifest 1";

}  // namespace

std::string FmuManifest::toText() const {
  std::ostringstream o;
  o << kMagic << "\n";
  o << "guid " << guid << "\n";
  o << "model_name " << modelName << "\n";
  o << "model_identifier " << modelIdentifier << "\n";
  o << "model_file " << modelFile << "\n";
  for (const ParameterOverride& p : overrides) o << "override " << p.element << "." << p.key << "=" << p.value << "\n";
  o << "integrator " << integrator << "\n";
  o << "rtol " << exactText(rtol) << "\natol " << exactText(atol) << "\nmax_step " << exactText(maxStep) << "\nfixed_step " << exactText(fixedStep) << "\n";
  o << "settle " << (settle ? 1 : 0) << "\ninitial_speed " << exactText(initialSpeed) << "\n";
  o << "stop_time " << exactText(stopTime) << "\nstep_size " << exactText(stepSize) << "\n";
  // variable KIND<tab>START<tab>UNIT<tab>NAME: tabs, as units ("N m") hold spaces.
  for (const FmuVariable& v : variables)
    o << "variable " << kindName(v.kind) << "\t" << exactText(v.start) << "\t" << v.unit << "\t" << v.name << "\n";
  return o.str();
}

FmuManifest FmuManifest::fromText(const std::string& text, const std::string& path) {
  FmuManifest m;
  std::istringstream in(text);
  std::string line;
  int lineNo = 0;
  auto fail = [&](const std::string& what) { throw InputError(path, lineNo, 1, what); };
  auto number = [&](const std::string& s) {
    std::size_t used = 0;
    double x = 0;
    try {
      x = std::stod(s, &used);
    } catch (const std::exception&) {
      fail("not a number: '" + s + "'");
    }
    if (used != s.size() || std::isnan(x)) fail("not a number: '" + s + "'");
    return x;
  };
  while (std::getline(in, line)) {
    ++lineNo;
    if (lineNo == 1) {
      if (line != kMagic) fail("not an odyn FMU manifest (first line '" + line + "')");
      continue;
    }
    if (line.empty()) continue;
    const auto sp = line.find(' ');
    const std::string key = line.substr(0, sp), rest = sp == std::string::npos ? "" : line.substr(sp + 1);
    if (key == "guid") m.guid = rest;
    else if (key == "model_name") m.modelName = rest;
    else if (key == "settle") m.settle = number(rest) != 0;
    else if (key == "initial_speed") m.initialSpeed = number(rest);
    else if (key == "model_identifier") m.modelIdentifier = rest;
    else if (key == "model_file") m.modelFile = rest;
    else if (key == "override") {
      try {
        m.overrides.push_back(ParameterOverride::parse(rest));
      } catch (const std::invalid_argument& e) {
        fail(e.what());
      }
    } else if (key == "integrator") m.integrator = rest;
    else if (key == "rtol") m.rtol = number(rest);
    else if (key == "atol") m.atol = number(rest);
    else if (key == "max_step") m.maxStep = number(rest);
    else if (key == "fixed_step") m.fixedStep = number(rest);
    else if (key == "stop_time") m.stopTime = number(rest);
    else if (key == "step_size") m.stepSize = number(rest);
    else if (key == "variable") {
      std::istringstream f(rest);
      std::string kind, start, unit, name;
      std::getline(f, kind, '\t');
      std::getline(f, start, '\t');
      std::getline(f, unit, '\t');
      std::getline(f, name);
      if (name.empty()) fail("a variable needs a kind, a start value, a unit and a name, separated by tabs");
      FmuVariable v;
      if (kind == "input") v.kind = FmuVariable::Kind::Input;
      else if (kind == "output") v.kind = FmuVariable::Kind::Output;
      else if (kind == "parameter") v.kind = FmuVariable::Kind::Parameter;
      else fail("unknown variable kind '" + kind + "'");
      v.start = number(start);
      v.unit = unit;
      v.name = name;
      m.variables.push_back(std::move(v));
    } else {
      fail("unknown key '" + key + "'");
    }
  }
  if (lineNo == 0) fail("the manifest is empty");
  if (m.modelFile.empty()) fail("the manifest names no model file");
  return m;
}

}  // namespace odyn
