#include "app/files/poses_file.h"

#include <Eigen/Geometry>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string_view>

#include "app/files/csv_fields.h"
#include "core/io/mesh_file_reading.h"
#include "core/util/errors.h"

namespace dk {

namespace {

// Empty if T is a rigid motion, else what is wrong.
std::string rigidProblem(const Eigen::Matrix4d& T) {
  if (!T.allFinite()) return "a number is not finite";
  if ((T.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff() > 1e-9)
    return "the last row must be 0 0 0 1";
  const Eigen::Matrix3d R = T.block<3, 3>(0, 0);
  if ((R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-4)
    return "the rotation is not orthonormal (within 1e-4)";
  if (R.determinant() < 0) return "the rotation is a reflection (det -1)";
  return {};
}

std::vector<GripperPose> parseCsv(std::string_view text, const std::string& name) {
  std::vector<GripperPose> poses;
  std::vector<int> column(16, -1);
  size_t line = 0, width = 0;
  bool header = false;
  while (!text.empty()) {
    const size_t newline = text.find('\n');
    std::string_view row = text.substr(0, newline);
    text = newline == std::string_view::npos ? std::string_view() : text.substr(newline + 1);
    ++line;
    const auto fail = [&](const std::string& problem) {
      throw InputError(name, "line " + std::to_string(line) + ": " + problem);
    };
    if (!header) {
      if (row.substr(0, 3) == "\xEF\xBB\xBF") row.remove_prefix(3);
      const std::vector<std::string_view> names = csvFields(row);
      width = names.size();
      for (size_t i = 0; i < names.size(); ++i)
        for (int k = 0; k < 16; ++k)
          if (names[i] == "T" + std::to_string(k / 4) + std::to_string(k % 4))
            column[k] = static_cast<int>(i);
      for (int k = 0; k < 16; ++k)
        if (column[k] < 0)
          fail("the header must name the columns T00,...,T33 (T" + std::to_string(k / 4) +
               std::to_string(k % 4) + " is missing)");
      header = true;
      continue;
    }
    if (trimmedField(row).empty()) continue;
    const std::vector<std::string_view> cells = csvFields(row);
    if (cells.size() != width)
      fail("expected " + std::to_string(width) + " fields, got " + std::to_string(cells.size()));
    GripperPose pose;
    pose.line = static_cast<int>(line);
    for (int k = 0; k < 16; ++k) {
      const std::optional<double> v = csvNumber(cells[static_cast<size_t>(column[k])]);
      if (!v) fail("T" + std::to_string(k / 4) + std::to_string(k % 4) + " is not a number");
      pose.pose(k / 4, k % 4) = *v;
    }
    if (const std::string problem = rigidProblem(pose.pose); !problem.empty()) fail(problem);
    poses.push_back(pose);
  }
  if (!header) throw InputError(name, "line 1: the header must name the columns T00,...,T33");
  return poses;
}

std::vector<GripperPose> parseJson(const std::string& text, const std::string& name) {
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded()) throw InputError(name, "not valid JSON");
  const nlohmann::json* list = &j;
  if (j.is_object()) {
    if (j.contains("poses"))
      list = &j["poses"];
    else if (j.contains("grasps"))
      list = &j["grasps"];
    else
      throw InputError(name, "expected a \"poses\" or \"grasps\" list");
  }
  if (!list->is_array()) throw InputError(name, "the poses must be a list");
  std::vector<GripperPose> poses;
  for (size_t i = 0; i < list->size(); ++i) {
    const auto fail = [&](const std::string& problem) {
      throw InputError(name, "pose " + std::to_string(i + 1) + ": " + problem);
    };
    const nlohmann::json& entry = (*list)[i];
    const nlohmann::json& T = entry.is_object() && entry.contains("pose") ? entry["pose"] : entry;
    if (!T.is_array() || T.size() != 4) fail("expected 4 rows of 4 numbers");
    GripperPose pose;
    for (int r = 0; r < 4; ++r) {
      if (!T[r].is_array() || T[r].size() != 4) fail("expected 4 rows of 4 numbers");
      for (int c = 0; c < 4; ++c) {
        if (!T[r][c].is_number()) fail("expected 4 rows of 4 numbers");
        pose.pose(r, c) = T[r][c].get<double>();
      }
    }
    if (const std::string problem = rigidProblem(pose.pose); !problem.empty()) fail(problem);
    poses.push_back(pose);
  }
  return poses;
}

}  // namespace

std::vector<GripperPose> parseGripperPoses(const std::string& text, const std::string& name) {
  const size_t first = text.find_first_not_of(" \t\r\n");
  const bool json = (name.size() >= 5 && name.substr(name.size() - 5) == ".json") ||
                    (first != std::string::npos && (text[first] == '{' || text[first] == '['));
  return json ? parseJson(text, name) : parseCsv(text, name);
}

std::vector<GripperPose> readGripperPoses(const std::string& path) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) throw InputError(path, "cannot open");
  return parseGripperPoses(mesh_io::readFile(path), path);
}

}  // namespace dk
