#include "app/files/ground_truth_json.h"

#include <filesystem>

#include "app/files/json_text.h"

namespace dk {

nlohmann::json groundTruthToJson(const GroundTruthSearch& search, const GroundTruthOptions& options,
                                 const Normalization& normalization, const std::string& mesh_path) {
  nlohmann::json pairs = nlohmann::json::array();
  for (const GroundTruthPair& g : search.pairs) {
    const Eigen::Vector3d p = normalization.toInput(g.p), q = normalization.toInput(g.q);
    pairs.push_back({{"p", vec3Json(p)}, {"q", vec3Json(q)}, {"epsilon", g.epsilon}});
  }
  const GroundTruthOptions& s = options;
  const nlohmann::json made = {
      {"by", "dkgrasp ground-truth (docs/eval.md)"},
      {"mesh", std::filesystem::path(mesh_path).filename().string()},
      {"method", "epsilon-optimal distinct pairs of an exhaustive search over surface samples"},
      {"samples", s.samples},
      {"seed", s.seed},
      {"pairs", s.pairs},
      {"separation_unit", s.separation},
      {"mu", s.epsilon.mu},
      {"torsion", s.epsilon.torsion},
      {"cone_edges", s.epsilon.cone_edges},
      {"sample_pairs", search.pairs_total},
      {"pairs_in_cones", search.pairs_in_cones},
      {"pairs_positive", search.pairs_positive}};
  return {{"ground_truth", made}, {"pairs", pairs}};
}

}  // namespace dk
