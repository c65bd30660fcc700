#include "app/files/json_text.h"

namespace dk {

nlohmann::json vec3Json(const Eigen::Vector3d& v) {
  return nlohmann::json::array({v.x(), v.y(), v.z()});
}

std::string dumpJson(const nlohmann::json& json) { return json.dump(2) + "\n"; }

}  // namespace dk
