#include "odyn/io/SvgPlot.h"

#include "odyn/core/MarkupEscape.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace odyn {

std::vector<double> niceTicks(double lo, double hi, int count) {
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) return {lo};
  const double raw = (hi - lo) / std::max(1, count);
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  double step = decade;
  for (const double m : {1.0, 2.0, 5.0, 10.0})
    if (m * decade >= raw) {
      step = m * decade;
      break;
    }
  std::vector<double> ticks;
  for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + 1e-9 * step; v += step)
    ticks.push_back(std::abs(v) < 1e-12 * step ? 0.0 : v);
  return ticks;
}

namespace {

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

std::string px(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

// The polyline segments (split at non-finite values) in pixel coordinates, each pixel
// column reduced to its first, lowest, highest and last point.
std::vector<std::vector<std::pair<double, double>>> pixelSegments(const std::vector<double>& t, const std::vector<double>& y,
                                                                  double t0, double t1, double y0, double y1, double left,
                                                                  double top, double w, double h) {
  std::vector<std::vector<std::pair<double, double>>> segments(1);
  const auto X = [&](double v) { return left + w * (v - t0) / (t1 - t0); };
  const auto Y = [&](double v) { return top + h - h * (v - y0) / (y1 - y0); };
  long column = std::numeric_limits<long>::min();
  std::vector<std::pair<double, double>> bucket;
  const auto flush = [&] {
    if (bucket.empty()) return;
    const auto [lo, hi] = std::minmax_element(bucket.begin(), bucket.end(), [](auto& a, auto& b) { return a.second < b.second; });
    std::vector<std::pair<double, double>> keep = {bucket.front()};
    for (const auto& p : {*lo, *hi, bucket.back()})
      if (p != keep.back()) keep.push_back(p);
    segments.back().insert(segments.back().end(), keep.begin(), keep.end());
    bucket.clear();
  };
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (!std::isfinite(t[k]) || !std::isfinite(y[k])) {
      flush();
      if (!segments.back().empty()) segments.emplace_back();
      continue;
    }
    const double x = X(t[k]);
    const long c = std::lround(std::floor(x));
    if (c != column) flush(), column = c;
    bucket.emplace_back(x, Y(y[k]));
  }
  flush();
  return segments;
}

}  // namespace

std::string svgPlot(const std::vector<double>& t, const std::vector<double>& y, const std::string& name, const std::string& unit,
                    const SvgPlotStyle& style) {
  const double left = 62, right = 14, top = 26, bottom = 36;
  const double w = style.width - left - right, h = style.height - top - bottom;
  double t0 = std::numeric_limits<double>::infinity(), t1 = -t0, y0 = t0, y1 = -t0;
  for (std::size_t k = 0; k < std::min(t.size(), y.size()); ++k)
    if (std::isfinite(t[k]) && std::isfinite(y[k])) t0 = std::min(t0, t[k]), t1 = std::max(t1, t[k]), y0 = std::min(y0, y[k]), y1 = std::max(y1, y[k]);
  const bool empty = !(t1 >= t0);
  if (empty) t0 = 0, t1 = 1, y0 = -1, y1 = 1;
  if (!(t1 > t0)) t1 = t0 + 1;
  if (!(y1 - y0 > 1e-12 * std::max(std::abs(y0), std::abs(y1)))) {  // a constant: a band around it
    const double pad = std::max(std::abs(y0) * 0.05, 1e-9);
    y0 -= pad, y1 += pad;
  } else {
    const double pad = 0.05 * (y1 - y0);
    y0 -= pad, y1 += pad;
  }
  std::string s = "<svg class=\"plot\" xmlns=\"http://www.w3.org/2000/svg\" width=\"" + std::to_string(style.width) + "\" height=\"" +
                  std::to_string(style.height) + "\" viewBox=\"0 0 " + std::to_string(style.width) + " " + std::to_string(style.height) +
                  "\" role=\"img\"><title>" + markupEscaped(name) + "</title>";
  s += "<text x=\"" + px(left) + "\" y=\"16\" font-size=\"12\" font-weight=\"bold\">" + markupEscaped(name) + (unit.empty() ? "" : " [" + markupEscaped(unit) + "]") + "</text>";
  s += "<rect x=\"" + px(left) + "\" y=\"" + px(top) + "\" width=\"" + px(w) + "\" height=\"" + px(h) + "\" fill=\"#fff\" stroke=\"#999\"/>";
  for (const double v : niceTicks(y0, y1, 5)) {
    const double py = top + h - h * (v - y0) / (y1 - y0);
    s += "<line x1=\"" + px(left) + "\" x2=\"" + px(left + w) + "\" y1=\"" + px(py) + "\" y2=\"" + px(py) + "\" stroke=\"#e3e6ea\"/>";
    s += "<text x=\"" + px(left - 4) + "\" y=\"" + px(py + 4) + "\" font-size=\"10\" text-anchor=\"end\">" + number(v) + "</text>";
  }
  for (const double v : niceTicks(t0, t1, 6)) {
    const double pxv = left + w * (v - t0) / (t1 - t0);
    s += "<line x1=\"" + px(pxv) + "\" x2=\"" + px(pxv) + "\" y1=\"" + px(top) + "\" y2=\"" + px(top + h) + "\" stroke=\"#e3e6ea\"/>";
    s += "<text x=\"" + px(pxv) + "\" y=\"" + px(top + h + 14) + "\" font-size=\"10\" text-anchor=\"middle\">" + number(v) + "</text>";
  }
  s += "<text x=\"" + px(left + w / 2) + "\" y=\"" + px(style.height - 4.0) + "\" font-size=\"11\" text-anchor=\"middle\">time [s]</text>";
  if (empty) s += "<text x=\"" + px(left + w / 2) + "\" y=\"" + px(top + h / 2) + "\" font-size=\"12\" text-anchor=\"middle\">no finite values</text>";
  else
    for (const auto& seg : pixelSegments(t, y, t0, t1, y0, y1, left, top, w, h)) {
      if (seg.empty()) continue;
      s += "<polyline fill=\"none\" stroke=\"" + style.color + "\" stroke-width=\"1.5\" points=\"";
      for (const auto& [x, py] : seg) s += px(x) + "," + px(py) + " ";
      s.back() = '"';
      s += "/>";
    }
  return s + "</svg>";
}

}  // namespace odyn
