#pragma once
// `odyn report`: one self-contained HTML page per results folder, with each run's summary,
// plots of its channels and its animation (docs/results.md). Nothing is fetched when the
// page is opened: the plots are inline SVG, the animation's GLB is inline base64, played by
// src/io/report/player.js, also inline.
#include <string>
#include <vector>

#include "odyn/io/ResultTable.h"

namespace odyn {

/// One run of the page.
struct ReportRun {
  std::string title;          ///< the results' file stem
  std::string summaryPath;    ///< its <stem>_summary.json ("" for none)
  std::string resultsPath;    ///< the CSV the plots come from
  ResultTable results;
  std::string glb;            ///< the animation's bytes ("" for none)
  std::string animationNote;  ///< why there is no animation
};

/// The channels a report plots: those matching the globs, else a default set (vehicle
/// speed, accelerations and attitude, engine speed and torque where the model has them,
/// filled up to six with the file's first channels). Never time; indices into t.
std::vector<std::size_t> reportChannels(const ResultTable& t, const std::vector<std::string>& patterns);

/// Writes the page. Throws OutputError when the file cannot be written, InputError when a
/// summary cannot be read, std::invalid_argument when a pattern matches no channel.
void writeHtmlReport(const std::string& path, const std::vector<ReportRun>& runs, const std::vector<std::string>& patterns,
                     const std::string& generator);

/// The player script of the page (src/io/report/player.js, compiled in).
const char* reportPlayerScript();

}  // namespace odyn
