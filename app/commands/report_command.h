// `dkgrasp report MESH... -o DIR [--jobs N]`: every object's sheet, panels, turntable and
// analysis.json in DIR/<name>/, and DIR/index.html and DIR/report.md listing them all;
// `dkgrasp report --merge DIR... -o OUT`: the pages again, for the object folders of DIRs.
#pragma once

#include <string>

#include "app/commands/command_line.h"
#include "app/report/report_run.h"

namespace dk {

/// Registers the flags report and batch share: -o (required), --jobs, --verbose, the sheet's
/// and analysis' flags, --turntable-frames/-size/-layers.
void addReportFlags(CommandLine& cli, CLI::App* command, ReportRunOptions& options);

/// Validates every option (before any work) and sets options.object.fingerprint from the
/// flags given on `command`, except those that only steer the run (-o, --jobs, --shard, ...).
/// Throws UsageError or OptionError.
void prepareReport(const CLI::App& command, ReportRunOptions& options,
                   const std::string& first_mesh);

/// Registers `report`.
void addReportCommand(CommandLine& cli);

}  // namespace dk
