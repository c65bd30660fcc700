#include "app/commands/cli.h"

#include "app/commands/analyze_command.h"
#include "app/commands/batch_command.h"
#include "app/commands/command_line.h"
#include "app/commands/eval_command.h"
#include "app/commands/ground_truth_command.h"
#include "app/commands/report_command.h"
#include "app/commands/run_command.h"
#include "app/commands/score_command.h"
#include "app/commands/sheet_command.h"
#include "app/commands/turntable_command.h"

namespace dk {

int runCli(int argc, char** argv) {
  CommandLine cli;
  addAnalyzeCommand(cli);
  addSheetCommand(cli);
  addRunCommand(cli);
  addReportCommand(cli);
  addBatchCommand(cli);
  addScoreCommand(cli);
  addTurntableCommand(cli);
  addEvalCommand(cli);
  addGroundTruthCommand(cli);
  return cli.run(argc, argv);
}

}  // namespace dk
