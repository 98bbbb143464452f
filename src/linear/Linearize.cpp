#include "odyn/linear/Linearize.h"

#include <Eigen/LU>
#include <Eigen/QR>
#include <algorithm>
#include <cstdio>
#include <cmath>
#include <limits>

#include "../integrators/CoordinatePartition.h"
#include "../integrators/PartitionedOde.h"
#include "odyn/core/Error.h"
#include "odyn/integrators/Integrator.h"
#include "odyn/system/Channels.h"
#include "odyn/system/DynamicSystem.h"

namespace odyn {
namespace {

using Inputs = std::map<std::string, std::shared_ptr<ExternalInput>>;

// One evaluation of the partitioned ODE: the projected full state y = [q; qdot; z], the
// body velocities, the rates and the chosen output channels there.
struct Sample {
  Vec y, v, f, out;
};

// The linearization's working set: one DynamicSystem, partition and ODE of its own, so that
// nothing of an earlier computation (a factorization, a cache) enters the matrices and two
// linearizations of one state agree bitwise.
class Linearizer {
 public:
  Linearizer(const Model& model, const State& s, const Inputs& inputs, const LinearizationOptions& o)
      : model_(model), op_(s), opt_(o), sys_(model, LinearAlgebra::Sparse), part_(sys_, stats_),
        ode_(sys_, part_, stats_), channels_(model), nq_(model.numCoordinates()), nz_(sys_.nz()) {
    selectInputs(inputs);
    selectOutputs();
  }

  LinearModel run() {
    LinearModel lin;
    lin.time = op_.t;
    startAtOperatingPoint();
    chooseChart();
    differentiate(lin);
    describe(lin);
    return lin;
  }

 private:
  void selectInputs(const Inputs& inputs) {
    std::vector<std::string> names = opt_.inputs;
    if (names.empty())
      for (const auto& [name, input] : inputs) names.push_back(name);
    for (const std::string& name : names) {
      auto it = inputs.find(name);
      if (it == inputs.end()) {
        std::string known;
        for (const auto& [k, v] : inputs) known += (known.empty() ? "" : ", ") + k;
        throw ModelError("input", name, "the model declares no such input (its inputs: " + (known.empty() ? "none" : known) + ")");
      }
      inputNames_.push_back(name);
      inputs_.push_back(it->second.get());
    }
  }

  void selectOutputs() {
    for (const std::string& name : opt_.outputs) {
      const int k = channels_.find(name);
      if (k < 0) throw ModelError("output", name, "there is no result channel of that name (odyn info lists them)");
      outputs_.push_back(k);
    }
  }

  double step(double value) const { return opt_.relativeStep * std::max(1.0, std::abs(value)); }

  Sample sample(const Vec& y) {
    Sample s;
    if (!ode_.evaluate(op_.t, y, s.f))
      throw AnalysisError(atTime(op_.t) + "cannot linearize here: " + ode_.lastFailure);
    s.y.resize(y.size());
    s.y << ode_.q, ode_.qd, ode_.z;
    s.v = ode_.v;
    if (!outputs_.empty()) {
      const State st{op_.t, ode_.q, ode_.v, op_.modes, ode_.z};
      channels_.evaluate(st, sys_, row_);
      s.out.resize(static_cast<int>(outputs_.size()));
      for (std::size_t k = 0; k < outputs_.size(); ++k) s.out[static_cast<int>(k)] = row_[static_cast<std::size_t>(outputs_[k])];
    }
    return s;
  }

  // The operating point projected onto the constraints (twice: the second projection starts
  // on the manifold, so the point every difference is taken about is consistent to rounding).
  void startAtOperatingPoint() {
    if (op_.q.size() != nq_ || op_.v.size() != model_.numVelocities() || op_.z.size() != nz_)
      throw AnalysisError("cannot linearize: the state does not match the model's coordinates");
    sys_.setModes(op_.modes);
    sys_.selectIndependentRows(op_.t, op_.q);
    part_.choose(op_.t, op_.q);
    const double scale = nq_ > 0 ? std::max(1.0, op_.q.cwiseAbs().maxCoeff()) : 1.0;
    part_.setPositionTolerance(std::max(1e-13, 64 * std::numeric_limits<double>::epsilon() * scale));
    Vec y(2 * nq_ + nz_), qd;
    sys_.qdotFromV(op_.q, op_.v, qd);
    y << op_.q, qd, op_.z;
    base_ = sample(y);
    base_ = sample(base_.y);
  }

  // The tangent directions of the constraint manifold and the chart over them: x is the
  // independent coordinates of the partition, their rates, and the powertrain states that
  // stay free under its active rows; T_ maps a change of x to the full state's (its rows
  // chart_ the identity).
  void chooseChart() {
    const std::vector<char>& independent = part_.independent();
    std::vector<int> directions;
    for (int half = 0; half < 2; ++half)
      for (int j = 0; j < nq_; ++j)
        if (independent[static_cast<std::size_t>(j)]) directions.push_back(half * nq_ + j);
    const int nMb = static_cast<int>(directions.size());
    for (int k = 0; k < nz_; ++k) directions.push_back(2 * nq_ + k);
    Mat raw(base_.y.size(), static_cast<int>(directions.size()));
    for (std::size_t k = 0; k < directions.size(); ++k) {
      const int i = directions[k];
      const double h = step(base_.y[i]);
      Vec y = base_.y;
      y[i] += h;
      const Vec plus = sample(y).y;
      y[i] = base_.y[i] - h;
      raw.col(static_cast<int>(k)) = (plus - sample(y).y) / (2 * h);
    }
    chart_.assign(directions.begin(), directions.begin() + nMb);
    std::vector<int> columns(static_cast<std::size_t>(nMb));
    for (int k = 0; k < nMb; ++k) columns[static_cast<std::size_t>(k)] = k;
    choosePowertrainChart(raw, nMb, columns);
    Mat basis(raw.rows(), static_cast<int>(columns.size()));
    for (std::size_t k = 0; k < columns.size(); ++k) basis.col(static_cast<int>(k)) = raw.col(columns[k]);
    Mat square(basis.cols(), basis.cols());
    for (std::size_t r = 0; r < chart_.size(); ++r) square.row(static_cast<int>(r)) = basis.row(chart_[r]);
    Eigen::FullPivLU<Mat> lu(square);
    if (!lu.isInvertible()) throw AnalysisError(atTime(op_.t) + "cannot linearize: the state's chart is singular");
    T_ = basis * lu.inverse();
  }

  // The powertrain's free states: the z directions its projection keeps (the rank of the
  // projector), and the z rows that parametrize them best (pivoted QR).
  void choosePowertrainChart(const Mat& raw, int nMb, std::vector<int>& columns) {
    if (nz_ == 0) return;
    const Mat P = raw.block(2 * nq_, nMb, nz_, nz_);
    Eigen::ColPivHouseholderQR<Mat> byColumn(P);
    byColumn.setThreshold(1e-8);
    const int rank = static_cast<int>(byColumn.rank());
    Mat kept(nz_, rank);
    for (int k = 0; k < rank; ++k) {
      const int c = byColumn.colsPermutation().indices()[k];
      columns.push_back(nMb + c);
      kept.col(k) = P.col(c);
    }
    Eigen::ColPivHouseholderQR<Mat> byRow(kept.transpose());
    std::vector<int> rows;
    for (int k = 0; k < rank; ++k) rows.push_back(2 * nq_ + byRow.colsPermutation().indices()[k]);
    std::sort(rows.begin(), rows.end());
    chart_.insert(chart_.end(), rows.begin(), rows.end());
  }

  void differentiate(LinearModel& lin) {
    const int n = static_cast<int>(chart_.size()), nu = static_cast<int>(inputs_.size());
    const int ny = static_cast<int>(outputs_.size());
    lin.A.resize(n, n);
    lin.C.resize(ny, n);
    lin.rateMap.resize(model_.numVelocities() + nz_, n);
    lin.stateSteps.resize(n);
    lin.x0.resize(n);
    for (int j = 0; j < n; ++j) {
      lin.x0[j] = base_.y[chart_[static_cast<std::size_t>(j)]];
      const double h = step(lin.x0[j]);
      lin.stateSteps[j] = h;
      const Sample plus = sample(base_.y + h * T_.col(j)), minus = sample(base_.y - h * T_.col(j));
      const Vec df = (plus.f - minus.f) / (2 * h);
      for (int i = 0; i < n; ++i) lin.A(i, j) = df[chart_[static_cast<std::size_t>(i)]];
      if (ny > 0) lin.C.col(j) = (plus.out - minus.out) / (2 * h);
      lin.rateMap.col(j) << (plus.v - minus.v) / (2 * h), (plus.y.tail(nz_) - minus.y.tail(nz_)) / (2 * h);
    }
    lin.B.resize(n, nu);
    lin.D.resize(ny, nu);
    lin.u0.resize(nu);
    lin.inputSteps.resize(nu);
    for (int k = 0; k < nu; ++k) {
      ExternalInput& u = *inputs_[static_cast<std::size_t>(k)];
      const double u0 = u.value(op_.t), h = step(u0);
      lin.u0[k] = u0;
      lin.inputSteps[k] = h;
      u.set(u0 + h);
      const Sample plus = sample(base_.y);
      u.set(u0 - h);
      const Sample minus = sample(base_.y);
      u.set(u0);
      const Vec df = (plus.f - minus.f) / (2 * h);
      for (int i = 0; i < n; ++i) lin.B(i, k) = df[chart_[static_cast<std::size_t>(i)]];
      if (ny > 0) lin.D.col(k) = (plus.out - minus.out) / (2 * h);
    }
    lin.y0 = ny > 0 ? base_.out : Vec();
  }

  void describe(LinearModel& lin);

  const Model& model_;
  State op_;
  LinearizationOptions opt_;
  IntegratorStats stats_;
  DynamicSystem sys_;
  CoordinatePartition part_;
  PartitionedOde ode_;
  ChannelSet channels_;
  const int nq_, nz_;
  std::vector<std::string> inputNames_;
  std::vector<ExternalInput*> inputs_;
  std::vector<int> outputs_;
  std::vector<double> row_;
  Sample base_;
  std::vector<int> chart_;
  Mat T_;
};

// Names of x, u and y and of the physical coordinates the modes are read in.
void Linearizer::describe(LinearModel& lin) {
  static const char* coordinate[7] = {"x", "y", "z", "e0", "e1", "e2", "e3"};
  static const char* rotation[3] = {"roll", "pitch", "yaw"};
  std::vector<std::string> name(static_cast<std::size_t>(2 * nq_ + nz_)), unit(name.size());
  for (const auto& b : model_.bodies()) {
    if (b->isGround()) continue;
    const int o = b->coordinateOffset();
    for (int i = 0; i < 7; ++i) {
      const std::size_t at = static_cast<std::size_t>(o + i);
      name[at] = b->name() + "." + coordinate[i];
      unit[at] = i < 3 ? "m" : "-";
      name[at + static_cast<std::size_t>(nq_)] = name[at] + "_dot";
      unit[at + static_cast<std::size_t>(nq_)] = i < 3 ? "m/s" : "1/s";
    }
    for (int i = 0; i < 3; ++i) lin.coordinates.push_back({b->name() + " " + coordinate[i], b->mass()});
    for (int i = 0; i < 3; ++i) lin.coordinates.push_back({b->name() + " " + rotation[i], b->inertia()(i, i)});
  }
  for (const auto& e : model_.powertrain())
    for (int k = 0; k < e->numStates(); ++k) {
      const std::size_t at = static_cast<std::size_t>(2 * nq_ + e->stateIndex(k));
      name[at] = e->name() + "." + e->stateName(k);
      unit[at] = e->stateUnit(k);
    }
  const Vec& inertia = sys_.powertrain().inertia();
  for (int k = 0; k < nz_; ++k) lin.coordinates.push_back({name[static_cast<std::size_t>(2 * nq_ + k)], inertia[k]});
  for (int r : chart_) {
    lin.stateNames.push_back(name[static_cast<std::size_t>(r)]);
    lin.stateUnits.push_back(unit[static_cast<std::size_t>(r)]);
    if (r < nq_) ++lin.mechanismDof;
    if (r >= 2 * nq_) ++lin.powertrainStates;
  }
  lin.fullStates = 2 * nq_ + nz_;
  lin.inputNames = inputNames_;
  for (int k : outputs_) {
    lin.outputNames.push_back(channels_.channels()[static_cast<std::size_t>(k)].name);
    lin.outputUnits.push_back(channels_.channels()[static_cast<std::size_t>(k)].unit);
  }
  char method[160];
  std::snprintf(method, sizeof method, "central differences of the coordinate-partitioned ODE, step %.3g max(1, |value|)",
                opt_.relativeStep);
  lin.method = method;
}

}  // namespace

LinearModel linearize(const Model& model, const State& state, const Inputs& inputs, const LinearizationOptions& options) {
  if (!model.finalized()) throw Error("linearize: the model is not finalized");
  if (!(options.relativeStep > 0 && options.relativeStep < 0.1))
    throw Error("linearize: the relative step must be in (0, 0.1)");
  Linearizer l(model, state, inputs, options);
  return l.run();
}

}  // namespace odyn
