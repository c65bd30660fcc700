#include "app/files/analysis_files.h"

#include <iostream>

#include "app/files/analysis_json.h"
#include "app/files/json_text.h"
#include "app/files/model_ply.h"
#include "app/files/output_files.h"

namespace dk {

void printWarnings(const Analysis& analysis) {
  for (const std::string& w : analysis.warnings)
    std::cerr << printableLine("warning: " + analysis.mesh_path + ": " + w) << "\n";
}

void writeAnalysisFiles(const Analysis& analysis, const std::filesystem::path& dir, bool per_node) {
  ensureDirectory(dir);
  writeFileAtomically(dir / "analysis.json", dumpJson(analysisToJson(analysis, per_node)));
  writeFileAtomically(dir / "model.ply", modelPly(analysis.model, analysis.normalization));
}

}  // namespace dk
