#include "app/report/object_status.h"

#include <fstream>
#include <nlohmann/json.hpp>

#include "app/files/output_files.h"

namespace dk {

namespace {
constexpr const char* kSchema = "dkgrasp.object-status/1";
}

std::string meshIdentity(const std::string& mesh_path) {
  std::error_code error;
  const std::filesystem::path absolute = std::filesystem::absolute(mesh_path, error);
  return (error ? std::filesystem::path(mesh_path) : absolute).lexically_normal().string();
}

std::optional<ObjectStatus> readObjectStatus(const std::filesystem::path& folder) {
  std::ifstream in(folder / kObjectStatusFile, std::ios::binary);
  if (!in) return std::nullopt;
  // A status file is written atomically, so a broken one is not ours: treat it as absent.
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (!j.is_object() || j.value("schema", "") != kSchema) return std::nullopt;
  ObjectStatus s;
  s.mesh = j.value("mesh", "");
  s.mesh_id = j.value("mesh_id", "");
  s.ok = j.value("ok", false);
  s.error = j.value("error", "");
  s.options = j.value("options", "");
  s.version = j.value("version", "");
  return s;
}

void writeObjectStatus(const std::filesystem::path& folder, const ObjectStatus& s) {
  nlohmann::ordered_json j;
  j["schema"] = kSchema;
  j["mesh"] = s.mesh;
  j["mesh_id"] = s.mesh_id;
  j["ok"] = s.ok;
  j["error"] = s.error;
  j["options"] = s.options;
  j["version"] = s.version;
  // File names need not be UTF-8; replace what is not, rather than fail.
  writeFileAtomically(folder / kObjectStatusFile,
                      j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
}

}  // namespace dk
