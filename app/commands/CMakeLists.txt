# The command line: one file per subcommand, each mapping its flags to option fields and
# calling the stages; cli.cpp maps errors to exit codes.
dkgrasp_add_stage(dkgrasp_commands
  PUBLIC dkgrasp_report CLI11::CLI11
  PRECOMPILE ${DKGRASP_APP_PRECOMPILE} <CLI/CLI.hpp>)
target_compile_definitions(dkgrasp_commands PUBLIC DKGRASP_VERSION="${PROJECT_VERSION}"
                                                   DKGRASP_SAMPLES_DIR="${PROJECT_SOURCE_DIR}/samples")
