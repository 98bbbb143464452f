#include "odyn/io/HtmlReport.h"

#include "odyn/core/MarkupEscape.h"

#include <fnmatch.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "odyn/core/Error.h"
#include "odyn/io/SvgPlot.h"

namespace odyn {

namespace {

using json = nlohmann::json;

std::string base64(const std::string& bytes) {
  static const char* const digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4 + bytes.size() / 57 + 1);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
    unsigned v = 0;
    for (std::size_t k = 0; k < 3; ++k) v = v << 8 | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0u);
    for (std::size_t k = 0; k < 4; ++k) out += k <= n ? digits[(v >> (18 - 6 * k)) & 63] : '=';
    if ((i / 3 + 1) % 19 == 0) out += '\n';  // 76 characters a line
  }
  return out;
}

const char* const kStyle = R"css(
  body { font-family: sans-serif; margin: 16px 24px; color: #222; background: #fafbfc; }
  h1 { font-size: 20px; } h2 { font-size: 17px; margin-top: 28px; border-bottom: 1px solid #ccd; }
  table.summary { border-collapse: collapse; font-size: 13px; margin: 8px 0; }
  table.summary td { border: 1px solid #dde; padding: 3px 8px; vertical-align: top; }
  table.summary td:first-child { color: #555; white-space: nowrap; }
  .ok { color: #1e7b34; font-weight: bold; } .bad { color: #b00020; font-weight: bold; }
  .warning { color: #8a5a00; } .note { color: #555; font-style: italic; }
  canvas.odyn-view { width: 800px; height: 450px; border: 1px solid #ccd; display: block; background: #fff; }
  .plots { display: flex; flex-wrap: wrap; gap: 8px; } .plot { background: #fff; border: 1px solid #e0e3e8; }
  code { font-size: 12px; }
)css";

std::string row(const std::string& key, const std::string& valueHtml) {
  return "<tr><td>" + markupEscaped(key) + "</td><td>" + valueHtml + "</td></tr>\n";
}

// A summary value as text: numbers to 4 significant digits, whole numbers whole.
std::string text(const json& j) {
  if (j.is_string()) return j.get<std::string>();
  if (j.is_null()) return "-";
  if (j.is_number_float()) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4g", j.get<double>());
    return buf;
  }
  return j.dump();
}

std::string listHtml(const json& list, const char* cssClass) {
  if (!list.is_array() || list.empty()) return "none";
  std::string s;
  for (const json& w : list) s += "<div class=\"" + std::string(cssClass) + "\">" + markupEscaped(text(w)) + "</div>";
  return s;
}

// The run summary as a table: what ran, how it ended, how fast, what to be careful about.
std::string summaryTable(const std::string& path) {
  if (path.empty()) return "<p class=\"note\">No run summary beside the results.</p>\n";
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, 0, "cannot open the run summary");
  json j;
  try {
    j = json::parse(in);
  } catch (const json::exception& e) {
    throw InputError(path, 0, 0, std::string("not a run summary: ") + e.what());
  }
  const bool completed = j.value("completed", false), interrupted = j.value("interrupted", false);
  std::string s = "<table class=\"summary\">\n";
  s += row("result", std::string("<span class=\"") + (completed ? "ok\">completed" : interrupted ? "bad\">interrupted" : "bad\">stopped") +
                         "</span> at t = " + markupEscaped(text(j.value("t_reached", json()))) + " s: " + markupEscaped(text(j.value("termination", json()))));
  s += row("model", markupEscaped(text(j.value("model", json()))) + " (" + markupEscaped(text(j.value("model_file", json()))) + ")");
  s += row("overrides", markupEscaped(j.contains("overrides") && !j["overrides"].empty() ? j["overrides"].dump() : "none"));
  const json settings = j.value("settings", json::object());
  s += row("integrator", markupEscaped(text(j.value("integrator", json()))) + ", rtol " + markupEscaped(text(settings.value("rtol", json()))) +
                             ", atol " + markupEscaped(text(settings.value("atol", json()))));
  const json stats = j.value("statistics", json::object());
  s += row("cost", markupEscaped(text(stats.value("steps", json()))) + " steps, " + markupEscaped(text(j.value("wall_seconds", json()))) +
                       " s wall, real-time factor " + markupEscaped(text(j.value("real_time_factor", json()))));
  s += row("events", std::to_string(j.value("events", json::array()).size()));
  s += row("warnings", listHtml(j.value("warnings", json::array()), "warning"));
  s += row("model warnings", listHtml(j.value("model_warnings", json::array()), "warning"));
  s += row("odyn", markupEscaped(text(j.value("odyn_version", json()))) + " (" + markupEscaped(text(j.value("git_revision", json()))) + ")");
  s += row("command", "<code>" + markupEscaped(text(j.value("command_line", json()))) + "</code>");
  return s + "</table>\n";
}

// The ids of run k's canvas and data: odyn-view, odyn-view-2, ... (the first as the player's
// contract names it).
std::string viewSuffix(std::size_t k) {
  std::string s;
  if (k > 0) s.append("-").append(std::to_string(k + 1));
  return s;
}

std::string runSection(const ReportRun& run, std::size_t index, const std::vector<std::string>& patterns) {
  const std::string suffix = viewSuffix(index);
  std::string s = "<section>\n<h2>" + markupEscaped(run.title) + "</h2>\n" + summaryTable(run.summaryPath);
  if (!run.glb.empty()) {
    s += "<canvas id=\"odyn-view" + suffix + "\" class=\"odyn-view\" width=\"800\" height=\"450\"></canvas>\n";
    s += "<script type=\"application/octet-stream\" id=\"odyn-glb" + suffix + "\">\n" + base64(run.glb) + "</script>\n";
  } else {
    s += "<p class=\"note\">No animation: " + markupEscaped(run.animationNote) + "</p>\n";
  }
  const std::size_t time = run.results.find("time");
  if (time == ResultTable::npos) throw InputError(run.resultsPath, 1, 0, "no 'time' column");
  s += "<p>" + std::to_string(run.results.rows()) + " rows of " + std::to_string(run.results.names.size()) + " channels from <code>" +
       markupEscaped(run.resultsPath) + "</code>.</p>\n<div class=\"plots\">\n";
  for (const std::size_t k : reportChannels(run.results, patterns))
    s += svgPlot(run.results.columns[time], run.results.columns[k], run.results.names[k], run.results.units[k]) + "\n";
  return s + "</div>\n</section>\n";
}

}  // namespace

std::vector<std::size_t> reportChannels(const ResultTable& t, const std::vector<std::string>& patterns) {
  std::vector<std::size_t> out;
  const auto add = [&](std::size_t k) {
    if (t.names[k] != "time" && std::find(out.begin(), out.end(), k) == out.end()) out.push_back(k);
  };
  for (const std::string& p : patterns) {
    const std::size_t before = out.size();
    bool any = false;
    for (std::size_t k = 0; k < t.names.size(); ++k)
      if (fnmatch(p.c_str(), t.names[k].c_str(), 0) == 0) any = true, add(k);
    if (!any && out.size() == before) throw std::invalid_argument("--channels: '" + p + "' matches no channel");
  }
  if (!patterns.empty()) return out;
  for (const char* name : {"vehicle.speed", "vehicle.ax", "vehicle.ay", "vehicle.yaw_rate", "vehicle.roll", "vehicle.pitch",
                           "vehicle.slip_angle", "engine.speed_rpm", "engine.torque"})
    if (const std::size_t k = t.find(name); k != ResultTable::npos) add(k);
  // Then joint coordinates, then any channel, skipping those that stay constant.
  const auto varies = [&](std::size_t k) {
    const auto [lo, hi] = std::minmax_element(t.columns[k].begin(), t.columns[k].end());
    return lo != t.columns[k].end() && *hi > *lo;
  };
  const auto endsWith = [](const std::string& n, const std::string& tail) {
    return n.size() > tail.size() && n.compare(n.size() - tail.size(), tail.size(), tail) == 0;
  };
  for (std::size_t k = 0; k < t.names.size() && out.size() < 6; ++k)
    if ((endsWith(t.names[k], ".angle") || endsWith(t.names[k], ".travel")) && varies(k)) add(k);
  for (std::size_t k = 0; k < t.names.size() && out.size() < 6; ++k)
    if (varies(k)) add(k);
  return out;
}

void writeHtmlReport(const std::string& path, const std::vector<ReportRun>& runs, const std::vector<std::string>& patterns,
                     const std::string& generator) {
  std::ostringstream page;
  page << "<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>odyn report</title>\n<style>" << kStyle
       << "</style></head>\n<body>\n<h1>odyn report</h1>\n<p class=\"note\">" << markupEscaped(generator) << ", " << runs.size()
       << " run(s). Angles in rad, rates in rad/s (docs/results.md).</p>\n";
  bool anyAnimation = false;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    page << runSection(runs[i], i, patterns);
    anyAnimation = anyAnimation || !runs[i].glb.empty();
  }
  if (anyAnimation) {
    page << "<script>\n" << reportPlayerScript() << "\n</script>\n<script>\n";
    for (std::size_t i = 0; i < runs.size(); ++i) {
      if (runs[i].glb.empty()) continue;
      const std::string suffix = viewSuffix(i);
      page << "odynPlayer(document.getElementById('odyn-view" << suffix << "'), odynBase64ToArrayBuffer(document.getElementById('odyn-glb"
           << suffix << "').textContent));\n";
    }
    page << "</script>\n";
  }
  page << "</body></html>\n";
  std::ofstream out(path, std::ios::binary);
  if (!out) throw OutputError("cannot write the report '" + path + "'");
  out << page.str();
  out.close();
  if (!out) throw OutputError("writing the report '" + path + "' failed");
}

}  // namespace odyn
