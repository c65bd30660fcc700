// One object of a report or batch: analysis, sheet, panels, candidates, thumbnail, turntable,
// its own page, then status.json (written last: its "ok" means every file is complete).
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "app/figures/figure_sheet.h"
#include "app/report/object_status.h"
#include "app/report/object_turntable.h"

namespace dk {

/// What every object of a run gets.
struct ObjectOptions {
  SheetOptions sheet;                ///< analysis and figures (the mesh is the job's)
  ObjectTurntableOptions turntable;  ///< the turntable; frames = 0 for none
  std::string fingerprint;           ///< the options that decide the outputs (status.options)
  int thumbnail_px = 160;            ///< width of thumb.png, the index page's picture
};

/// One object: its mesh and the folder its outputs go to.
struct ObjectJob {
  std::string mesh;              ///< as it is to be opened
  std::filesystem::path folder;  ///< DIR/<name>
};

/// Whether FOLDER/status.json says ok for the same mesh, options and dkgrasp version, and the
/// sheet is there: a rerun may skip the object.
bool isComplete(const ObjectJob& job, const ObjectOptions& options);

/// Runs the object and writes its files, then status.json. First removes the outputs of an
/// earlier run (only files of the names it writes, and temporary files of a killed writer), so
/// nothing stale passes for new. Every failure (bad input, no grasp, an unwritable file, no GL)
/// is caught and returned as the status' error. `renderer` is made on first use and reused.
ObjectStatus runObject(const ObjectJob& job, const ObjectOptions& options,
                       std::unique_ptr<FigureRenderer>& renderer);

}  // namespace dk
