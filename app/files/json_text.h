// What every JSON file dkgrasp writes shares: points as [x, y, z], and one fixed layout.
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <string>

namespace dk {

/// [x, y, z].
nlohmann::json vec3Json(const Eigen::Vector3d& v);

/// Serialises with a fixed layout (2-space indent, trailing newline).
std::string dumpJson(const nlohmann::json& json);

}  // namespace dk
