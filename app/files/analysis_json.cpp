#include "app/files/analysis_json.h"

#include <cmath>

#include "app/files/json_text.h"

namespace dk {

namespace {

using nlohmann::json;

// JSON has no NaN or Inf; a non-finite value would be a bug upstream, so write null and let
// the checker complain rather than emit an unreadable file.
json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json inputJson(const Analysis& a) {
  const MeshTopology& t = a.topology;
  json j;
  j["path"] = a.mesh_path;
  j["format"] = a.load.format;
  j["vertices"] = a.mesh_input.vertexCount();
  j["triangles"] = a.mesh_input.triangleCount();
  j["file_vertices"] = a.load.file_vertices;
  j["file_faces"] = a.load.file_faces;
  j["components"] = t.components;
  j["watertight"] = t.watertight;
  j["genus"] = t.genus ? json(*t.genus) : json(nullptr);
  j["boundary_edges"] = t.boundary_edges;
  j["boundary_loops"] = t.boundary_loops;
  j["non_manifold_edges"] = t.non_manifold_edges;
  j["repairs"] = {{"meshes_merged", a.load.meshes_merged},
                  {"polygons_triangulated", a.load.polygons_triangulated},
                  {"vertices_welded", a.load.vertices_welded},
                  {"unused_vertices_removed", a.load.unused_vertices_removed},
                  {"degenerate_faces_dropped", a.load.degenerate_faces_dropped},
                  {"duplicate_faces_dropped", a.load.duplicate_faces_dropped},
                  {"fin_faces_dropped", a.load.fin_faces_dropped},
                  {"faces_flipped", a.orientation.faces_flipped}};
  j["notes"] = a.load.notes;
  j["warnings"] = a.warnings;
  return j;
}

json fitQualityJson(const FitQuality& q) {
  return {{"mean_distance", number(q.mean_distance)},
          {"max_distance", number(q.max_distance)},
          {"coverage_mean_distance", number(q.coverage_mean)},
          {"coverage_max_distance", number(q.coverage_max)},
          {"folded_nodes", q.folded_nodes},
          {"bridging_nodes", q.bridging_nodes},
          {"spacing_mean", number(q.spacing_mean)},
          {"spacing_spread", number(q.spacing_spread)},
          {"iterations", q.iterations},
          {"frame", "unit"}};
}

json modelJson(const Analysis& a) {
  json candidates = json::array();
  for (const FitCandidate& c : a.model.fit_candidates) {
    json entry = fitQualityJson(c.quality);
    entry["method"] = c.method;
    candidates.push_back(entry);
  }
  json chart = nullptr;
  if (const auto& r = a.model.chart_correction)
    chart = {{"area_distortion_before", number(r->distortion_before)},
             {"area_distortion_after", number(r->distortion_after)},
             {"sweeps", r->sweeps},
             {"updates", r->updates}};
  return {{"level", a.model.sphere.level},
          {"fit_method", a.model.fit_method},
          {"nodes", a.model.nodeCount()},
          {"patches", a.model.sphere.patchCount()},
          {"fit", fitQualityJson(a.model.fit.quality)},
          {"fit_candidates", candidates},
          {"chart_correction", chart}};
}

json epsilonParametersJson(const Analysis& a) {
  const EpsilonOptions& e = a.epsilon_options;
  return {{"metric", "ferrari-canny-L1"},
          {"contacts", "soft-finger"},
          {"mu", e.mu},
          {"torsion", e.torsion},
          {"cone_edges", e.cone_edges},
          {"kernel_pairs", a.epsilon_kernel_pairs},
          {"surface", "input mesh: nearest point to each contact, its face normal"},
          {"reference", "normalization.centroid"},
          {"r_max", a.normalization.lengthToInput(a.wrench_frame.r_max)},
          {"zero_below", kEpsilonZero}};
}

json gripperParametersJson(const Analysis& a) {
  if (!a.gripper) return nullptr;
  const ParallelGripper& g = *a.gripper;
  const ApproachOptions& o = a.approach;
  const double to_input = 1.0 / a.normalization.scale;
  return {
      {"name", g.name},
      {"units", "m"},
      {"opening", {{"min", g.min_opening}, {"max", g.max_opening}}},
      {"pad", {{"width", g.pad_width}, {"depth", g.pad_depth}}},
      {"finger",
       {{"width", g.finger_width}, {"thickness", g.finger_thickness}, {"length", g.finger_length}}},
      {"palm", {{"size", vec3Json(g.palm)}}},
      {"margin", g.margin},
      {"frame",
       {{"tcp", vec3Json(g.tcp_B)},
        {"closing", vec3Json(g.closing_B)},
        {"approach", vec3Json(g.approach_B)}}},
      {"approach_steps", o.steps},
      {"approach_from", o.from.squaredNorm() > 0 ? vec3Json(o.from) : json(nullptr)},
      {"approach_cone_degrees", o.from.squaredNorm() > 0 ? json(o.cone_degrees) : json(nullptr)},
      {"clearance_cap", o.clearance_cap * to_input},
      {"contact_tolerance", o.contact_tolerance * to_input},
      {"inside_test", o.closed}};
}

}  // namespace

json poseJson(const Eigen::Matrix4d& T) {
  json rows = json::array();
  for (int r = 0; r < 4; ++r) rows.push_back({T(r, 0), T(r, 1), T(r, 2), T(r, 3)});
  return rows;
}

Eigen::Matrix4d poseToInput(const Analysis& a, const Eigen::Matrix4d& pose_unit) {
  Eigen::Matrix4d T = pose_unit;
  T.block<3, 1>(0, 3) = a.normalization.toInput(pose_unit.block<3, 1>(0, 3));
  return T;
}

json parametersToJson(const Analysis& a) {
  const GraspOptions& g = a.grasp_options;
  const double to_input = 1.0 / a.normalization.scale;
  auto input_length = [&](double unit) {
    return unit >= 1e299 ? json(nullptr) : json(unit * to_input);
  };
  return {{"level", a.model.sphere.level},
          {"max_cone_order", a.model.cone_curvature.cols()},
          {"lambda_dk_fraction", g.kernels.lambda_fraction},
          {"lambda_dk_votes", g.kernels.lambda_fraction * a.model.nodeCount()},
          {"kernel_min_voted_nodes", g.kernels.min_voted_nodes},
          {"a", g.quality.a},
          {"b", g.quality.b},
          {"c", g.quality.c},
          {"mu", g.quality.mu},
          {"friction_half_angle", frictionHalfAngle(g.quality)},
          {"tau", g.quality.strict_antipodal ? "strict" : "paper"},
          {"chi", g.quality.chi_literal_max ? "literal-max" : "largest-magnitude"},
          {"lambda_factor", g.quality.lambda_exponential ? "exp" : "one-minus-square"},
          {"top_k", g.search.top_k},
          {"per_kernel_pair", g.search.per_kernel_pair},
          {"kernel_pairs", g.search.kernel_pairs},
          {"exhaustive", g.search.exhaustive},
          {"max_opening", input_length(g.search.max_width)},
          {"finger_width", g.gripper.width * to_input},
          {"finger_depth", g.gripper.depth * to_input},
          {"rho", rhoSourceName(g.contact.rho)},
          {"rho_angle_degrees", rhoConeDegrees(g)},
          {"rho_max", g.contact.rho_max},
          {"contact_normals", contactNormalsName(g.contact.normals)},
          {"contact_normal_disc",
           a.grasps.surface.computed ? json(a.grasps.surface.disc_radius) : json(nullptr)},
          {"kernel_normal_for_angles", "normal_refined"},
          {"epsilon", epsilonParametersJson(a)},
          {"units", "input for positions and widths; unit frame for lambda and rho"},
          {"length_units", a.gripper ? json(unitsName(a.units)) : json(nullptr)},
          {"length_units_guessed", a.gripper ? json(a.units_guessed) : json(nullptr)},
          {"metres_per_unit", a.gripper ? json(a.metres_per_unit) : json(nullptr)},
          {"gripper", gripperParametersJson(a)}};
}

json pairQualityToJson(const PairQuality& quality) {
  const PairFeatures& x = quality.features;
  const PairFactors& F = quality.factors;
  return {{"features",
           {{"tau", x.tau},
            {"sigma", x.sigma},
            {"alpha", x.alpha},
            {"lambda", x.lambda},
            {"chi", x.chi},
            {"rho", x.rho}}},
          {"factors",
           {{"F_tau", F.tau},
            {"F_sigma", F.sigma},
            {"F_alpha", F.alpha},
            {"F_lambda", F.lambda},
            {"F_chi", F.chi},
            {"F_rho", F.rho}}}};
}

namespace {

json kernelsJson(const Analysis& a) {
  json list = json::array();
  for (const DirectionKernel& k : a.grasps.snr.kernels)
    list.push_back({{"id", k.id},
                    {"patch", k.patch},
                    {"votes", k.votes},
                    {"amplitude_percent", k.amplitude_percent},
                    {"normal", vec3Json(k.normal)},
                    {"normal_refined", vec3Json(k.normal_refined)},
                    {"ti_nodes", k.ti_nodes},
                    {"region_nodes", static_cast<int>(k.region.size())}});
  return list;
}

// The features F did not read: both ρ and the facing angle α with both contact normals.
void addBothChoices(const Analysis& a, const Grasp& g, json& features) {
  const GraspSynthesis& s = a.grasps;
  const auto least = [&](const std::vector<double>& rho) {
    return std::min(rho[static_cast<size_t>(g.p)], rho[static_cast<size_t>(g.q)]);
  };
  features["rho_wavefronts"] = least(s.safety.rho);
  features["rho_surface"] = s.surface.computed ? json(least(s.surface.rho)) : json(nullptr);
  const Eigen::Vector3d p = s.field.positions.row(g.p), q = s.field.positions.row(g.q);
  const auto alpha = [&](const Points& n) {
    return facingAngle(p, q, n.row(g.p).transpose(), n.row(g.q).transpose());
  };
  features["alpha_model"] = alpha(a.model.normals);
  features["alpha_surface"] = s.surface.computed ? json(alpha(s.surface.normals)) : json(nullptr);
}

// The gripper's pose of a grasp (docs/gripper.md), input frame and units; nulls without one.
void addPose(const Analysis& a, const Grasp& g, json& out) {
  const auto approach = a.approaches.find({g.p, g.q});
  if (!a.gripper || approach == a.approaches.end() || !approach->second.found()) {
    for (const char* key :
         {"pose", "base_pose", "opening", "approach", "collision_free", "clearance"})
      out[key] = nullptr;
    return;
  }
  const GraspApproach& ap = approach->second;
  const Eigen::Matrix4d pose = poseToInput(a, ap.pose);
  out["pose"] = poseJson(pose);
  out["base_pose"] = poseJson(basePose(a.gripper->scaled(a.unitsPerMetre()), pose));
  out["opening"] = a.normalization.lengthToInput(ap.opening);
  out["approach"] = vec3Json(pose.block<3, 1>(0, 2));
  out["collision_free"] = true;
  out["clearance"] = a.normalization.lengthToInput(ap.clearance);
}

json graspJson(const Analysis& a, const Grasp& g, int rank) {
  const GraspField& f = a.grasps.field;
  const Eigen::Vector3d p = f.positions.row(g.p), q = f.positions.row(g.q);
  const auto epsilon = a.epsilon.find({g.p, g.q});
  json quality = pairQualityToJson(g.quality);
  addBothChoices(a, g, quality["features"]);
  json out = {{"rank", rank},
              {"quality", g.quality.quality},
              {"epsilon", epsilon != a.epsilon.end() ? number(epsilon->second) : json(nullptr)},
              {"p", vec3Json(a.normalization.toInput(p))},
              {"q", vec3Json(a.normalization.toInput(q))},
              {"normal_p", vec3Json(f.normals.row(g.p).transpose())},
              {"normal_q", vec3Json(f.normals.row(g.q).transpose())},
              {"nodes", {g.p, g.q}},
              {"kernels", {f.kernel[g.p], f.kernel[g.q]}},
              {"width", a.normalization.lengthToInput((q - p).norm())},
              {"features", std::move(quality["features"])},
              {"factors", std::move(quality["factors"])}};
  addPose(a, g, out);
  return out;
}

json graspsJson(const Analysis& a, const std::vector<Grasp>& grasps) {
  json list = json::array();
  for (size_t r = 0; r < grasps.size(); ++r)
    list.push_back(graspJson(a, grasps[r], static_cast<int>(r) + 1));
  return list;
}

json searchJson(const Analysis& a) {
  const SearchResult& s = a.grasps.search;
  const PairRejections& r = a.grasps.rejections;
  const auto pair_level = [&](long long count) {
    return r.pair_level ? json(count) : json(nullptr);
  };
  json rejected_by = {{"bridging", r.bridging},
                      {"sigma", r.sigma},
                      {"rho", r.rho},
                      {"tau", pair_level(r.tau)},
                      {"lambda", pair_level(r.lambda)},
                      {"width", pair_level(r.width)},
                      {"underflow", pair_level(r.underflow)},
                      {"fingers", nullptr},
                      {"passed", pair_level(r.passed)}};
  json gripper = nullptr;
  if (a.gripper) {
    const GripperRejections& gr = a.gripper_rejections;
    gripper = {{"checked", gr.checked}, {"note", "pairs that could enter a list, each once"}};
    for (GraspRejection reason :
         {GraspRejection::kOpening, GraspRejection::kApproach, GraspRejection::kFingers,
          GraspRejection::kSweep, GraspRejection::kPalm}) {
      const auto count = gr.by_reason.find(reason);
      const long long n = count == gr.by_reason.end() ? 0 : count->second;
      rejected_by[graspRejectionName(reason)] = n;
      gripper[graspRejectionName(reason)] = n;
    }
  }
  return {{"pairs_total", s.pairs_total},
          {"pairs_evaluated", s.pairs_evaluated},
          {"pairs_tested", s.pairs_tested},
          {"cluster_pairs", s.cluster_pairs},
          {"kernel_pairs_searched", s.kernel_pairs_searched},
          {"exhaustive", s.exhaustive},
          {"rejected_by", rejected_by},
          {"gripper", gripper},
          {"ms", a.timings_ms.at("search")},
          {"evaluated_fraction",
           s.pairs_total > 0 ? static_cast<double>(s.pairs_evaluated) / s.pairs_total : 0.0}};
}

json perNodeJson(const Analysis& a) {
  const MwsModel& m = a.model;
  json position = json::array(), normal = json::array(), distance = json::array(),
       bridging = json::array(), folded = json::array();
  for (int i = 0; i < m.nodeCount(); ++i) {
    position.push_back(vec3Json(a.normalization.toInput(m.positions().row(i).transpose())));
    normal.push_back(vec3Json(m.normals.row(i).transpose()));
    distance.push_back(number(a.normalization.lengthToInput(m.fit.node_distance[i])));
    bridging.push_back(m.fit.bridging[i] != 0);
    folded.push_back(m.fit.folded[i] != 0);
  }
  json cc = json::object();
  for (int j = 0; j < m.cone_curvature.cols(); ++j) {
    json column = json::array();
    for (int i = 0; i < m.nodeCount(); ++i) column.push_back(number(m.cone_curvature(i, j)));
    cc[std::to_string(j + 1)] = std::move(column);
  }
  const GraspSynthesis& g = a.grasps;
  json surface_normals = json::array();
  if (g.surface.computed)
    for (int i = 0; i < m.nodeCount(); ++i)
      surface_normals.push_back(vec3Json(g.surface.normals.row(i).transpose()));
  return {{"position", position},
          {"normal", normal},
          {"fit_distance", distance},
          {"bridging", bridging},
          {"folded", folded},
          {"cone_curvature", cc},
          {"kernel", g.snr.node_kernel},
          {"votes", g.snr.votes},
          {"vote", g.snr.node_vote},
          {"complete_wave_fronts", g.safety.complete_order},
          {"safety_distance", g.safety.rho},
          {"surface_safety_distance", g.surface.computed ? json(g.surface.rho) : json(nullptr)},
          {"surface_normal", g.surface.computed ? surface_normals : json(nullptr)}};
}

}  // namespace

nlohmann::json analysisToJson(const Analysis& a, bool per_node) {
  json j;
  j["schema"] = "dkgrasp.analysis/1";
  j["input"] = inputJson(a);
  j["normalization"] = {{"centroid", vec3Json(a.normalization.centroid)},
                        {"scale", a.normalization.scale}};
  j["model"] = modelJson(a);
  j["parameters"] = parametersToJson(a);
  j["direction_kernels"] = kernelsJson(a);
  j["grasps"] = graspsJson(a, a.grasps.search.top);
  json pairs = json::array();
  for (const KernelPairGrasps& kp : a.grasps.search.kernel_pairs)
    pairs.push_back({{"kernels", {kp.a, kp.b}}, {"grasps", graspsJson(a, kp.grasps)}});
  j["kernel_pairs"] = pairs;
  j["search"] = searchJson(a);
  if (per_node) j["per_node"] = perNodeJson(a);
  json timings = json::object();
  for (const auto& [stage, ms] : a.timings_ms) timings[stage] = ms;
  j["timings_ms"] = timings;
  return j;
}

}  // namespace dk
