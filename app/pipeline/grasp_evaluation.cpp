#include "app/pipeline/grasp_evaluation.h"

#include <cstdio>
#include <set>

#include "core/grasp/gripper_clearance.h"
#include "core/mesh/nearest_point.h"
#include "core/mesh/surface_query.h"
#include "core/util/errors.h"
#include "core/util/number_text.h"

namespace dk {

namespace {

// A ground-truth point this far from the surface (unit frame) was probably given in another
// frame or units: warn.
constexpr double kFarFromSurface = 0.02;

}  // namespace

void validate(const EvalOptions& o) {
  // validate(AnalysisOptions) without its mesh, which each object sets later.
  validate(o.analysis.load);
  validate(o.analysis.model);
  validate(o.analysis.grasp);
  validate(o.analysis.epsilon);
  if (!(o.topK() >= 1 && o.topK() <= 1000))
    throw OptionError("grasp.search.top_k", "must be in [1, 1000]");
  if (!(o.match.wave_front_order >= 0 && o.match.wave_front_order <= 10))
    throw OptionError("eval.match.wave_front_order", "must be in [0, 10]");
  if (!(o.grid_max >= 0.0 && o.grid_max <= 100.0))
    throw OptionError("eval.grid_max", "must be in [0, 100]");
  if (!(o.grid_step > 0.0) || o.grid_max / o.grid_step > 1000.0)
    throw OptionError("eval.grid_step", "must be positive and give at most 1001 values");
}

EvaluatedObject evaluateObject(const EvalObject& object, const EvalOptions& options) {
  AnalysisOptions ao = options.analysis;
  ao.mesh_path = object.mesh_path;
  const Analysis a = analyze(ao);
  EvaluatedObject e;
  e.name = object.name;
  e.mesh_path = object.mesh_path;
  e.pairs_path = object.pairs_path;
  e.nodes = a.model.nodeCount();
  e.kernels = static_cast<int>(a.grasps.snr.kernels.size());
  e.warnings = a.warnings;

  const GraspField& field = a.grasps.field;
  e.nodes_input.resize(field.positions.rows(), 3);
  for (int i = 0; i < field.positions.rows(); ++i)
    e.nodes_input.row(i) = a.normalization.toInput(field.positions.row(i).transpose()).transpose();
  const SurfaceQuery& surface = *a.surface_unit;
  std::vector<NodePair> truth_nodes;
  for (size_t t = 0; t < object.truth.size(); ++t) {
    TruthOnModel m;
    m.points = object.truth[t];
    int end = 0;
    for (const Eigen::Vector3d& p_input : {m.points.p, m.points.q}) {
      const Eigen::Vector3d p_unit = a.normalization.toUnit(p_input);
      const int node = nearestPoint(field.positions, p_unit);
      (end == 0 ? m.nodes.p : m.nodes.q) = node;
      m.kernels[end] = field.kernel[node];
      m.node_distance[end] =
          a.normalization.lengthToInput((field.positions.row(node).transpose() - p_unit).norm());
      const double off = surface.closestPoint(p_unit).distance;
      m.surface_distance[end] = a.normalization.lengthToInput(off);
      if (off > kFarFromSurface)
        e.warnings.push_back("ground truth: pair " + std::to_string(t + 1) + " of " +
                             object.pairs_path + ": a point is " +
                             significantDigits(m.surface_distance[end]) +
                             " from the surface (wrong frame or units?)");
      ++end;
    }
    truth_nodes.push_back(m.nodes);
    e.truth.push_back(m);
  }

  PairFilter filter;
  const GripperClearance clearance(surface, a.grasp_options.gripper);
  if (a.grasp_options.gripper.width > 0.0)
    filter = [&](int p, int q) {
      return clearance.reachable(field.positions.row(p).transpose(),
                                 field.positions.row(q).transpose());
    };
  e.sweep.candidates =
      collectSweepCandidates(field, a.grasp_options.quality, a.grasp_options.search, filter);

  const PairMatcher matcher(field.positions, field.kernel, a.model.sphere.neighbors, truth_nodes,
                            options.match);
  for (const NodePair& c : e.sweep.candidates.pairs) {
    e.matches.push_back(matcher.match(c.p, c.q));
    e.sweep.labels.push_back(e.matches.back().label);
  }
  return e;
}

ObjectFigures figuresAt(const EvaluatedObject& object, const QualitySetting& setting, int top_k) {
  ObjectFigures f;
  f.ranked = rankCandidates(object.sweep.candidates, setting, top_k);
  std::set<int> found;
  for (int i : f.ranked) {
    f.counts.add(object.sweep.labels[i]);
    if (object.sweep.labels[i] == MatchLabel::kTruePositive) found.insert(object.matches[i].truth);
  }
  f.truth_found = static_cast<int>(found.size());
  return f;
}

EvalResult evaluateDataset(const EvalDataset& dataset, const EvalOptions& options) {
  validate(options);
  EvalResult r;
  r.manifest_path = dataset.manifest_path;
  for (const EvalObject& object : dataset.objects)
    r.objects.push_back(evaluateObject(object, options));

  std::vector<SweepObject> sweep;
  for (const EvaluatedObject& e : r.objects) sweep.push_back(e.sweep);
  r.values = sweepValues(options.grid_max, options.grid_step);
  ParameterSelectionOptions so;
  so.values = r.values;
  so.mode = options.sweep;
  so.base = {options.analysis.grasp.quality.a, options.analysis.grasp.quality.b,
             options.analysis.grasp.quality.c};
  so.top_k = options.topK();
  r.selection = selectParameters(sweep, so);

  r.paper.setting = QualitySetting{};  // the paper's 3.9, 5.8, 4.1
  for (const EvaluatedObject& e : r.objects) {
    r.best_per_object.push_back(figuresAt(e, r.selection.best.setting, options.topK()));
    r.paper_per_object.push_back(figuresAt(e, r.paper.setting, options.topK()));
    const PrecisionRecall& c = r.paper_per_object.back().counts;
    r.paper.counts.tp += c.tp;
    r.paper.counts.fp += c.fp;
    r.paper.counts.fn += c.fn;
  }
  return r;
}

}  // namespace dk
