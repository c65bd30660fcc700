// What the report pages show of one object, read back from its folder (status.json,
// analysis.json and the files present), so that pages can be rebuilt from folders alone.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "app/report/object_status.h"

namespace dk {

/// One row of the report.
struct ObjectSummary {
  std::string name;                    ///< the folder's name
  std::filesystem::path folder;        ///< where its files are
  ObjectStatus status;                 ///< from status.json
  bool analysed = false;               ///< analysis.json was read
  int kernels = 0;                     ///< Direction Kernels
  std::optional<double> best_quality;  ///< F of the best grasp, none without a grasp
  /// The fit's two errors (unit frame): the farthest node from the surface (bridging nodes),
  /// and the farthest point of the surface from the model (parts the model truncates). The
  /// mean node distance says little: nodes are projected onto the surface.
  double fit_node_max = 0;
  double fit_coverage_max = 0;
  std::vector<std::string> warnings;    ///< every warning of the analysis
  std::vector<std::string> files;       ///< of thumb.png, sheet.png, index.html, turntable.mp4,
                                        ///< turntable.webp, analysis.json, model.ply: those present
  std::vector<std::string> panels;      ///< panels/NN-name.png present, in name order
  std::vector<std::string> candidates;  ///< candidates/rank-NN.png present, by rank

  /// Whether `relative` (one of `files`) is present.
  bool has(const std::string& relative) const;
};

/// The summary of FOLDER with the given status (the one about to be written, or read). Never
/// throws: an unreadable analysis.json leaves `analysed` false.
ObjectSummary summarizeObjectFolder(const std::filesystem::path& folder,
                                    const ObjectStatus& status);

/// Every object folder (a sub-folder holding status.json) of `dir`, in byte order of names.
std::vector<ObjectSummary> readObjectFolders(const std::filesystem::path& dir);

}  // namespace dk
