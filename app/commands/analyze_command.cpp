#include "app/commands/analyze_command.h"

#include <algorithm>
#include <cctype>
#include <iostream>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "app/commands/usage_error.h"
#include "app/files/analysis_files.h"
#include "app/files/output_files.h"
#include "app/files/pose_export.h"

namespace dk {

namespace {

// A flag that takes one of `names` (any case) and sets the enum they map to; anything else is
// "must be one of NAME, NAME; got 'X'".
template <typename Enum>
CLI::Validator oneOf(const std::vector<std::pair<std::string, Enum>>& names) {
  std::string list;
  for (const auto& [name, value] : names) list += (list.empty() ? "" : ", ") + name;
  return CLI::Validator(
      [names, list](std::string& text) {
        std::string lower = text;
        std::transform(lower.begin(), lower.end(), lower.begin(),
                       [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
        for (const auto& [name, value] : names)
          if (lower == name) {
            text = std::to_string(static_cast<int>(value));
            return std::string();
          }
        return "must be one of " + list + "; got '" + text + "'";
      },
      list);
}

}  // namespace

void addAnalysisFlags(CommandLine& cli, CLI::App* command, AnalysisOptions& o) {
  cli.option(command, "model.level", "--level", o.model.level,
             "TI subdivision level, 2..6 (320..81920 nodes)")
      ->capture_default_str();
  cli.option(command, "load.max_triangles", "--max-triangles", o.load.max_triangles,
             "refuse meshes with more triangles than this (exit 3)")
      ->capture_default_str();
  cli.option(command, "model.implosion.coarse_iterations", "--implosion-iterations",
             o.model.implosion.coarse_iterations,
             "shrink iterations at the coarse level of the fit")
      ->capture_default_str();
  GraspOptions& g = o.grasp;
  cli.option(command, "grasp.kernels.lambda_fraction", "--lambda-dk", g.kernels.lambda_fraction,
             "kernel criterion (II): votes >= this fraction of n")
      ->capture_default_str();
  cli.option(command, "grasp.quality.a", "--a", g.quality.a, "F_alpha = exp(-a alpha)")
      ->capture_default_str();
  cli.option(command, "grasp.quality.b", "--b", g.quality.b, "F_chi = exp(-b chi^2)")
      ->capture_default_str();
  cli.option(command, "grasp.quality.c", "--c", g.quality.c, "F_rho = 1 - exp(-c rho)")
      ->capture_default_str();
  cli.option(command, "grasp.quality.mu", "--mu", g.quality.mu,
             "friction coefficient (theta = atan mu)")
      ->capture_default_str();
  command->add_flag("--strict", g.quality.strict_antipodal,
                    "tau by the antipodal test alpha <= theta instead of beta <= 2 theta");
  command->add_flag("--chi-literal-max", g.quality.chi_literal_max,
                    "chi = signed maximum of CC2/CC3 instead of the largest magnitude");
  command->add_flag("--lambda-exp", g.quality.lambda_exponential,
                    "F_lambda = exp(-lambda^2) instead of 1 - lambda^2");
  ContactOptions& contact = g.contact;
  cli.option(command, "grasp.contact.rho", "--rho", contact.rho,
             "safety distance: wavefronts (the paper's, the default) or surface (on S)")
      ->transform(oneOf<RhoSource>(
          {{"wavefronts", RhoSource::kWaveFronts}, {"surface", RhoSource::kSurface}}));
  cli.option(command, "grasp.contact.rho_angle_degrees", "--rho-angle", contact.rho_angle_degrees,
             "surface rho: the normal cone's half-angle in degrees (default: atan mu)");
  cli.option(command, "grasp.contact.rho_max", "--rho-max", contact.rho_max,
             "surface rho is capped here (unit frame)")
      ->capture_default_str();
  cli.option(command, "grasp.contact.normals", "--contact-normals", contact.normals,
             "normals of tau and alpha: model (TR's, the default) or surface (S's)")
      ->transform(oneOf<ContactNormals>(
          {{"model", ContactNormals::kModel}, {"surface", ContactNormals::kSurface}}));
  cli.option(command, "grasp.search.top_k", "--top", g.search.top_k,
             "strategy 1: the global top K pairs")
      ->capture_default_str();
  cli.option(command, "grasp.search.kernel_pairs", "--kernel-pairs", g.search.kernel_pairs,
             "strategy 2: list the N strongest kernel pairs that hold a grasp (0: every one)")
      ->capture_default_str();
  command->add_flag("--exhaustive", g.search.exhaustive,
                    "brute force over all pairs (the reference the fast search must equal)");
  cli.option(command, "grasp.search.max_width", "--max-opening", g.search.max_width,
             "gripper opening in input units: wider pairs are rejected");
  cli.option(command, "grasp.gripper.width", "--finger-width", g.gripper.width,
             "finger width in input units (with --finger-depth: clearance check)");
  cli.option(command, "grasp.gripper.depth", "--finger-depth", g.gripper.depth,
             "finger depth along the approach, input units");
  EpsilonOptions& e = o.epsilon;
  CLI::Option* epsilon_mu = cli.option(command, "epsilon.mu", "--epsilon-mu", e.mu,
                                       "friction coefficient of epsilon (default: --mu)");
  cli.option(command, "epsilon.torsion", "--torsion", e.torsion,
             "epsilon's soft-finger torsion: moment about the normal <= this * R_max * "
             "normal force (0: hard fingers)")
      ->capture_default_str();
  cli.option(command, "epsilon.cone_edges", "--cone-edges", e.cone_edges,
             "edges of epsilon's linearised friction cone")
      ->capture_default_str();
  cli.option(command, "epsilon_kernel_pairs", "--epsilon-kernel-pairs", o.epsilon_kernel_pairs,
             "epsilon of strategy 2's grasps in only the N strongest kernel pairs (the rest: "
             "null)")
      ->capture_default_str();
  std::string builtins;
  for (const std::string& name : builtinGripperNames()) builtins += name + "|";
  cli.option(command, "gripper", "--gripper", o.gripper,
             "gripper that checks every grasp: " + builtins +
                 "FILE (docs/gripper.md) or none (contacts only)")
      ->capture_default_str();
  cli.option(command, "units", "--units", o.units,
             "length unit of the mesh: m, cm, mm, in or auto (guessed from its size, with a "
             "warning)")
      ->transform(oneOf<LengthUnits>({{"auto", LengthUnits::kAuto},
                                      {"m", LengthUnits::kMetres},
                                      {"cm", LengthUnits::kCentimetres},
                                      {"mm", LengthUnits::kMillimetres},
                                      {"in", LengthUnits::kInches}}))
      ->default_str("auto");
  auto from = std::make_shared<std::vector<double>>();
  cli.bind(command, "approach.from",
           command
               ->add_option("--approach-from", *from,
                            "X,Y,Z: the gripper comes from this side (0,0,1: from above, z up), "
                            "within --approach-cone")
               ->delimiter(',')
               ->expected(3));
  cli.option(command, "approach.cone_degrees", "--approach-cone", o.approach.cone_degrees,
             "half-angle in degrees of the --approach-from cone")
      ->capture_default_str();
  cli.option(command, "approach.steps", "--approach-steps", o.approach.steps,
             "approach directions tried around PQ (every 360/N degrees)")
      ->capture_default_str();
  cli.option(command, "approach.clearance_cap", "--clearance-cap", o.approach.clearance_cap,
             "clearance is measured up to this distance, in metres")
      ->capture_default_str();
  // One friction coefficient for the object unless ε's is given apart.
  command->parse_complete_callback([&o, epsilon_mu, from] {
    if (epsilon_mu->count() == 0) o.epsilon.mu = o.grasp.quality.mu;
    if (from->size() == 3) o.approach.from = {(*from)[0], (*from)[1], (*from)[2]};
  });
}

void addExportPosesFlag(CLI::App* command, std::string& path) {
  command->add_option("--export-poses", path,
                      "also write strategy 1's grasps as gripper poses, CSV "
                      "rank,quality,epsilon,opening,T00..T33 (needs --gripper)");
}

void checkExportPoses(const std::string& path, const AnalysisOptions& options) {
  if (!path.empty() && options.gripper == "none")
    throw UsageError("--export-poses needs a gripper: give --gripper NAME|FILE");
}

void writeExportedPoses(const std::string& path, const Analysis& analysis) {
  if (!path.empty()) writeFileAtomically(path, posesCsv(analysis));
}

void addAnalyzeCommand(CommandLine& cli) {
  auto options = std::make_shared<AnalyzeCommandOptions>();
  CLI::App* command = cli.addCommand(
      "analyze", "Build the MWS model of a mesh and write DIR/analysis.json and DIR/model.ply",
      [options] {
        checkExportPoses(options->export_poses, options->analysis);
        const Analysis analysis = analyze(options->analysis);
        const std::filesystem::path dir = options->out_dir.empty()
                                              ? defaultOutputDir(options->analysis.mesh_path)
                                              : options->out_dir;
        writeAnalysisFiles(analysis, dir, options->per_node);
        writeExportedPoses(options->export_poses, analysis);
        printWarnings(analysis);
        std::cout << (dir / "analysis.json").string() << "\n";
        return 0;
      });
  addMeshArgument(cli, command, options->analysis.mesh_path)->required();
  addOutputFolder(command, options->out_dir);
  command->add_flag("--per-node", options->per_node, "add per-node arrays to analysis.json");
  addExportPosesFlag(command, options->export_poses);
  addAnalysisFlags(cli, command, options->analysis);
}

}  // namespace dk
