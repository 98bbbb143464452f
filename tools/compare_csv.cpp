// odyn_compare: compares named channels of an odyn result CSV with a reference CSV, row by
// row at matching times, each channel with its own absolute tolerance.
//   odyn_compare RESULT.csv REFERENCE.csv channel=tolerance [channel=tolerance ...]
// Exit 0 when every reference row is matched and within tolerance, 1 otherwise.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {
struct Table {
  std::vector<std::string> names, units;
  std::vector<std::vector<double>> rows;
};

Table read(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw std::runtime_error("cannot open " + path);
  Table t;
  std::string line;
  std::getline(f, line);
  std::stringstream h(line);
  for (std::string c; std::getline(h, c, ',');) {
    const std::size_t open = c.find(" [");
    t.names.push_back(c.substr(0, open));
    t.units.push_back(open == std::string::npos ? "" : c.substr(open + 2, c.size() - open - 3));
  }
  while (std::getline(f, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::stringstream r(line);
    std::vector<double> row;
    for (std::string c; std::getline(r, c, ',');) row.push_back(std::stod(c));
    t.rows.push_back(row);
  }
  return t;
}

int column(const Table& t, const std::string& name, const std::string& file) {
  for (std::size_t k = 0; k < t.names.size(); ++k)
    if (t.names[k] == name) return static_cast<int>(k);
  throw std::runtime_error(file + ": no channel '" + name + "'");
}
}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) {
    std::cerr << "usage: odyn_compare RESULT.csv REFERENCE.csv channel=tolerance ...\n";
    return 2;
  }
  try {
    const Table res = read(argv[1]), ref = read(argv[2]);
    const int tRes = column(res, "time", argv[1]), tRef = column(ref, "time", argv[2]);
    int failures = 0, checked = 0;
    for (int a = 3; a < argc; ++a) {
      const std::string spec = argv[a];
      const auto eq = spec.find('=');
      const std::string ch = spec.substr(0, eq);
      const double tol = std::stod(spec.substr(eq + 1));
      const int cRes = column(res, ch, argv[1]), cRef = column(ref, ch, argv[2]);
      // A value in another unit is another value: never compare rad with deg.
      if (res.units[static_cast<std::size_t>(cRes)] != ref.units[static_cast<std::size_t>(cRef)])
        throw std::runtime_error(ch + ": unit [" + res.units[static_cast<std::size_t>(cRes)] + "] in the result, [" +
                                 ref.units[static_cast<std::size_t>(cRef)] + "] in the reference");
      double worst = 0;
      for (const auto& rr : ref.rows) {
        const std::vector<double>* hit = nullptr;
        for (const auto& x : res.rows)
          if (std::abs(x[static_cast<std::size_t>(tRes)] - rr[static_cast<std::size_t>(tRef)]) < 1e-9) hit = &x;
        if (!hit) {
          std::cerr << "no result row at t = " << rr[static_cast<std::size_t>(tRef)] << "\n";
          ++failures;
          continue;
        }
        const double d = std::abs((*hit)[static_cast<std::size_t>(cRes)] - rr[static_cast<std::size_t>(cRef)]);
        worst = std::max(worst, d);
        ++checked;
        if (!(d <= tol)) {
          std::fprintf(stderr, "%s at t = %g: %.12g vs reference %.12g (|diff| %.3g > %.3g)\n", ch.c_str(),
                       rr[static_cast<std::size_t>(tRef)], (*hit)[static_cast<std::size_t>(cRes)],
                       rr[static_cast<std::size_t>(cRef)], d, tol);
          ++failures;
        }
      }
      std::printf("%-20s worst |diff| %.3g (tolerance %.3g)\n", ch.c_str(), worst, tol);
    }
    std::printf("%d values compared, %d outside tolerance\n", checked, failures);
    return failures == 0 && checked > 0 ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "odyn_compare: " << e.what() << "\n";
    return 2;
  }
}
