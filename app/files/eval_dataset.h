// The evaluation dataset: a JSON manifest listing meshes and their ground-truth contact pairs
// (docs/eval.md). DATASET is the manifest itself or a folder holding `dataset.json`:
//   {"objects": [{"mesh": "../bunny.obj", "pairs": "bunny.csv", "name": "bunny"}, ...]}
// Paths are relative to the manifest's folder; pairs are in the mesh's input coordinates,
// in the files `score` reads (app/files/contact_pairs_file.h: CSV px,py,pz,qx,qy,qz or JSON).
#pragma once

#include <string>

#include "app/pipeline/grasp_evaluation.h"

namespace dk {

/// Reads the manifest and every pair file (meshes are only checked to exist), so that a bad
/// dataset fails before any work. Throws InputError naming the file for a missing or
/// unreadable manifest, invalid JSON, a missing or mistyped field, no objects, a mesh that does
/// not exist, a bad pair file, a file without pairs, or a pair whose two points coincide.
EvalDataset readEvalDataset(const std::string& dataset);

}  // namespace dk
