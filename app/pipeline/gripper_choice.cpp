#include "app/pipeline/gripper_choice.h"

#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/io/mesh_file_reading.h"
#include "core/util/errors.h"

namespace dk {

const char* unitsName(LengthUnits u) {
  switch (u) {
    case LengthUnits::kAuto:
      return "auto";
    case LengthUnits::kMetres:
      return "m";
    case LengthUnits::kCentimetres:
      return "cm";
    case LengthUnits::kMillimetres:
      return "mm";
    case LengthUnits::kInches:
      return "in";
  }
  return "auto";
}

double metresPer(LengthUnits u) {
  switch (u) {
    case LengthUnits::kAuto:
      return 0.0;
    case LengthUnits::kMetres:
      return 1.0;
    case LengthUnits::kCentimetres:
      return 0.01;
    case LengthUnits::kMillimetres:
      return 0.001;
    case LengthUnits::kInches:
      return 0.0254;
  }
  return 0.0;
}

LengthUnits guessUnits(double diagonal) {
  return diagonal <= kAutoMetresUpTo ? LengthUnits::kMetres : LengthUnits::kMillimetres;
}

namespace {

using nlohmann::json;

double length(const json& j, const char* key, const std::string& where, const std::string& name) {
  if (!j.contains(key)) throw InputError(name, where + "." + key + " is missing");
  if (!j[key].is_number()) throw InputError(name, where + "." + key + " must be a number");
  return j[key].get<double>();
}

Eigen::Vector3d vector3(const json& j, const char* key, const std::string& where,
                        const std::string& name) {
  if (!j.contains(key)) throw InputError(name, where + "." + key + " is missing");
  const json& v = j[key];
  if (!v.is_array() || v.size() != 3 || !v[0].is_number() || !v[1].is_number() || !v[2].is_number())
    throw InputError(name, where + "." + key + " must be [x, y, z]");
  return {v[0].get<double>(), v[1].get<double>(), v[2].get<double>()};
}

const json& object(const json& j, const char* key, const std::string& name) {
  if (!j.contains(key) || !j[key].is_object())
    throw InputError(name, std::string(key) + " is missing or not an object");
  return j[key];
}

}  // namespace

ParallelGripper parseGripperJson(const std::string& text, const std::string& name) {
  const json j = json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) throw InputError(name, "not a JSON object");
  if (j.value("schema", "") != "dkgrasp.gripper/1")
    throw InputError(name, "schema must be \"dkgrasp.gripper/1\"");
  if (j.value("units", "m") != "m") throw InputError(name, "units must be \"m\"");
  if (j.contains("collision_mesh"))
    throw InputError(name, "collision_mesh is not supported (the gripper is its boxes)");
  ParallelGripper g;
  g.name = j.value("name", std::filesystem::path(name).stem().string());
  const json& opening = object(j, "opening", name);
  g.min_opening = opening.contains("min") ? length(opening, "min", "opening", name) : 0.0;
  g.max_opening = length(opening, "max", "opening", name);
  const json& pad = object(j, "pad", name);
  g.pad_width = length(pad, "width", "pad", name);
  g.pad_depth = length(pad, "depth", "pad", name);
  const json& finger = object(j, "finger", name);
  g.finger_width = finger.contains("width") ? length(finger, "width", "finger", name) : g.pad_width;
  g.finger_thickness = length(finger, "thickness", "finger", name);
  g.finger_length = length(finger, "length", "finger", name);
  g.palm = vector3(object(j, "palm", name), "size", "palm", name);
  if (j.contains("margin")) g.margin = length(j, "margin", "", name);
  if (j.contains("frame")) {
    const json& frame = object(j, "frame", name);
    g.tcp_B = vector3(frame, "tcp", "frame", name);
    g.closing_B = vector3(frame, "closing", "frame", name);
    g.approach_B = vector3(frame, "approach", "frame", name);
  }
  try {
    validate(g);
  } catch (const OptionError& e) {
    throw InputError(name, e.problem().substr(e.problem().rfind(':', 0) == 0 ? 2 : 0));
  }
  return g;
}

std::optional<ParallelGripper> resolveGripper(const std::string& spec) {
  if (spec == "none") return std::nullopt;
  if (std::optional<ParallelGripper> builtin = builtinGripper(spec)) return builtin;
  std::error_code error;
  if (!std::filesystem::is_regular_file(spec, error)) {
    std::string names;
    for (const std::string& n : builtinGripperNames()) names += n + ", ";
    throw OptionError("gripper", "must be none, a built-in (" + names.substr(0, names.size() - 2) +
                                     ") or a gripper JSON file; got '" + spec + "'");
  }
  return parseGripperJson(mesh_io::readFile(spec, 1 << 20), spec);
}

}  // namespace dk
