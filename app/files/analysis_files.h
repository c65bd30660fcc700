// What every command that analyses a mesh writes and prints of the analysis.
#pragma once

#include <filesystem>

#include "app/pipeline/analysis.h"

namespace dk {

/// Prints every warning of the analysis to stderr, one line each ("warning: FILE: ...").
void printWarnings(const Analysis& analysis);

/// Writes DIR/analysis.json and DIR/model.ply for a finished analysis (each atomically).
void writeAnalysisFiles(const Analysis& analysis, const std::filesystem::path& dir, bool per_node);

}  // namespace dk
