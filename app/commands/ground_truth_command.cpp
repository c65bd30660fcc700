#include "app/commands/ground_truth_command.h"

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "app/files/ground_truth_json.h"
#include "app/files/json_text.h"
#include "app/files/output_files.h"
#include "core/mesh/normalization.h"
#include "core/util/errors.h"
#include "core/util/stopwatch.h"

namespace dk {

int runGroundTruth(const GroundTruthCommandOptions& o) {
  validate(o.search);
  validate(o.load);
  const std::filesystem::path out = o.out_path.empty()
                                        ? defaultOutputDir(o.mesh_path) / "ground_truth.json"
                                        : std::filesystem::path(o.out_path);
  const Stopwatch clock;

  // The same cleaning and unit frame as analyze (app/pipeline/analysis.cpp), so ε sees the object
  // the planner sees.
  const LoadedMesh loaded = loadMesh(o.mesh_path, o.load);
  const Normalization normalization = computeNormalization(loaded.mesh, loaded.topology.watertight);
  const GroundTruthSearch search =
      searchGroundTruth(normalized(loaded.mesh, normalization), o.search);
  if (search.pairs.empty())
    throw InputError(o.mesh_path,
                     "no pair of surface samples has epsilon > 0 (open or flat mesh?)");

  const std::string text =
      dumpJson(groundTruthToJson(search, o.search, normalization, o.mesh_path));
  if (out.has_parent_path()) ensureDirectory(out.parent_path());
  writeFileAtomically(out, text);

  const double seconds = clock.ms() / 1000.0;
  std::fprintf(stderr,
               "ground-truth: %s: %lld sample pairs, %lld in both friction cones, %lld with "
               "eps > 0; %.1f s\n",
               printableLine(o.mesh_path).c_str(), search.pairs_total, search.pairs_in_cones,
               search.pairs_positive, seconds);
  std::cout << out.string() << "\n";
  return 0;
}

void addGroundTruthCommand(CommandLine& cli) {
  auto o = std::make_shared<GroundTruthCommandOptions>();
  CLI::App* command = cli.addCommand(
      "ground-truth",
      "Ground truth for eval: the epsilon-optimal distinct contact pairs among points sampled on "
      "the mesh, as JSON {\"pairs\": [{\"p\", \"q\", \"epsilon\"}]} (input coordinates; "
      "docs/eval.md)",
      [o] { return runGroundTruth(*o); });
  addMeshArgument(cli, command, o->mesh_path)->required();
  command->add_option("-o,--out", o->out_path,
                      "JSON file (default: dkgrasp-out/<mesh name>/ground_truth.json)");
  GroundTruthOptions& s = o->search;
  cli.option(command, "ground_truth.samples", "--samples", s.samples,
             "contact candidates sampled on the surface")
      ->capture_default_str();
  command->add_option("--seed", s.seed, "seed of the samples")->capture_default_str();
  cli.option(command, "ground_truth.pairs", "--pairs", s.pairs, "pairs kept")
      ->capture_default_str();
  cli.option(command, "ground_truth.separation", "--separation", s.separation,
             "a kept pair is this far (unit frame) from every better one at one end")
      ->capture_default_str();
  cli.option(command, "epsilon.mu", "--mu", s.epsilon.mu, "friction coefficient")
      ->capture_default_str();
  cli.option(command, "epsilon.torsion", "--torsion", s.epsilon.torsion,
             "soft-finger torsion gamma, fraction of R_max")
      ->capture_default_str();
  cli.option(command, "epsilon.cone_edges", "--cone-edges", s.epsilon.cone_edges,
             "edges of the linearised cone")
      ->capture_default_str();
  cli.option(command, "load.max_triangles", "--max-triangles", o->load.max_triangles,
             "refuse meshes with more triangles than this (exit 3)")
      ->capture_default_str();
}

}  // namespace dk
