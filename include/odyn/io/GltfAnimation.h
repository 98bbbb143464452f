#pragma once
// The motion of a run as a glTF 2.0 binary (.glb): every moving body a node with its shapes
// as meshes, its position and orientation at each output row as an animation (linear
// translation, spherical-linear rotation). Viewers (Blender, three.js, the report page) play
// it as recorded; nothing in it feeds back into the run. Conventions: metres, the model's
// z up turned to glTF's y up by the root node "odyn_world" (docs/results.md).
#include <string>
#include <vector>

#include "odyn/integrators/Integrator.h"
#include "odyn/multibody/VisualShape.h"
#include "odyn/system/Model.h"

namespace odyn {

/// Poses of the model's moving bodies (model order), one frame per output row.
struct PoseHistory {
  std::vector<double> times;
  std::vector<std::vector<Vec3>> positions;     ///< [frame][moving body], global
  std::vector<std::vector<Quat>> orientations;  ///< [frame][moving body], Euler parameters
  std::size_t frames() const { return times.size(); }
};

/// An OutputSink that keeps every row's body poses (7 numbers per body and row).
class PoseRecorder final : public OutputSink {
 public:
  explicit PoseRecorder(const Model& model) : model_(model) {}
  void output(const State& state, DynamicSystem& system) override;
  const PoseHistory& history() const { return history_; }

 private:
  const Model& model_;
  PoseHistory history_;
};

/// The poses in a results CSV written by odyn (columns <body>.x, .y, .z and, for a rigid
/// body, .e0 to .e3). Throws InputError naming the file, and the line or the missing column.
PoseHistory readPoseHistory(const std::string& csvPath, const Model& model);

/// Each moving body's shapes (model order): its own, then those elements draw on it
/// (Force::visualShapes); a body with none is drawn as rods from its centre of mass to
/// its markers and a ball at the centre, sized from the model's extent.
std::vector<std::vector<VisualShape>> drawnShapes(const Model& model);

/// Writes the .glb. Throws OutputError when the file cannot be written, Error when the
/// history is empty or holds non-finite values.
void writeGltfAnimation(const std::string& path, const Model& model, const PoseHistory& history,
                        const std::string& generator);

}  // namespace odyn
