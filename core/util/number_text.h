// Numbers as text, for messages, captions and pages: the few forms the project prints.
#pragma once

#include <string>

namespace dk {

/// `value` with `digits` significant digits, as printf's %.*g ("0.0123", "1.5e+06").
std::string significantDigits(double value, int digits = 3);

/// `value` with `decimals` digits after the point, as printf's %.*f; a negative value that
/// rounds to zero prints without its sign ("0.00", not "-0.00").
std::string fixedDigits(double value, int decimals);

/// `value` with 15 significant digits, as printf's %.15g: an option's value as the user typed
/// it ("0.5", "100", "1e-07"), where std::to_string would print "100.000000".
std::string exactDigits(double value);

}  // namespace dk
