// The turntable step of a report's object: DIR/turntable.mp4 and DIR/turntable.webp.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "app/figures/figure_sheet.h"
#include "app/pipeline/analysis.h"

namespace dk {

/// The turntable of every object of a report; frames = 0 draws none.
struct ObjectTurntableOptions {
  int frames = 72;                  ///< frames per 360 degrees, 4..3600; 0: no turntable
  int size = 720;                   ///< pixels, square, even, 128..4096
  std::vector<std::string> layers;  ///< empty: the turntable's default layers
};

/// Throws OptionError naming the first option out of range (as `turntable` checks them).
void validate(const ObjectTurntableOptions& options);

/// Writes DIR/turntable.mp4 and DIR/turntable.webp (nothing when frames = 0), the orbit about
/// `up_axis`, quietly. Throws as writeTurntable (OptionError, OutputError, std::runtime_error).
void writeObjectTurntable(const Analysis& analysis, const ObjectTurntableOptions& options,
                          const std::string& up_axis, FigureRenderer& renderer,
                          const std::filesystem::path& dir);

}  // namespace dk
