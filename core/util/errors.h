// The engine's exceptions: input data that cannot be used, and options out of range. The
// command line (app/commands/command_line.cpp) maps them to exit codes and names the flag of a
// field; its own UsageError is in app/commands/usage_error.h.
#pragma once

#include <stdexcept>
#include <string>

namespace dk {

/// Bad input data: carries the file name so the message names it ("FILE: problem").
class InputError : public std::runtime_error {
 public:
  InputError(const std::string& file, const std::string& problem)
      : std::runtime_error(file + ": " + problem), file_(file), problem_(problem) {}
  const std::string& file() const { return file_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string file_;
  std::string problem_;
};

/// An option outside its valid range, found by validation before any work is done. `field` is
/// the option's path in the options of the analysis ("model.level", "grasp.quality.mu",
/// "epsilon.cone_edges"), `problem` what is wrong with it ("must be in 2..6, got 7"); the
/// message is the two joined by a space, or directly where the problem starts with ':'.
class OptionError : public std::runtime_error {
 public:
  OptionError(const std::string& field, const std::string& problem)
      : std::runtime_error(joined(field, problem)), field_(field), problem_(problem) {}
  const std::string& field() const { return field_; }
  const std::string& problem() const { return problem_; }
  /// "NAME problem", or "NAME: ..." for a problem that starts with ':'.
  static std::string joined(const std::string& name, const std::string& problem) {
    return problem.rfind(':', 0) == 0 ? name + problem : name + " " + problem;
  }

 private:
  std::string field_;
  std::string problem_;
};

}  // namespace dk
