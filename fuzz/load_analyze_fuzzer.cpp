// libFuzzer target over `dkgrasp analyze` without the file writing: the input bytes are a mesh
// file, loaded (our OBJ, binary STL, OFF and PLY checks, and assimp behind them), cleaned,
// repaired, normalised, fitted at level 2 (with few iterations) and searched for grasps; the
// JSON and PLY writers then serialise the result in memory. A refused file (InputError) is a
// correct outcome; any other exception, a sanitizer report, or a broken invariant of a
// successful analysis (a NaN in the model, a quality outside (0, 1]) is a finding.
// scripts/fuzz.sh builds and runs it.
#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "app/files/analysis_json.h"
#include "app/files/json_text.h"
#include "app/files/model_ply.h"
#include "app/pipeline/analysis.h"
#include "core/model/implosion.h"
#include "core/util/errors.h"

namespace {

namespace fs = std::filesystem;

// The first input byte picks the file name the bytes are saved under, so that one corpus
// reaches every reader and mutations can move an input from one to another. ".bin" has no
// reader of ours: assimp guesses the format from the content.
constexpr const char* kExtensions[] = {".obj", ".stl", ".off", ".ply", ".bin"};
constexpr std::size_t kFormats = sizeof kExtensions / sizeof kExtensions[0];

// One folder per fuzzing process (libFuzzer's -fork and -jobs run several), removed at exit.
class ScratchDir {
 public:
  ScratchDir() : path_(fs::temp_directory_path() / ("dkgrasp_fuzz_" + std::to_string(::getpid()))) {
    fs::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

[[noreturn]] void broken(const char* invariant) {
  std::fprintf(stderr, "load_analyze_fuzzer: broken invariant: %s\n", invariant);
  std::abort();
}

// What every successful analysis must satisfy, whatever the input.
void checkInvariants(const dk::Analysis& a) {
  if (a.mesh_input.triangleCount() <= 0) broken("a mesh without triangles was accepted");
  if (!a.mesh_input.vertices.allFinite()) broken("non-finite input vertex");
  if (!(std::isfinite(a.normalization.scale) && a.normalization.scale > 0.0))
    broken("normalisation scale not finite and positive");
  if (!a.normalization.centroid.allFinite()) broken("non-finite centroid");
  if (!a.mesh_unit.vertices.allFinite()) broken("non-finite unit-frame vertex");
  const int n = a.model.nodeCount();
  if (a.model.positions().rows() != n || !a.model.positions().allFinite())
    broken("TR node positions missing or not finite");
  if (a.model.normals.rows() != n || !a.model.normals.allFinite())
    broken("TR node normals missing or not finite");
  if (!a.model.cone_curvature.allFinite()) broken("non-finite cone curvature");
  for (const dk::Grasp& g : a.grasps.search.top) {
    if (!(0 <= g.p && g.p < g.q && g.q < n)) broken("grasp nodes out of range or unordered");
    if (!(g.quality.quality > 0.0 && g.quality.quality <= 1.0))
      broken("grasp quality outside (0, 1]");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const ScratchDir scratch;
  if (size == 0) return 0;
  const fs::path mesh = scratch.path() / (std::string("input") + kExtensions[data[0] % kFormats]);
  {
    std::ofstream out(mesh, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
    if (!out) broken("cannot write the scratch file");
  }
  dk::AnalysisOptions options;
  options.mesh_path = mesh.string();
  options.load.max_triangles = 20'000;  // a bigger mesh is refused, as --max-triangles does
  // Level 2 (320 nodes) and a short fit: every stage runs, in about a second per input under
  // ASan (the default fit takes 20 s there, nearly all of it in the implosion's iterations).
  options.model.level = 2;
  dk::ImplosionOptions& fit = options.model.implosion;
  fit.coarse_iterations = 15;
  fit.coarse_lloyd_iterations = 3;
  fit.fold_repair.max_rounds = 3;
  fit.samples_per_node = 1;
  fit.min_samples = 300;
  try {
    const dk::Analysis analysis = dk::analyze(options);
    checkInvariants(analysis);
    // The writers must take whatever the analysis holds (dump throws on invalid UTF-8).
    const std::string json = dk::dumpJson(dk::analysisToJson(analysis, /*per_node=*/true));
    const std::string ply = dk::modelPly(analysis.model, analysis.normalization);
    if (json.empty() || ply.empty()) broken("empty analysis.json or model.ply");
  } catch (const dk::InputError&) {
    // Refused with a message: the documented outcome for a bad file (exit 3).
  }
  return 0;
}
