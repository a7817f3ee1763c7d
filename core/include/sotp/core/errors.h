#pragma once
/// @file errors.h
/// The two error channels of sotp. A caller's mistake (bad dimensions, an unknown name, a malformed
/// config, a limit that cannot be met) throws `InputError`, whose message names the offending field
/// and value. A solver that ran and failed is not an exception: it is a result with a status.

#include <stdexcept>
#include <string>

namespace sotp {

/// Thrown for invalid user input. The CLI maps it to exit code 2 and writes nothing.
class InputError : public std::invalid_argument {
 public:
  explicit InputError(const std::string& what) : std::invalid_argument(what) {}
};

/// Thrown when a model or user callback produces a non-finite value where one is required, or an
/// internal numerical step fails in a way the caller must hear about.
class NumericalError : public std::runtime_error {
 public:
  explicit NumericalError(const std::string& what) : std::runtime_error(what) {}
};

/// A number for a message or a text file: `significant` digits (%g), and "inf" / "-inf" / "nan"
/// spelled out.
std::string MessageNumber(double value, int significant = 6);

}  // namespace sotp
