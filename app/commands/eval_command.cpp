#include "app/commands/eval_command.h"

#include <cmath>
#include <iostream>
#include <memory>

#include "app/commands/analyze_command.h"
#include "app/figures/pr_curve_plot.h"
#include "app/files/analysis_json.h"
#include "app/files/eval_dataset.h"
#include "app/files/output_files.h"
#include "render/image/image_io.h"

namespace dk {

namespace {

using nlohmann::json;

json vec3(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }

json countsJson(const PrecisionRecall& c) {
  return {{"tp", c.tp},           {"fp", c.fp},
          {"fn", c.fn},           {"precision", c.precision()},
          {"recall", c.recall()}, {"f_measure", c.fMeasure()}};
}

json settingJson(const SettingFigures& f) {
  json j = {{"a", f.setting.a}, {"b", f.setting.b}, {"c", f.setting.c}};
  j.update(countsJson(f.counts));
  return j;
}

json objectFiguresJson(const EvaluatedObject& e, const ObjectFigures& f) {
  json j = countsJson(f.counts);
  j["truth_found"] = f.truth_found;
  json pairs = json::array();
  for (int i : f.ranked) {
    const NodePair& c = e.sweep.candidates.pairs[i];
    pairs.push_back({{"p", vec3(e.nodes_input.row(c.p).transpose())},
                     {"q", vec3(e.nodes_input.row(c.q).transpose())},
                     {"nodes", {c.p, c.q}},
                     {"label", e.sweep.labels[i] == MatchLabel::kTruePositive    ? "tp"
                               : e.sweep.labels[i] == MatchLabel::kFalsePositive ? "fp"
                                                                                 : "fn"},
                     {"truth", e.matches[i].truth >= 0 ? json(e.matches[i].truth) : json()}});
  }
  j["pairs"] = pairs;
  return j;
}

json objectJson(const EvaluatedObject& e, const ObjectFigures& best, const ObjectFigures& paper) {
  json truth = json::array();
  for (const TruthOnModel& t : e.truth)
    truth.push_back({{"p", vec3(t.points.p)},
                     {"q", vec3(t.points.q)},
                     {"nodes", {t.nodes.p, t.nodes.q}},
                     {"kernels", {t.kernels[0], t.kernels[1]}},
                     {"node_distance", {t.node_distance[0], t.node_distance[1]}},
                     {"surface_distance", {t.surface_distance[0], t.surface_distance[1]}}});
  PrecisionRecall all;
  for (MatchLabel l : e.sweep.labels) all.add(l);
  return {{"name", e.name},
          {"mesh", e.mesh_path},
          {"pairs", e.pairs_path},
          {"nodes", e.nodes},
          {"kernels", e.kernels},
          {"ground_truth", truth},
          {"candidate_pairs", e.sweep.candidates.size()},
          {"candidate_labels", {{"tp", all.tp}, {"fp", all.fp}, {"fn", all.fn}}},
          {"best", objectFiguresJson(e, best)},
          {"paper", objectFiguresJson(e, paper)},
          {"warnings", e.warnings}};
}

json summaryJson(const SettingFigures& f, const std::vector<ObjectFigures>& per_object,
                 const EvalResult& r) {
  json j = settingJson(f);
  int found = 0, total = 0;
  for (size_t i = 0; i < per_object.size(); ++i) {
    found += per_object[i].truth_found;
    total += static_cast<int>(r.objects[i].truth.size());
  }
  j["truth_found"] = found;
  j["truth_total"] = total;
  return j;
}

}  // namespace

json evalToJson(const EvalResult& r, const EvalOptions& o) {
  const QualityOptions& q = o.analysis.grasp.quality;
  json parameters = {{"top_k", o.topK()},
                     {"match_wave_front_order", o.match.wave_front_order},
                     {"sweep", o.sweep == SweepMode::kGrid ? "grid" : "axes"},
                     {"grid", {{"max", o.grid_max}, {"step", o.grid_step}, {"values", r.values}}},
                     {"axes_base", {{"a", q.a}, {"b", q.b}, {"c", q.c}}},
                     {"mu", q.mu},
                     {"strict_antipodal", q.strict_antipodal},
                     {"chi_literal_max", q.chi_literal_max},
                     {"lambda_exponential", q.lambda_exponential},
                     {"level", o.analysis.model.level},
                     {"lambda_dk", o.analysis.grasp.kernels.lambda_fraction}};
  json objects = json::array();
  for (size_t i = 0; i < r.objects.size(); ++i)
    objects.push_back(objectJson(r.objects[i], r.best_per_object[i], r.paper_per_object[i]));
  json settings = json::array();
  for (const SettingFigures& f : r.selection.settings) settings.push_back(settingJson(f));
  json curves = json::object();
  const char* names[3] = {"a", "b", "c"};
  for (int k = 0; k < 3; ++k) {
    json curve = json::array();
    for (const SettingFigures& f : r.selection.curves[k]) curve.push_back(settingJson(f));
    curves[names[k]] = curve;
  }
  return {{"schema", "dkgrasp.eval/1"},
          {"dataset", r.manifest_path},
          {"parameters", parameters},
          {"objects", objects},
          {"best", summaryJson(r.selection.best, r.best_per_object, r)},
          {"paper", summaryJson(r.paper, r.paper_per_object, r)},
          {"curves", curves},
          {"settings", settings}};
}

int runEval(const EvalCommandOptions& options) {
  validate(options.eval);
  const std::filesystem::path dir =
      options.out_dir.empty() ? std::filesystem::path("dkgrasp-out") / "eval" : options.out_dir;
  const EvalDataset dataset = readEvalDataset(options.dataset);
  const EvalResult result = evaluateDataset(dataset, options.eval);

  render::TextRenderer text;
  const render::LinePlot plot = drawPrCurves(result, options.eval, text);
  const std::vector<unsigned char> png = render::encodePng(plot.image, render::PngMode::kCompact);
  const std::string json_text = dumpJson(evalToJson(result, options.eval));

  // Nothing is written before everything is computed and encoded.
  ensureDirectory(dir);
  writeFileAtomically(dir / "eval.json", json_text);
  writeFileAtomically(dir / "pr_curves.png",
                      std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
  for (const EvaluatedObject& e : result.objects)
    for (const std::string& w : e.warnings)
      std::cerr << printableLine("warning: " + e.mesh_path + ": " + w) << "\n";
  std::cout << (dir / "eval.json").string() << "\n";
  return 0;
}

void addEvalCommand(CLI::App& app, std::function<int()>& run) {
  auto o = std::make_shared<EvalCommandOptions>();
  CLI::App* command = app.add_subcommand(
      "eval",
      "Precision/recall against ground-truth contact pairs and a sweep of a, b, c: "
      "DIR/eval.json and DIR/pr_curves.png (docs/eval.md)");
  command
      ->add_option("DATASET", o->dataset, "dataset manifest (JSON), or a folder with dataset.json")
      ->required();
  command->add_option("-o,--out", o->out_dir, "output folder (default: dkgrasp-out/eval)");
  command
      ->add_option("--match-order", o->eval.match.wave_front_order,
                   "true positive: both points within this wave-front of their ground truth")
      ->capture_default_str();
  command->add_option("--grid-max", o->eval.grid_max, "a, b, c run over [0, MAX]")
      ->capture_default_str();
  command->add_option("--grid-step", o->eval.grid_step, "in steps of STEP")->capture_default_str();
  auto sweep = std::make_shared<std::string>("grid");
  command
      ->add_option("--sweep", *sweep,
                   "grid: every (a, b, c) combination; axes: one parameter at a time from "
                   "--a, --b, --c")
      ->check(CLI::IsMember({"grid", "axes"}))
      ->capture_default_str();
  addAnalysisFlags(*command, o->eval.analysis);
  command->callback([o, sweep, &run] {
    o->eval.sweep = *sweep == "axes" ? SweepMode::kAxes : SweepMode::kGrid;
    run = [o] { return runEval(*o); };
  });
}

}  // namespace dk
