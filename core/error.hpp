#pragma once
// Errors that reach the user. The command line maps them to exit codes (docs/cli.md):
//   InputError      -> 2  (a bad scene, file, key, unit or value; raised before any work starts)
//   SimulationError -> 1  (the run itself failed: it diverged, left a table's range, CVODE gave up)
#include <stdexcept>
#include <string>

namespace drillsim {

/// Bad input. The message names the file, the line and the key wherever they are known.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The simulation failed while running (divergence, solver failure, cutter bottomed out, ...).
/// The message names when (step, time) and the likely cause.
class SimulationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace drillsim
