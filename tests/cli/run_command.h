#pragma once
// Runs the `coif` binary under test as a child process and captures what it prints.
#include <string>
#include <vector>

namespace coif::test {

struct CommandResult {
  int status = -1;     ///< exit status, or -1 when the process did not exit normally
  std::string out;     ///< stdout
  std::string err;     ///< stderr
};

/// Path of the coif binary: environment COIF_BINARY, else the one built with this suite.
std::string coif_binary();

/// Runs coif with the given arguments (no shell: arguments are passed as they are), with
/// extra environment assignments "NAME=value" added to the current environment.
CommandResult run_coif(const std::vector<std::string>& args,
                       const std::vector<std::string>& extra_env = {});

}  // namespace coif::test
