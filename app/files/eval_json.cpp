#include "app/files/eval_json.h"

#include "app/files/json_text.h"

namespace dk {

namespace {

using nlohmann::json;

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
    pairs.push_back({{"p", vec3Json(e.nodes_input.row(c.p).transpose())},
                     {"q", vec3Json(e.nodes_input.row(c.q).transpose())},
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
    truth.push_back({{"p", vec3Json(t.points.p)},
                     {"q", vec3Json(t.points.q)},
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

}  // namespace dk
