// The command line: `dkgrasp <command> ...`. main() only calls runCli.
#pragma once

namespace dk {

/// Parses the arguments, runs the command and returns the documented exit code (docs/cli.md).
/// Errors are reported as one line on stderr; never throws.
int runCli(int argc, char** argv);

}  // namespace dk
