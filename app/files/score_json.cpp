#include "app/files/score_json.h"

#include "app/files/analysis_json.h"
#include "app/files/json_text.h"

namespace dk {

using nlohmann::json;

json scoresToJson(const Analysis& a, const std::string& pairs_path,
                  const std::vector<PairScore>& scores) {
  json list = json::array();
  for (const PairScore& s : scores) {
    json quality = pairQualityToJson(s.quality);
    list.push_back({{"line", s.pair.line},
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
                    {"rejected", s.rejected.empty() ? json(nullptr) : json(s.rejected)}});
  }
  json j;
  j["schema"] = "dkgrasp.score/1";
  j["mesh"] = a.mesh_path;
  j["pairs_file"] = pairs_path;
  j["normalization"] = {{"centroid", vec3Json(a.normalization.centroid)},
                        {"scale", a.normalization.scale}};
  j["parameters"] = parametersToJson(a);
  j["warnings"] = a.warnings;
  j["pairs"] = std::move(list);
  return j;
}

}  // namespace dk
