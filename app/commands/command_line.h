// The command line every subcommand registers into: CLI11's app, the chosen command's action,
// and which flag sets which option field, so that an OptionError from the engine ("model.level
// must be in 2..6") reads with the flag the user typed ("--level must be in 2..6").
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <map>
#include <string>
#include <utility>

#include "core/util/errors.h"

namespace dk {

/// All subcommands, their flags, and what runs.
class CommandLine {
 public:
  CommandLine();

  /// Adds subcommand `name`; `action` runs once it was chosen and parsing succeeded, and
  /// returns the exit code.
  CLI::App* addCommand(const std::string& name, const std::string& description,
                       std::function<int()> action);

  /// Records that `option` of `command` sets the option field `field` (OptionError::field()).
  CLI::Option* bind(CLI::App* command, const std::string& field, CLI::Option* option);

  /// `command.add_option(flag, value, help)`, bound to `field`.
  template <typename T>
  CLI::Option* option(CLI::App* command, const std::string& field, const std::string& flag,
                      T& value, const std::string& help) {
    return bind(command, field, command->add_option(flag, value, help));
  }

  /// Parses the arguments and runs the chosen command: the documented exit code (docs/cli.md).
  /// Every error is one line on stderr; never throws.
  int run(int argc, char** argv);

  /// The message of `error` with the flag that sets its field on `command` in place of the
  /// field's name (the field's name where no flag sets it).
  std::string message(const CLI::App* command, const OptionError& error) const;

 private:
  CLI::App app_;
  std::function<int()> chosen_;
  std::map<std::pair<const CLI::App*, std::string>, std::string> flags_;
};

/// The MESH argument of a command that analyses one mesh, bound to "mesh_path".
CLI::Option* addMeshArgument(CommandLine& cli, CLI::App* command, std::string& mesh_path);

/// -o,--out: the output folder, `dkgrasp-out/<mesh name>` when not given.
CLI::Option* addOutputFolder(CLI::App* command, std::filesystem::path& out_dir);

}  // namespace dk
