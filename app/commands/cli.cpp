#include "app/commands/cli.h"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <functional>
#include <iostream>
#include <new>
#include <string>
#include <string_view>

#include "app/commands/analyze_command.h"
#include "app/commands/batch_command.h"
#include "app/commands/eval_command.h"
#include "app/commands/ground_truth_command.h"
#include "app/commands/report_command.h"
#include "app/commands/run_command.h"
#include "app/commands/score_command.h"
#include "app/commands/sheet_command.h"
#include "app/commands/turntable_command.h"
#include "app/files/output_files.h"
#include "core/util/errors.h"

namespace dk {

int runCli(int argc, char** argv) {
  CLI::App app{"dkgrasp: two-finger grasps from Direction Kernels (Adán et al. 2013)"};
  app.set_version_flag("--version", std::string("dkgrasp ") + DKGRASP_VERSION);
  app.require_subcommand(1);
  std::function<int()> run;
  addAnalyzeCommand(app, run);
  addSheetCommand(app, run);
  addRunCommand(app, run);
  addReportCommand(app, run);
  addBatchCommand(app, run);
  addScoreCommand(app, run);
  addTurntableCommand(app, run);
  addEvalCommand(app, run);
  addGroundTruthCommand(app, run);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "dkgrasp: " << printableLine(e.what()) << " (see --help)\n";
    return kExitUsage;
  }
  try {
    return run ? run() : kExitUsage;
  } catch (const UsageError& e) {
    std::cerr << "dkgrasp: " << printableLine(e.what()) << "\n";
    return kExitUsage;
  } catch (const InputError& e) {
    std::cerr << "dkgrasp: " << printableLine(e.what()) << "\n";
    return kExitBadInput;
  } catch (const OutputError& e) {
    std::cerr << "dkgrasp: " << printableLine(e.what()) << "\n";
    return kExitOutput;
  } catch (const std::bad_alloc&) {
    std::cerr << "dkgrasp: out of memory\n";
    return kExitInternal;
  } catch (const std::exception& e) {
    std::cerr << "dkgrasp: internal error: " << printableLine(e.what()) << "\n";
    return kExitInternal;
  }
}

}  // namespace dk
