// The one reader of numbers written as text, for the host programs' command
// lines and data files: the whole string must be the number.
#pragma once

#include <string>

namespace mppi_vs::sim {

/// A finite decimal number (strtod syntax), nothing before or after it.
bool parse_double(const std::string& s, double& out);

/// A base-10 integer in [lo, hi], nothing before or after it.
bool parse_integer(const std::string& s, long lo, long hi, long& out);

/// x rounded to 9 significant digits (what the JSON lines have always held),
/// so that a JSON writer's shortest decimal for it is that rounding.
/// Non-finite x is returned as it is.
double to_9_digits(double x);

}  // namespace mppi_vs::sim
