// The pieces of the small CSV files dkgrasp reads (contact pairs, gripper poses): trimmed
// fields split at commas, and numbers that must fill their whole field.
#pragma once

#include <optional>
#include <string_view>
#include <vector>

namespace dk {

/// `s` without leading and trailing spaces, tabs and carriage returns.
std::string_view trimmedField(std::string_view s);

/// The comma-separated fields of `row`, each trimmed.
std::vector<std::string_view> csvFields(std::string_view row);

/// The field as a double, or nothing unless the whole field is one number (a leading '+' is
/// allowed; NaN and Inf parse, and are refused by the caller).
std::optional<double> csvNumber(std::string_view field);

}  // namespace dk
