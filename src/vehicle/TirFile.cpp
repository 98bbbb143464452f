#include "odyn/vehicle/TirFile.h"

#include <cctype>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "odyn/core/Error.h"
#include "odyn/core/InputFile.h"

namespace odyn {

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r"), e = s.find_last_not_of(" \t\r");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

// Coefficients that multiply the camber angle (or its square) only and that odyn's formula
// does not read: no effect at zero camber (QDZ5 is in neither MF 5.2 nor MF 6.1's residual
// torque).
const std::set<std::string> kCamberOnly = {"QDZ5"};
// Sections whose entries are Magic Formula coefficients.
const std::set<std::string> kCoefficientSections = {"LONGITUDINAL_COEFFICIENTS", "LATERAL_COEFFICIENTS",
                                                    "ALIGNING_COEFFICIENTS", "OVERTURNING_COEFFICIENTS",
                                                    "ROLLING_COEFFICIENTS", "SCALING_COEFFICIENTS"};

// The coefficients a file may set, by key, each zeroed (a TIR file lists what it uses)
// except the scaling factors (L..., 1 unless given).
std::map<std::string, double*> coefficientFields(MagicFormulaCoefficients& c) {
  std::map<std::string, double*> fields = {
      {"FNOMIN", &c.FNOMIN}, {"UNLOADED_RADIUS", &c.UNLOADED_RADIUS},
      {"PCX1", &c.PCX1}, {"PDX1", &c.PDX1}, {"PDX2", &c.PDX2}, {"PEX1", &c.PEX1}, {"PEX2", &c.PEX2}, {"PEX3", &c.PEX3},
      {"PEX4", &c.PEX4}, {"PKX1", &c.PKX1}, {"PKX2", &c.PKX2}, {"PKX3", &c.PKX3}, {"PHX1", &c.PHX1}, {"PHX2", &c.PHX2},
      {"PVX1", &c.PVX1}, {"PVX2", &c.PVX2}, {"PCY1", &c.PCY1}, {"PDY1", &c.PDY1}, {"PDY2", &c.PDY2}, {"PEY1", &c.PEY1},
      {"PEY2", &c.PEY2}, {"PEY3", &c.PEY3}, {"PKY1", &c.PKY1}, {"PKY2", &c.PKY2}, {"PHY1", &c.PHY1}, {"PHY2", &c.PHY2},
      {"PVY1", &c.PVY1}, {"PVY2", &c.PVY2}, {"RBX1", &c.RBX1}, {"RBX2", &c.RBX2}, {"RCX1", &c.RCX1}, {"RHX1", &c.RHX1},
      {"RBY1", &c.RBY1}, {"RBY2", &c.RBY2}, {"RBY3", &c.RBY3}, {"RCY1", &c.RCY1}, {"RHY1", &c.RHY1}, {"RVY1", &c.RVY1},
      {"RVY2", &c.RVY2}, {"RVY4", &c.RVY4}, {"RVY5", &c.RVY5}, {"RVY6", &c.RVY6}, {"QBZ1", &c.QBZ1}, {"QBZ2", &c.QBZ2},
      {"QBZ3", &c.QBZ3}, {"QBZ9", &c.QBZ9}, {"QBZ10", &c.QBZ10}, {"QCZ1", &c.QCZ1}, {"QDZ1", &c.QDZ1}, {"QDZ2", &c.QDZ2},
      {"QDZ6", &c.QDZ6}, {"QDZ7", &c.QDZ7}, {"QEZ1", &c.QEZ1}, {"QEZ2", &c.QEZ2}, {"QEZ3", &c.QEZ3}, {"QEZ4", &c.QEZ4},
      {"QHZ1", &c.QHZ1}, {"QHZ2", &c.QHZ2}, {"SSZ1", &c.SSZ1}, {"SSZ2", &c.SSZ2}, {"REX1", &c.REX1}, {"REX2", &c.REX2},
      {"RHY2", &c.RHY2}, {"REY1", &c.REY1}, {"REY2", &c.REY2},
      {"LFZO", &c.LFZO}, {"LCX", &c.LCX}, {"LMUX", &c.LMUX}, {"LEX", &c.LEX}, {"LKX", &c.LKX}, {"LHX", &c.LHX},
      {"LVX", &c.LVX}, {"LCY", &c.LCY}, {"LMUY", &c.LMUY}, {"LEY", &c.LEY}, {"LKY", &c.LKY}, {"LHY", &c.LHY},
      {"LVY", &c.LVY}, {"LXAL", &c.LXAL}, {"LYKA", &c.LYKA}, {"LVYKA", &c.LVYKA}, {"LTR", &c.LTR}, {"LRES", &c.LRES},
      {"LS", &c.LS}, {"PKY4", &c.PKY4}, {"NOMPRES", &c.NOMPRES}, {"INFLPRES", &c.INFLPRES},
      {"PPX1", &c.PPX1}, {"PPX2", &c.PPX2}, {"PPX3", &c.PPX3}, {"PPX4", &c.PPX4}, {"PPY1", &c.PPY1}, {"PPY2", &c.PPY2},
      {"PPY3", &c.PPY3}, {"PPY4", &c.PPY4}, {"PPZ1", &c.PPZ1},
      // camber
      {"PDX3", &c.PDX3}, {"RBX3", &c.RBX3}, {"PDY3", &c.PDY3}, {"PEY4", &c.PEY4}, {"PEY5", &c.PEY5}, {"PKY3", &c.PKY3},
      {"PKY5", &c.PKY5}, {"PKY6", &c.PKY6}, {"PKY7", &c.PKY7}, {"PHY3", &c.PHY3}, {"PVY3", &c.PVY3}, {"PVY4", &c.PVY4},
      {"PPY5", &c.PPY5}, {"RVY3", &c.RVY3}, {"RBY4", &c.RBY4}, {"QBZ4", &c.QBZ4}, {"QBZ5", &c.QBZ5}, {"QBZ6", &c.QBZ6},
      {"QDZ3", &c.QDZ3}, {"QDZ4", &c.QDZ4}, {"QDZ8", &c.QDZ8}, {"QDZ9", &c.QDZ9}, {"QDZ10", &c.QDZ10}, {"QDZ11", &c.QDZ11},
      {"QEZ5", &c.QEZ5}, {"QHZ3", &c.QHZ3}, {"QHZ4", &c.QHZ4}, {"SSZ3", &c.SSZ3}, {"SSZ4", &c.SSZ4}, {"PPZ2", &c.PPZ2},
      {"LGAX", &c.LGAX}, {"LGAY", &c.LGAY}, {"LGAZ", &c.LGAZ}, {"LKYC", &c.LKYC}, {"LKZC", &c.LKZC},
      // overturning and rolling resistance moments
      {"QSX1", &c.QSX1}, {"QSX2", &c.QSX2}, {"QSX3", &c.QSX3}, {"QSX4", &c.QSX4}, {"QSX5", &c.QSX5}, {"QSX6", &c.QSX6},
      {"QSX7", &c.QSX7}, {"QSX8", &c.QSX8}, {"QSX9", &c.QSX9}, {"QSX10", &c.QSX10}, {"QSX11", &c.QSX11},
      {"QSX12", &c.QSX12}, {"QSX13", &c.QSX13}, {"QSX14", &c.QSX14}, {"PPMX1", &c.PPMX1}, {"QSY1", &c.QSY1},
      {"QSY2", &c.QSY2}, {"QSY3", &c.QSY3}, {"QSY4", &c.QSY4}, {"QSY5", &c.QSY5}, {"QSY6", &c.QSY6}, {"QSY7", &c.QSY7},
      {"QSY8", &c.QSY8}, {"LMX", &c.LMX}, {"LVMX", &c.LVMX}, {"LMY", &c.LMY}, {"LONGVL", &c.LONGVL}};
  for (auto& [k, p] : fields) *p = k.front() == 'L' ? 1.0 : 0.0;
  c.PKY4 = 2.0;  // MF 5.2 files do not give it
  c.QSY7 = 1.0;  // M_y proportional to the load unless the file says otherwise
  c.LONGVL = 0.0;  // none: the formula takes the MF tools' 16.7 m/s
  return fields;
}

int valueColumn(int col0, const std::string& line, std::size_t eq) {
  return col0 + static_cast<int>(line.find_first_not_of(" \t", eq + 1));
}

struct LineRef {
  const std::string& path;
  int line, column;
};

// A numeric entry: the few the tire model reads directly, a Magic Formula coefficient, or
// (in a coefficient section) one odyn does not model, which must then be neutral.
void storeValue(const LineRef& at, const std::string& section, const std::string& key, const std::string& text,
                double value, std::map<std::string, double*>& fields, TirData& out) {
  if (key == "VERTICAL_STIFFNESS") { out.verticalStiffness = value; return; }
  if (key == "VERTICAL_DAMPING") { out.verticalDamping = value; return; }
  if (key == "WIDTH") { out.width = value; return; }
  if (key == "PFZ1") { out.verticalStiffnessPressureFactor = value; return; }
  if (key == "UNLOADED_RADIUS") out.unloadedRadius = value;
  if (key == "FITTYP") {  // which equations: MF 5.x / PAC2002 (5, 6, 21) or MF 6.1 / 6.2 (61, 62)
    if (value != 5 && value != 6 && value != 21 && value != 61 && value != 62)
      throw InputError(at.path, at.line, at.column, "FITTYP = " + text + " is not a Magic Formula odyn knows "
                                                    "(5, 6, 21: MF 5.x / PAC2002; 61, 62: MF 6.1 / 6.2)");
    out.mf.mf61 = value >= 61;
    return;
  }
  const auto it = fields.find(key);
  if (it != fields.end()) {
    *it->second = value;
    return;
  }
  if (!kCoefficientSections.count(section) || kCamberOnly.count(key)) return;
  if (key.rfind("PTX", 0) == 0 || key.rfind("PTY", 0) == 0) return;  // relaxation lengths: steady-state slip here
  if (section == "SCALING_COEFFICIENTS") {
    if (value != 1.0)
      throw InputError(at.path, at.line, at.column, "scaling factor " + key + " = " + text +
                                                        " is not supported: odyn models no turn slip or "
                                                        "speed-dependent friction, so it must be 1");
    return;
  }
  if (value != 0.0)
    throw InputError(at.path, at.line, at.column, "coefficient " + key + " = " + text +
                                          " is not supported by odyn's Magic Formula (no turn slip)");
}

// [UNITS]: the factor of each unit name to SI, by quantity (names as MF-Tool and ADAMS
// write them, case-insensitive).
double unitFactor(const LineRef& at, const std::string& quantity, std::string name) {
  for (char& ch : name) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  static const std::map<std::string, std::map<std::string, double>> units = {
      {"LENGTH", {{"meter", 1}, {"metre", 1}, {"m", 1}, {"mm", 1e-3}, {"millimeter", 1e-3}, {"millimetre", 1e-3},
                  {"cm", 1e-2}, {"centimeter", 1e-2}, {"km", 1e3}, {"kilometer", 1e3}, {"inch", 0.0254},
                  {"in", 0.0254}, {"foot", 0.3048}, {"ft", 0.3048}}},
      {"FORCE", {{"newton", 1}, {"n", 1}, {"kn", 1e3}, {"kilonewton", 1e3}, {"knewton", 1e3},
                 {"lbf", 4.4482216152605}, {"pound_force", 4.4482216152605}}},
      {"MASS", {{"kg", 1}, {"kilogram", 1}, {"gram", 1e-3}, {"g", 1e-3}, {"tonne", 1e3}, {"pound_mass", 0.45359237},
                {"lbm", 0.45359237}}},
      {"TIME", {{"second", 1}, {"sec", 1}, {"s", 1}, {"millisecond", 1e-3}, {"ms", 1e-3}, {"minute", 60}, {"hour", 3600}}},
      {"ANGLE", {{"radian", 1}, {"radians", 1}, {"rad", 1}}}};
  const auto q = units.find(quantity);
  if (q == units.end()) return 1.0;  // another entry of the section: not a unit odyn converts
  const auto u = q->second.find(name);
  if (u != q->second.end()) return u->second;
  if (quantity == "ANGLE")
    throw InputError(at.path, at.line, at.column, "ANGLE = '" + name + "' is not supported: the Magic Formula's "
                                                  "coefficients are per radian, write the file in radians");
  std::string known;
  for (const auto& [n, f] : q->second) known += (known.empty() ? "" : ", ") + n;
  throw InputError(at.path, at.line, at.column, "unknown " + quantity + " unit '" + name + "' (known: " + known + ")");
}

struct Units {
  double length = 1, force = 1, mass = 1, time = 1;
};

// The entries odyn reads that carry a dimension, to SI.
void convertToSi(const Units& u, TirData& out) {
  out.mf.FNOMIN *= u.force;
  out.mf.UNLOADED_RADIUS *= u.length;
  if (out.unloadedRadius) *out.unloadedRadius *= u.length;
  if (out.width) *out.width *= u.length;
  if (out.verticalStiffness) *out.verticalStiffness *= u.force / u.length;
  if (out.verticalDamping) *out.verticalDamping *= u.force * u.time / u.length;
  out.mf.NOMPRES *= u.force / (u.length * u.length);
  out.mf.INFLPRES *= u.force / (u.length * u.length);
  out.mf.LONGVL *= u.length / u.time;
}

}  // namespace

TirData readTirFile(const std::string& path) {
  checkInputFile(path, "tire data file");
  std::ifstream f(path);
  if (!f) throw InputError(path, 0, 0, "cannot open the tire data file");
  TirData out;
  MagicFormulaCoefficients& c = out.mf;
  c = MagicFormulaCoefficients{};
  std::map<std::string, double*> fields = coefficientFields(c);
  std::string line, section;
  int lineNo = 0;
  std::set<std::string> seen;
  Units units;
  while (std::getline(f, line)) {
    ++lineNo;
    for (char mark : {'$', '!'}) {
      const auto k = line.find(mark);
      if (k != std::string::npos) line = line.substr(0, k);
    }
    // Columns are reported on the file's line: keep the offset of the trimmed text.
    const auto lead = line.find_first_not_of(" \t");
    const int col0 = lead == std::string::npos ? 1 : static_cast<int>(lead) + 1;
    line = trim(line);
    if (line.empty()) continue;
    if (line.front() == '[') {
      if (line.back() != ']') throw InputError(path, lineNo, col0, "unterminated section header '" + line + "'");
      section = trim(line.substr(1, line.size() - 2));
      continue;
    }
    // The tire's contour table (rows of numbers in braces): not used.
    if (section == "SHAPE" || line.front() == '{') continue;
    const auto eq = line.find('=');
    if (eq == std::string::npos) throw InputError(path, lineNo, col0, "expected KEY = value, got '" + line + "'");
    const std::string key = trim(line.substr(0, eq)), text = trim(line.substr(eq + 1));
    if (!text.empty() && text.front() == '\'') {  // a string: the units and the tire side matter
      const std::string unquoted = text.substr(1, text.find('\'', 1) - 1);
      if (section == "UNITS") {
        const double f = unitFactor({path, lineNo, valueColumn(col0, line, eq)}, key, unquoted);
        if (key == "LENGTH") units.length = f;
        else if (key == "FORCE") units.force = f;
        else if (key == "MASS") units.mass = f;
        else if (key == "TIME") units.time = f;
      }
      if (key == "TYRESIDE") {
        std::string side = text.substr(1, text.find('\'', 1) - 1);
        for (char& ch : side) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
        if (side != "LEFT" && side != "RIGHT" && side != "SYMMETRIC")
          throw InputError(path, lineNo, col0, "TYRESIDE must be 'LEFT', 'RIGHT' or 'SYMMETRIC', got " + text);
        out.rightSide = side == "RIGHT";
      }
      continue;
    }
    const int valueCol = valueColumn(col0, line, eq);
    double value = 0;
    {
      std::istringstream is(text);
      std::string rest;
      if (!(is >> value) || !std::isfinite(value) || (is >> rest))
        throw InputError(path, lineNo, valueCol, key + ": expected a number, got '" + text + "'");
    }
    if (!seen.insert(key).second) throw InputError(path, lineNo, col0, key + " is given twice");
    storeValue({path, lineNo, col0}, section, key, text, value, fields, out);
  }
  convertToSi(units, out);
  if (!(c.FNOMIN > 0)) throw InputError(path, 0, 0, "FNOMIN must be given and positive");
  if (!(c.UNLOADED_RADIUS > 0)) throw InputError(path, 0, 0, "UNLOADED_RADIUS must be given and positive");
  if (!(c.PDX1 != 0 && c.PDY1 != 0 && c.PCX1 != 0 && c.PCY1 != 0 && c.PKX1 != 0 && c.PKY1 != 0))
    throw InputError(path, 0, 0, "the file lacks the basic pure-slip coefficients (PCX1, PDX1, PKX1, PCY1, PDY1, PKY1)");
  return out;
}

}  // namespace odyn
