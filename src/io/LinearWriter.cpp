#include "odyn/io/LinearWriter.h"

#include <cmath>
#include <complex>
#include <cstdint>
#include <cstdio>
#include <fstream>

#include "odyn/core/Error.h"
#include "odyn/linear/FrequencyResponse.h"

namespace odyn {
namespace {

std::ofstream openFile(const std::string& path, bool binary = false) {
  std::ofstream out(path, binary ? std::ios::binary : std::ios::out);
  if (!out) throw OutputError("cannot write " + path);
  return out;
}

void finish(std::ofstream& out, const std::string& path) {
  out.flush();
  if (!out) throw OutputError("writing " + path + " failed");
}

// Names with a comma or a quote are quoted, as RFC 4180 asks.
std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

void writeMatrixCsv(const std::string& path, const Mat& m, const std::vector<std::string>& rows,
                    const std::vector<std::string>& cols) {
  std::ofstream out = openFile(path);
  out << "row";
  for (const std::string& c : cols) out << "," << csvField(c);
  out << "\n";
  for (int i = 0; i < m.rows(); ++i) {
    out << csvField(rows[static_cast<std::size_t>(i)]);
    for (int j = 0; j < m.cols(); ++j) out << "," << number(m(i, j));
    out << "\n";
  }
  finish(out, path);
}

// One matrix of a MATLAB level-4 MAT-file: five int32 (type 0000: little-endian IEEE
// doubles, full, real; rows; columns; no imaginary part; name length with its NUL), the
// name, the values column by column.
void writeMat4(std::ofstream& out, const std::string& name, const Mat& m) {
  const std::int32_t header[5] = {0, static_cast<std::int32_t>(m.rows()), static_cast<std::int32_t>(m.cols()), 0,
                                  static_cast<std::int32_t>(name.size() + 1)};
  out.write(reinterpret_cast<const char*>(header), sizeof header);
  out.write(name.c_str(), static_cast<std::streamsize>(name.size() + 1));
  out.write(reinterpret_cast<const char*>(m.data()), static_cast<std::streamsize>(sizeof(double) * m.size()));
}

}  // namespace

void writeLinearModel(const std::string& dir, const LinearModel& lin) {
  writeMatrixCsv(dir + "/A.csv", lin.A, lin.stateNames, lin.stateNames);
  writeMatrixCsv(dir + "/B.csv", lin.B, lin.stateNames, lin.inputNames);
  writeMatrixCsv(dir + "/C.csv", lin.C, lin.outputNames, lin.stateNames);
  writeMatrixCsv(dir + "/D.csv", lin.D, lin.outputNames, lin.inputNames);
  const std::string statesPath = dir + "/states.csv";
  std::ofstream states = openFile(statesPath);
  states << "index,name,unit,value,step\n";
  for (int i = 0; i < lin.numStates(); ++i)
    states << i + 1 << "," << csvField(lin.stateNames[static_cast<std::size_t>(i)]) << ","
           << csvField(lin.stateUnits[static_cast<std::size_t>(i)]) << "," << number(lin.x0[i]) << ","
           << number(lin.stateSteps[i]) << "\n";
  finish(states, statesPath);
  const std::string matPath = dir + "/linear.mat";
  std::ofstream mat = openFile(matPath, true);
  writeMat4(mat, "A", lin.A);
  writeMat4(mat, "B", lin.B);
  writeMat4(mat, "C", lin.C);
  writeMat4(mat, "D", lin.D);
  writeMat4(mat, "x0", lin.x0);
  writeMat4(mat, "u0", lin.u0);
  writeMat4(mat, "y0", lin.y0);
  finish(mat, matPath);
}

void writeModes(const std::string& dir, const LinearModel& lin, const std::vector<Mode>& modes) {
  const std::string path = dir + "/modes.csv";
  std::ofstream out = openFile(path);
  out << "mode,natural_frequency_hz,damped_frequency_hz,damping_ratio,real_1_per_s,imag_1_per_s,kind,dominant\n";
  for (std::size_t k = 0; k < modes.size(); ++k) {
    const Mode& m = modes[k];
    out << k + 1 << "," << number(m.naturalFrequencyHz) << "," << number(m.dampedFrequencyHz) << ","
        << number(m.dampingRatio) << "," << number(m.eigenvalue.real()) << "," << number(m.eigenvalue.imag()) << ","
        << (m.neutral ? "neutral" : m.oscillatory ? "oscillatory" : "real") << "," << csvField(m.dominant()) << "\n";
  }
  finish(out, path);
  const std::string shapesPath = dir + "/mode_shapes.csv";
  std::ofstream shapes = openFile(shapesPath);
  shapes << "coordinate";
  for (std::size_t k = 0; k < modes.size(); ++k) shapes << ",mode" << k + 1 << "_magnitude,mode" << k + 1 << "_phase_deg";
  shapes << "\n";
  for (std::size_t i = 0; i < lin.coordinates.size(); ++i) {
    shapes << csvField(lin.coordinates[i].name);
    for (const Mode& m : modes) {
      const std::complex<double> c = m.shape.size() ? m.shape[static_cast<int>(i)] : 0.0;
      shapes << "," << number(std::abs(c)) << "," << number(std::arg(c) * 180 / M_PI);
    }
    shapes << "\n";
  }
  finish(shapes, shapesPath);
}

void writeFrequencyResponse(const std::string& path, const LinearModel& lin, const std::vector<double>& frequenciesHz) {
  std::vector<std::vector<std::complex<double>>> responses;
  std::ofstream out = openFile(path);
  out << "frequency_hz";
  for (int i = 0; i < lin.numInputs(); ++i)
    for (int o = 0; o < lin.numOutputs(); ++o) {
      const std::string pair = lin.outputNames[static_cast<std::size_t>(o)] + "/" + lin.inputNames[static_cast<std::size_t>(i)];
      out << "," << csvField(pair + " magnitude") << "," << csvField(pair + " magnitude_db") << ","
          << csvField(pair + " phase_deg");
      responses.push_back(frequencyResponse(lin, i, o, frequenciesHz));
    }
  out << "\n";
  std::vector<double> phase(responses.size(), 0.0);
  for (std::size_t k = 0; k < frequenciesHz.size(); ++k) {
    out << number(frequenciesHz[k]);
    for (std::size_t r = 0; r < responses.size(); ++r) {
      const std::complex<double> h = responses[r][k];
      double p = std::arg(h) * 180 / M_PI;  // unwrapped: within 180 deg of the previous frequency's
      if (k > 0) p += 360 * std::round((phase[r] - p) / 360);
      phase[r] = p;
      out << "," << number(std::abs(h)) << "," << number(20 * std::log10(std::abs(h))) << "," << number(p);
    }
    out << "\n";
  }
  finish(out, path);
}

}  // namespace odyn
