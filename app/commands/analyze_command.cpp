#include "app/commands/analyze_command.h"

#include <iostream>
#include <memory>

#include "app/files/analysis_files.h"
#include "app/files/output_files.h"

namespace dk {

void addAnalysisFlags(CLI::App& command, AnalysisOptions& o) {
  command.add_option("--level", o.model.level, "TI subdivision level, 2..6 (320..81920 nodes)")
      ->capture_default_str();
  command
      .add_option("--max-triangles", o.load.max_triangles,
                  "refuse meshes with more triangles than this (exit 3)")
      ->capture_default_str();
  command
      .add_option("--implosion-iterations", o.model.implosion.coarse_iterations,
                  "shrink iterations at the coarse level of the fit")
      ->capture_default_str();
  GraspOptions& g = o.grasp;
  command
      .add_option("--lambda-dk", g.kernels.lambda_fraction,
                  "kernel criterion (II): votes >= this fraction of n")
      ->capture_default_str();
  command.add_option("--a", g.quality.a, "F_alpha = exp(-a alpha)")->capture_default_str();
  command.add_option("--b", g.quality.b, "F_chi = exp(-b chi^2)")->capture_default_str();
  command.add_option("--c", g.quality.c, "F_rho = 1 - exp(-c rho)")->capture_default_str();
  command.add_option("--mu", g.quality.mu, "friction coefficient (theta = atan mu)")
      ->capture_default_str();
  command.add_flag("--strict", g.quality.strict_antipodal,
                   "tau by the antipodal test alpha <= theta instead of beta <= 2 theta");
  command.add_flag("--chi-literal-max", g.quality.chi_literal_max,
                   "chi = signed maximum of CC2/CC3 instead of the largest magnitude");
  command.add_flag("--lambda-exp", g.quality.lambda_exponential,
                   "F_lambda = exp(-lambda^2) instead of 1 - lambda^2");
  command.add_option("--top", g.search.top_k, "strategy 1: the global top K pairs")
      ->capture_default_str();
  command.add_flag("--exhaustive", g.search.exhaustive,
                   "brute force over all pairs (the reference the fast search must equal)");
  command.add_option("--max-opening", g.search.max_width,
                     "gripper opening in input units: wider pairs are rejected");
  command.add_option("--finger-width", g.gripper.width,
                     "finger width in input units (with --finger-depth: clearance check)");
  command.add_option("--finger-depth", g.gripper.depth,
                     "finger depth along the approach, input units");
  EpsilonOptions& e = o.epsilon;
  CLI::Option* epsilon_mu =
      command.add_option("--epsilon-mu", e.mu, "friction coefficient of epsilon (default: --mu)");
  command
      .add_option("--torsion", e.torsion,
                  "epsilon's soft-finger torsion: moment about the normal <= this * R_max * "
                  "normal force (0: hard fingers)")
      ->capture_default_str();
  command.add_option("--cone-edges", e.cone_edges, "edges of epsilon's linearised friction cone")
      ->capture_default_str();
  // One friction coefficient for the object unless ε's is given apart.
  command.parse_complete_callback([&o, epsilon_mu] {
    if (epsilon_mu->count() == 0) o.epsilon.mu = o.grasp.quality.mu;
  });
}

void addAnalyzeCommand(CLI::App& app, std::function<int()>& run) {
  auto options = std::make_shared<AnalyzeCommandOptions>();
  CLI::App* command = app.add_subcommand(
      "analyze", "Build the MWS model of a mesh and write DIR/analysis.json and DIR/model.ply");
  command->add_option("MESH", options->analysis.mesh_path, "input mesh (OBJ, STL, PLY, OFF, ...)")
      ->required();
  command->add_option("-o,--out", options->out_dir,
                      "output folder (default: dkgrasp-out/<mesh name>)");
  command->add_flag("--per-node", options->per_node, "add per-node arrays to analysis.json");
  addAnalysisFlags(*command, options->analysis);
  command->callback([options, &run] {
    run = [options] {
      const Analysis analysis = analyze(options->analysis);
      const std::filesystem::path dir = options->out_dir.empty()
                                            ? defaultOutputDir(options->analysis.mesh_path)
                                            : options->out_dir;
      writeAnalysisFiles(analysis, dir, options->per_node);
      printWarnings(analysis);
      std::cout << (dir / "analysis.json").string() << "\n";
      return 0;
    };
  });
}

}  // namespace dk
