// The turntable step of a report's object: DIR/turntable.mp4 and DIR/turntable.webp.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "app/analysis.h"
#include "app/figure_sheet.h"

namespace dk {

/// The turntable of every object of a report; frames = 0 draws none.
struct ObjectTurntableOptions {
  int frames = 72;                  ///< frames per 360 degrees; 0: no turntable
  int size = 720;                   ///< pixels, square
  std::vector<std::string> layers;  ///< empty: the turntable's default layers
};

/// Throws UsageError naming the first option out of range.
void validate(const ObjectTurntableOptions& options);

/// Whether this build can draw turntables.
bool turntableAvailable();

/// Writes DIR/turntable.mp4 and DIR/turntable.webp (nothing when frames = 0 or the build has
/// no turntable). Throws as the turntable does (OutputError, std::runtime_error).
void writeObjectTurntable(const Analysis& analysis, const ObjectTurntableOptions& options,
                          FigureRenderer& renderer, const std::filesystem::path& dir);

}  // namespace dk
