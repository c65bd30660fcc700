// TR as a PLY polygon mesh anyone can open (MeshLab, Blender, Open3D).
#pragma once

#include <string>

#include "core/mesh/normalization.h"
#include "core/model/mws_model.h"

namespace dk {

/// ASCII PLY of TR in the input frame: one vertex per node (position, normal, fit distance
/// in input units, CC_2) and one polygon per patch (5 or 6 node ids, CCW from outside).
std::string modelPly(const MwsModel& model, const Normalization& normalization);

}  // namespace dk
