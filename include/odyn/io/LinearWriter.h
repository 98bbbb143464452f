#pragma once
// Files of a linearization (docs/linear.md, "Files"): the matrices as CSV (a header of
// column names, each row led by its name) and as a MATLAB level-4 MAT-file, the states,
// the modes and their shapes, and the frequency responses. Throws OutputError naming the
// file that could not be written.
#include <string>
#include <vector>

#include "odyn/linear/LinearModel.h"
#include "odyn/linear/Modes.h"

namespace odyn {

/// dir/A.csv, B.csv, C.csv, D.csv, states.csv and dir/linear.mat (A, B, C, D, x0, u0, y0).
void writeLinearModel(const std::string& dir, const LinearModel& lin);
/// dir/modes.csv (one row per mode) and dir/mode_shapes.csv (each mode's rates of the
/// physical coordinates, magnitude and phase).
void writeModes(const std::string& dir, const LinearModel& lin, const std::vector<Mode>& modes);
/// path: frequency (Hz), then magnitude, magnitude in dB and unwrapped phase (deg) of every
/// output for every input.
void writeFrequencyResponse(const std::string& path, const LinearModel& lin, const std::vector<double>& frequenciesHz);

}  // namespace odyn
