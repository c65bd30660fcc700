#include "app/commands/score_command.h"

#include <iostream>
#include <memory>

#include "app/commands/analyze_command.h"
#include "app/files/analysis_files.h"
#include "app/files/analysis_json.h"
#include "app/files/contact_pairs_file.h"
#include "app/files/json_text.h"
#include "app/files/output_files.h"
#include "app/files/score_json.h"
#include "app/pipeline/pair_scores.h"

namespace dk {

int runScore(const ScoreCommandOptions& options) {
  validate(options.analysis);
  const std::vector<ContactPair> pairs = readContactPairs(options.pairs_path);
  Analysis analysis = analyze(options.analysis);
  if (pairs.empty()) analysis.warnings.push_back(options.pairs_path + ": no pairs to score");
  const std::vector<PairScore> scores = scoreContactPairs(analysis, pairs);
  const std::string text = dumpJson(scoresToJson(analysis, options.pairs_path, scores));
  const std::filesystem::path dir =
      options.out_dir.empty() ? defaultOutputDir(options.analysis.mesh_path) : options.out_dir;
  ensureDirectory(dir);
  writeFileAtomically(dir / "score.json", text);
  printWarnings(analysis);
  std::cout << (dir / "score.json").string() << "\n";
  return 0;
}

void addScoreCommand(CommandLine& cli) {
  auto options = std::make_shared<ScoreCommandOptions>();
  CLI::App* command = cli.addCommand(
      "score", "Score contact pairs from another planner (features, F, epsilon): DIR/score.json",
      [options] { return runScore(*options); });
  addMeshArgument(cli, command, options->analysis.mesh_path)->required();
  command
      ->add_option("--pairs", options->pairs_path,
                   "contact pairs, input frame: CSV (header px,py,pz,qx,qy,qz) or JSON "
                   "({\"pairs\": [{\"p\": [x,y,z], \"q\": [x,y,z]}]})")
      ->required();
  addOutputFolder(command, options->out_dir);
  addAnalysisFlags(cli, command, options->analysis);
}

}  // namespace dk
