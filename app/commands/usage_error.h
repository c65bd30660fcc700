// A command line that cannot be run. The engine never throws it: an option out of range is an
// OptionError naming the option's field, which the command line rewrites with the flag typed.
#pragma once

#include <stdexcept>
#include <string>

namespace dk {

/// A missing or contradictory argument, or a flag that no option field stands behind
/// (--jobs): the message names the flag.
class UsageError : public std::runtime_error {
 public:
  explicit UsageError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace dk
