#pragma once
// One channel over time as an inline SVG figure, for the HTML report: no plotting library,
// no script, readable offline.
#include <string>
#include <vector>

namespace odyn {

struct SvgPlotStyle {
  int width = 440, height = 230;  ///< px
  std::string color = "#c0392b";
};

/// y(t) with axes, ticks at 1-2-5 steps and the channel's name and unit. Long series are
/// reduced to the minimum and maximum of each pixel column, so peaks survive; non-finite
/// values break the line. t and y have the same length.
std::string svgPlot(const std::vector<double>& t, const std::vector<double>& y, const std::string& name, const std::string& unit,
                    const SvgPlotStyle& style = {});

/// Ticks at 1, 2 or 5 times a power of ten covering [lo, hi], about `count` of them.
std::vector<double> niceTicks(double lo, double hi, int count);

}  // namespace odyn
