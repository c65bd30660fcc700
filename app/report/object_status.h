// The marker a report or batch writes last into each object's folder: DIR/<name>/status.json.
// Its presence with "ok" means every other file of the object is complete.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace dk {

/// How one object's run ended (schema dkgrasp.object-status/1).
struct ObjectStatus {
  std::string mesh;     ///< the mesh path as it was opened
  std::string mesh_id;  ///< its absolute, normalised path: a rerun must mean the same file
  bool ok = false;      ///< every output written and a grasp found
  std::string error;    ///< one line, why it failed (empty when ok)
  std::string options;  ///< the options that decide the outputs (a rerun must match them)
  std::string version;  ///< the dkgrasp version that wrote the outputs
};

/// The status file's name inside an object's folder.
inline constexpr const char* kObjectStatusFile = "status.json";

/// The absolute, lexically normal form of `mesh_path` (no file system access but cwd).
std::string meshIdentity(const std::string& mesh_path);

/// Reads FOLDER/status.json; nothing when it is missing or not a status file.
std::optional<ObjectStatus> readObjectStatus(const std::filesystem::path& folder);

/// Writes FOLDER/status.json atomically. Throws OutputError.
void writeObjectStatus(const std::filesystem::path& folder, const ObjectStatus& status);

}  // namespace dk
