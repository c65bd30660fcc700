#include "app/commands/score_command.h"

#include <iostream>
#include <memory>

#include "app/commands/analyze_command.h"
#include "app/commands/usage_error.h"
#include "app/files/analysis_files.h"
#include "app/files/analysis_json.h"
#include "app/files/contact_pairs_file.h"
#include "app/files/json_text.h"
#include "app/files/output_files.h"
#include "app/files/poses_file.h"
#include "app/files/score_json.h"
#include "app/pipeline/pair_scores.h"
#include "app/pipeline/pose_scores.h"

namespace dk {

namespace {

// DIR/score.json, written atomically, then the warnings and the file's path.
int writeScoreJson(const ScoreCommandOptions& options, const Analysis& analysis,
                   const std::string& text) {
  const std::filesystem::path dir =
      options.out_dir.empty() ? defaultOutputDir(options.analysis.mesh_path) : options.out_dir;
  ensureDirectory(dir);
  writeFileAtomically(dir / "score.json", text);
  printWarnings(analysis);
  std::cout << (dir / "score.json").string() << "\n";
  return 0;
}

int runPoseScore(const ScoreCommandOptions& options) {
  validate(options.analysis);
  if (options.analysis.gripper == "none")
    throw UsageError("score --poses needs a gripper: give --gripper NAME|FILE");
  const std::vector<GripperPose> poses = readGripperPoses(options.poses_path);
  Analysis analysis = analyze(options.analysis);
  if (poses.empty()) analysis.warnings.push_back(options.poses_path + ": no poses to score");
  const std::vector<PoseScore> scores = scoreGripperPoses(analysis, poses, options.convention);
  const std::string text = dumpJson(poseScoresToJson(
      analysis, options.poses_path,
      options.convention == PoseConvention::kAcronymPanda ? "acronym-panda" : "dkgrasp", scores));
  return writeScoreJson(options, analysis, text);
}

}  // namespace

int runScore(const ScoreCommandOptions& options) {
  if (options.pairs_path.empty() == options.poses_path.empty())
    throw UsageError("score: give exactly one of --pairs FILE and --poses FILE");
  if (!options.poses_path.empty()) return runPoseScore(options);
  validate(options.analysis);
  const std::vector<ContactPair> pairs = readContactPairs(options.pairs_path);
  Analysis analysis = analyze(options.analysis);
  if (pairs.empty()) analysis.warnings.push_back(options.pairs_path + ": no pairs to score");
  const std::vector<PairScore> scores = scoreContactPairs(analysis, pairs);
  const std::string text = dumpJson(scoresToJson(analysis, options.pairs_path, scores));
  return writeScoreJson(options, analysis, text);
}

void addScoreCommand(CommandLine& cli) {
  auto options = std::make_shared<ScoreCommandOptions>();
  CLI::App* command = cli.addCommand(
      "score", "Score contact pairs from another planner (features, F, epsilon): DIR/score.json",
      [options] { return runScore(*options); });
  addMeshArgument(cli, command, options->analysis.mesh_path)->required();
  command->add_option("--pairs", options->pairs_path,
                      "contact pairs, input frame: CSV (header px,py,pz,qx,qy,qz) or JSON "
                      "({\"pairs\": [{\"p\": [x,y,z], \"q\": [x,y,z]}]})");
  command->add_option("--poses", options->poses_path,
                      "gripper poses, input frame: CSV with columns T00..T33 (as --export-poses "
                      "writes) or JSON ({\"poses\": [[[...],[...],[...],[...]]]}); needs "
                      "--gripper");
  command
      ->add_option("--pose-convention", options->convention,
                   "frame of the poses: dkgrasp (origin at the TCP) or acronym-panda (ACRONYM's "
                   "Panda frame, TCP 0.1034 m up its z)")
      ->transform(CLI::CheckedTransformer(
          std::map<std::string, PoseConvention>{{"dkgrasp", PoseConvention::kDkgrasp},
                                                {"acronym-panda", PoseConvention::kAcronymPanda}},
          CLI::ignore_case))
      ->default_str("dkgrasp");
  addOutputFolder(command, options->out_dir);
  addAnalysisFlags(cli, command, options->analysis);
}

}  // namespace dk
