// A sphere with a thin finger: a surface of revolution (unit sphere, then a tube of radius
// `finger_radius` and length `finger_length` along +z, closed by a hemisphere) that TR at level
// 2 or 3 cannot follow into the finger: the truncated-limb case of the figures' tests.
#pragma once

#include <filesystem>
#include <string>

namespace dk::test {

/// Writes the fingered sphere (watertight, genus 0, outward faces, 48 segments around) to a
/// per-process file named after `stem` in the temporary folder; returns its path.
std::filesystem::path writeFingeredSphereObj(const std::string& stem, double finger_radius,
                                             double finger_length);

}  // namespace dk::test
