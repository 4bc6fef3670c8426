#pragma once
/// @file error.hpp
/// @brief The two kinds of failure bitsim reports to its user.
///
/// Validate at the boundary, assert inside: everything that enters from a
/// file, a config or the command line is checked where it enters and, when wrong, raises an
/// `InputError` whose message names the file, field or value at fault. The CLI prints the
/// message on one line and exits with code 2. A run that fails for any other reason (an engine
/// operation that cannot complete) raises `RunError`, exit code 1; one the user stops raises
/// `Cancelled`, exit code 130.

#include <stdexcept>
#include <string>

namespace bitsim::core {

/// Bad input: a config, a mesh, a value. The message is complete and names the culprit.
class InputError : public std::runtime_error {
public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

/// A run that could not complete (an engine failure, a cancelled run, an unwritable folder).
class RunError : public std::runtime_error {
public:
  explicit RunError(const std::string& message) : std::runtime_error(message) {}
};

/// A run the user stopped (Ctrl-C, SIGINT): the CLI exits with 130, as the shell reports a
/// process that SIGINT ended. The message says where it stopped.
class Cancelled : public RunError {
public:
  explicit Cancelled(const std::string& message) : RunError(message) {}
};

}  // namespace bitsim::core
