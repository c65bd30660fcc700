#include "app/files/score_json.h"

#include "app/files/analysis_json.h"
#include "app/files/json_text.h"

namespace dk {

using nlohmann::json;

namespace {

json pairScoreJson(const Analysis& a, const PairScore& s) {
  json quality = pairQualityToJson(s.quality);
  return {{"line", s.pair.line},
          {"p", vec3Json(s.pair.p)},
          {"q", vec3Json(s.pair.q)},
          {"nodes", {s.node_p, s.node_q}},
          {"node_distance",
           {a.normalization.lengthToInput(s.node_distance_p),
            a.normalization.lengthToInput(s.node_distance_q)}},
          {"quality", s.quality.quality},
          {"features", std::move(quality["features"])},
          {"factors", std::move(quality["factors"])},
          {"contact_p", vec3Json(a.normalization.toInput(s.contact_p.point))},
          {"contact_q", vec3Json(a.normalization.toInput(s.contact_q.point))},
          {"epsilon", s.epsilon},
          {"rejected", s.rejected.empty() ? json(nullptr) : json(s.rejected)}};
}

json header(const Analysis& a, const char* file_key, const std::string& path) {
  json j;
  j["schema"] = "dkgrasp.score/1";
  j["mesh"] = a.mesh_path;
  j[file_key] = path;
  j["normalization"] = {{"centroid", vec3Json(a.normalization.centroid)},
                        {"scale", a.normalization.scale}};
  j["parameters"] = parametersToJson(a);
  j["warnings"] = a.warnings;
  return j;
}

}  // namespace

json poseScoresToJson(const Analysis& a, const std::string& poses_path,
                      const std::string& convention, const std::vector<PoseScore>& scores) {
  json list = json::array();
  for (size_t i = 0; i < scores.size(); ++i) {
    const PoseScore& s = scores[i];
    json entry = {{"index", i + 1},
                  {"line", s.given.line},
                  {"pose", poseJson(s.given.pose)},
                  {"pose_tcp", poseJson(s.pose_G)},
                  {"contacts", s.contacts},
                  {"rejection", s.rejection.empty() ? json(nullptr) : json(s.rejection)}};
    if (s.contacts) {
      entry["opening"] = s.opening;
      entry["collision"] = {{"finger_p", s.collision.finger_p},
                            {"finger_q", s.collision.finger_q},
                            {"palm", s.collision.palm}};
      entry["collision_free"] = s.collision.free();
      entry["clearance"] = s.collision.clearance;
      entry["width"] = (s.pair.pair.q - s.pair.pair.p).norm();
      entry["pair"] = pairScoreJson(a, s.pair);
    }
    list.push_back(std::move(entry));
  }
  json j = header(a, "poses_file", poses_path);
  j["pose_convention"] = convention;
  j["poses"] = std::move(list);
  return j;
}

json scoresToJson(const Analysis& a, const std::string& pairs_path,
                  const std::vector<PairScore>& scores) {
  json list = json::array();
  for (const PairScore& s : scores) list.push_back(pairScoreJson(a, s));
  json j = header(a, "pairs_file", pairs_path);
  j["pairs"] = std::move(list);
  return j;
}

}  // namespace dk
