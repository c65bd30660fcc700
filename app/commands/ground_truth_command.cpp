#include "app/commands/ground_truth_command.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "app/files/analysis_json.h"
#include "app/files/output_files.h"
#include "core/mesh/mesh_topology.h"
#include "core/mesh/normalization.h"
#include "core/util/errors.h"

namespace dk {

int runGroundTruth(const GroundTruthCommandOptions& o) {
  validate(o.search);
  if (o.load.max_triangles < 1) throw UsageError("--max-triangles must be positive");
  const std::filesystem::path out = o.out_path.empty()
                                        ? defaultOutputDir(o.mesh_path) / "ground_truth.json"
                                        : std::filesystem::path(o.out_path);
  const auto start = std::chrono::steady_clock::now();

  // The same cleaning and unit frame as analyze (app/pipeline/analysis.cpp), so ε sees the object
  // the planner sees.
  LoadedMesh loaded = loadMesh(o.mesh_path, o.load);
  TriangleMesh mesh_input = std::move(loaded.mesh);
  repairOrientation(mesh_input);
  const MeshTopology topology = analyzeTopology(mesh_input);
  const Normalization normalization = computeNormalization(mesh_input, topology.watertight);
  const GroundTruthSearch search =
      searchGroundTruth(normalized(mesh_input, normalization), o.search);
  if (search.pairs.empty())
    throw InputError(o.mesh_path,
                     "no pair of surface samples has epsilon > 0 (open or flat mesh?)");

  // JSON that `score` and `eval` read (app/files/contact_pairs_file.h ignores the other keys), with
  // each pair's ε and how the file was made. No times and no folders: the same mesh and
  // options give the same bytes wherever they run.
  nlohmann::json pairs = nlohmann::json::array();
  for (const GroundTruthPair& g : search.pairs) {
    const Eigen::Vector3d p = normalization.toInput(g.p), q = normalization.toInput(g.q);
    pairs.push_back(
        {{"p", {p.x(), p.y(), p.z()}}, {"q", {q.x(), q.y(), q.z()}}, {"epsilon", g.epsilon}});
  }
  const GroundTruthOptions& s = o.search;
  const nlohmann::json made = {
      {"by", "dkgrasp ground-truth (docs/eval.md)"},
      {"mesh", std::filesystem::path(o.mesh_path).filename().string()},
      {"method", "epsilon-optimal distinct pairs of an exhaustive search over surface samples"},
      {"samples", s.samples},
      {"seed", s.seed},
      {"pairs", s.pairs},
      {"separation_unit", s.separation},
      {"mu", s.epsilon.mu},
      {"torsion", s.epsilon.torsion},
      {"cone_edges", s.epsilon.cone_edges},
      {"sample_pairs", search.pairs_total},
      {"pairs_in_cones", search.pairs_in_cones},
      {"pairs_positive", search.pairs_positive}};
  const std::string text = dumpJson({{"ground_truth", made}, {"pairs", pairs}});
  if (out.has_parent_path()) ensureDirectory(out.parent_path());
  writeFileAtomically(out, text);

  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::fprintf(stderr,
               "ground-truth: %s: %lld sample pairs, %lld in both friction cones, %lld with "
               "eps > 0; %.1f s\n",
               printableLine(o.mesh_path).c_str(), search.pairs_total, search.pairs_in_cones,
               search.pairs_positive, seconds);
  std::cout << out.string() << "\n";
  return 0;
}

void addGroundTruthCommand(CLI::App& app, std::function<int()>& run) {
  auto o = std::make_shared<GroundTruthCommandOptions>();
  CLI::App* command = app.add_subcommand(
      "ground-truth",
      "Ground truth for eval: the epsilon-optimal distinct contact pairs among points sampled on "
      "the mesh, as JSON {\"pairs\": [{\"p\", \"q\", \"epsilon\"}]} (input coordinates; "
      "docs/eval.md)");
  command->add_option("MESH", o->mesh_path, "input mesh (OBJ, STL, PLY, OFF, ...)")->required();
  command->add_option("-o,--out", o->out_path,
                      "JSON file (default: dkgrasp-out/<mesh name>/ground_truth.json)");
  GroundTruthOptions& s = o->search;
  command->add_option("--samples", s.samples, "contact candidates sampled on the surface")
      ->capture_default_str();
  command->add_option("--seed", s.seed, "seed of the samples")->capture_default_str();
  command->add_option("--pairs", s.pairs, "pairs kept")->capture_default_str();
  command
      ->add_option("--separation", s.separation,
                   "a kept pair is this far (unit frame) from every better one at one end")
      ->capture_default_str();
  command->add_option("--mu", s.epsilon.mu, "friction coefficient")->capture_default_str();
  command
      ->add_option("--torsion", s.epsilon.torsion, "soft-finger torsion gamma, fraction of R_max")
      ->capture_default_str();
  command->add_option("--cone-edges", s.epsilon.cone_edges, "edges of the linearised cone")
      ->capture_default_str();
  command
      ->add_option("--max-triangles", o->load.max_triangles,
                   "refuse meshes with more triangles than this (exit 3)")
      ->capture_default_str();
  command->callback([o, &run] { run = [o] { return runGroundTruth(*o); }; });
}

}  // namespace dk
