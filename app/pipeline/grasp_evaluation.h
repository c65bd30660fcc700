// The evaluation of the planner against ground-truth contact pairs (spec §10; docs/eval.md):
// analyse every object once, map its ground truth onto TR, label every candidate pair, then
// sweep a, b, c and re-rank.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "app/pipeline/analysis.h"
#include "app/pipeline/contact_pair.h"
#include "core/eval/pair_matching.h"
#include "core/eval/parameter_selection.h"

namespace dk {

/// One object of the dataset, with its pairs already read.
struct EvalObject {
  std::string name;                ///< "name", or the mesh file's stem
  std::string mesh_path;           ///< resolved against the manifest's folder
  std::string pairs_path;          ///< resolved likewise
  std::vector<ContactPair> truth;  ///< the ground-truth pairs, input frame
};

/// A whole dataset.
struct EvalDataset {
  std::string manifest_path;        ///< the manifest file read
  std::vector<EvalObject> objects;  ///< in manifest order
};

/// Every option of an evaluation.
struct EvalOptions {
  /// The analysis of each object (mesh_path is set per object). Its a, b, c are the held
  /// values of the kAxes sweep, its search.top_k the pairs per object the planner returns
  /// (strategy 1's top K); its lengths are in input units as for `analyze`.
  AnalysisOptions analysis;
  MatchOptions match;      ///< what counts as a true positive
  double grid_max = 10.0;  ///< a, b, c run over [0, grid_max] ...
  double grid_step = 0.5;  ///< ... in these steps
  SweepMode sweep = SweepMode::kGrid;

  /// Pairs per object the planner returns.
  int topK() const { return analysis.grasp.search.top_k; }
};

/// Throws OptionError naming the first bad option.
void validate(const EvalOptions& options);

/// One ground-truth pair as it landed on TR.
struct TruthOnModel {
  ContactPair points;                            ///< as given, input frame
  NodePair nodes;                                ///< nearest TR nodes
  std::array<int, 2> kernels{-1, -1};            ///< their DK labels (-1: in none)
  std::array<double, 2> node_distance{0, 0};     ///< point to its node, input units
  std::array<double, 2> surface_distance{0, 0};  ///< point to the input surface, input units
};

/// What the evaluation keeps of one object.
struct EvaluatedObject {
  std::string name, mesh_path, pairs_path;
  int nodes = 0;                      ///< TR nodes
  int kernels = 0;                    ///< Direction Kernels found
  Points nodes_input;                 ///< TR node positions, input frame (n x 3)
  std::vector<TruthOnModel> truth;    ///< the ground truth on TR
  SweepObject sweep;                  ///< candidate pairs and their labels
  std::vector<PairMatch> matches;     ///< one per candidate
  std::vector<std::string> warnings;  ///< the analysis's, and far-off ground-truth points
};

/// One object's figures at one setting.
struct ObjectFigures {
  PrecisionRecall counts;
  int truth_found = 0;      ///< ground-truth pairs that some true positive was associated with
  std::vector<int> ranked;  ///< the top-K candidates, best first
};

/// The whole evaluation.
struct EvalResult {
  std::string manifest_path;
  std::vector<EvaluatedObject> objects;
  std::vector<double> values;    ///< the values each of a, b, c took
  ParameterSelection selection;  ///< every setting, the curves, the best
  SettingFigures paper;          ///< at the paper's a = 3.9, b = 5.8, c = 4.1
  std::vector<ObjectFigures> best_per_object, paper_per_object;
};

/// Analyses one object of the dataset and labels its candidate pairs. Throws InputError for a
/// mesh that cannot be used.
EvaluatedObject evaluateObject(const EvalObject& object, const EvalOptions& options);

/// The figures of one object's top-K pairs at `setting`.
ObjectFigures figuresAt(const EvaluatedObject& object, const QualitySetting& setting, int top_k);

/// Runs the whole evaluation. Writes nothing.
EvalResult evaluateDataset(const EvalDataset& dataset, const EvalOptions& options);

}  // namespace dk
