// The HTML report's pieces: results read back, tick choice, the SVG plot's reduction of long
// series (peaks kept), escaping of names, and the page for a run.
#include "odyn/io/HtmlReport.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "odyn/core/Error.h"
#include "odyn/io/ResultTable.h"
#include "odyn/io/SvgPlot.h"

namespace odyn {
namespace {

std::string tempFile(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "odyn_report_" + name;
  std::ofstream(path) << text;
  return path;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// The points="..." texts of an SVG's polylines. (No std::regex: GCC 12's -O2 with the
// sanitizers warns inside it.)
std::vector<std::string> polylines(const std::string& svg) {
  std::vector<std::string> out;
  for (std::size_t at = svg.find("<polyline"); at != std::string::npos; at = svg.find("<polyline", at + 1)) {
    const std::size_t from = svg.find("points=\"", at) + 8, to = svg.find('"', from);
    out.push_back(svg.substr(from, to - from));
  }
  return out;
}

// The (x, y) pairs of every polyline of an SVG.
std::vector<std::pair<double, double>> polylinePoints(const std::string& svg) {
  std::vector<std::pair<double, double>> out;
  for (const std::string& text : polylines(svg)) {
    std::istringstream pts(text);
    double x, y;
    char comma;
    while (pts >> x >> comma >> y) out.emplace_back(x, y);
  }
  return out;
}

}  // namespace

TEST(ResultTable, ReadsNamesUnitsAndColumns) {
  const ResultTable t = readResultCsv(tempFile("ok.csv", "time [s],arm.angle [rad],count\n0,1.5,3\n0.5,-2e-3,4\n"));
  ASSERT_EQ(t.names, (std::vector<std::string>{"time", "arm.angle", "count"}));
  EXPECT_EQ(t.units, (std::vector<std::string>{"s", "rad", ""}));
  ASSERT_EQ(t.rows(), 2u);
  EXPECT_EQ(t.columns[1][1], -2e-3);
  EXPECT_EQ(t.find("count"), 2u);
  EXPECT_EQ(t.find("nothing"), ResultTable::npos);
}

TEST(ResultTable, ABadRowIsAnErrorNamingItsLine) {
  const std::string path = tempFile("bad.csv", "time [s],x [m]\n0,1\n0.5\n");
  try {
    readResultCsv(path);
    FAIL() << "a short row was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_NE(std::string(e.what()).find("row has 1 values, the header 2"), std::string::npos) << e.what();
  }
  EXPECT_THROW(readResultCsv(tempFile("nan.csv", "time [s],x [m]\n0,abc\n")), InputError);
}

TEST(SvgPlot, TicksAreOneTwoFiveStepsCoveringTheRange) {
  const std::vector<double> t = niceTicks(0, 1, 5);
  ASSERT_EQ(t.size(), 6u);
  for (std::size_t k = 0; k < t.size(); ++k) EXPECT_NEAR(t[k], 0.2 * static_cast<double>(k), 1e-12);
  const std::vector<double> u = niceTicks(-0.013, 0.048, 5);  // raw step 0.0122: rounded up to 0.02
  for (std::size_t k = 1; k < u.size(); ++k) EXPECT_NEAR(u[k] - u[k - 1], 0.02, 1e-12);
  EXPECT_GE(u.front(), -0.013);
  EXPECT_LE(u.back(), 0.048);
}

TEST(SvgPlot, ALongSeriesIsReducedPerPixelColumnAndKeepsItsPeak) {
  // 200000 samples of a sine with one spike of 3 at t = 0.123: the drawn line has a few
  // points per pixel column, and the spike is its highest point (smallest y on screen).
  std::vector<double> t(200000), y(200000);
  std::size_t spike = 0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    t[k] = static_cast<double>(k) / static_cast<double>(t.size() - 1);
    y[k] = std::sin(40 * t[k]);
    if (spike == 0 && t[k] >= 0.123) spike = k, y[k] = 3.0;
  }
  SvgPlotStyle style;
  const std::string svg = svgPlot(t, y, "x", "m", style);
  const auto pts = polylinePoints(svg);
  EXPECT_LE(pts.size(), 4u * static_cast<std::size_t>(style.width));
  EXPECT_GE(pts.size(), static_cast<std::size_t>(style.width) / 2);
  const auto top = std::min_element(pts.begin(), pts.end(), [](auto& a, auto& b) { return a.second < b.second; });
  const double left = 62, w = style.width - 62 - 14;  // the plot area of svgPlot
  EXPECT_NEAR((top->first - left) / w, 0.123, 2.0 / w);
}

TEST(SvgPlot, NonFiniteValuesBreakTheLineAndNamesAreEscaped) {
  const std::string svg = svgPlot({0, 1, 2, 3, 4}, {0, 1, NAN, 1, 0}, "a<b>&\"c\"", "m/s");
  EXPECT_EQ(std::count(svg.begin(), svg.end(), '<') - std::count(svg.begin(), svg.end(), '>'), 0);
  EXPECT_NE(svg.find("a&lt;b&gt;&amp;&quot;c&quot;"), std::string::npos);
  EXPECT_EQ(polylines(svg).size(), 2u);
  EXPECT_EQ(svg.find("nan"), std::string::npos);
}

TEST(HtmlReport, APageHoldsTheSummaryThePlotsAndThePlayerWithNamesEscaped) {
  ReportRun run;
  run.title = "run</script><b>";
  run.resultsPath = tempFile("page.csv", "time [s],vehicle.speed [m/s],w [rad/s]\n0,0,1\n1,2,1\n");
  run.results = readResultCsv(run.resultsPath);
  run.summaryPath = tempFile("page_summary.json",
                             R"({"completed": false, "interrupted": true, "t_reached": 0.5, "termination": "interrupted by SIGTERM",
                                 "model": "tab\tquote\"slash/é", "warnings": ["w <1>"]})");
  run.glb = std::string("glTF\x02\0\0\0", 8);
  const std::string page = tempFile("page.html", "");
  writeHtmlReport(page, {run}, {}, "odyn test");
  const std::string html = slurp(page);
  EXPECT_EQ(html.find("</script><b>"), std::string::npos) << "a name was not escaped";
  EXPECT_NE(html.find("run&lt;/script&gt;&lt;b&gt;"), std::string::npos);
  EXPECT_NE(html.find("interrupted</span>"), std::string::npos);
  EXPECT_NE(html.find("w &lt;1&gt;"), std::string::npos);
  EXPECT_NE(html.find("<title>vehicle.speed</title>"), std::string::npos);
  EXPECT_EQ(html.find("<title>w</title>"), std::string::npos) << "a constant channel was plotted by default";
  EXPECT_NE(html.find("Z2xURgIAAAA="), std::string::npos) << "the GLB is not inline as base64";
  EXPECT_NE(html.find("function odynPlayer"), std::string::npos) << "the player script is not inline";
  EXPECT_THROW(writeHtmlReport(page, {run}, {"nothing*"}, "odyn test"), std::invalid_argument);
}

}  // namespace odyn
