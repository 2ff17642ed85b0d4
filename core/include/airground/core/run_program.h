#pragma once
// Runs another program (gnuplot for the reports) without a shell: the arguments and the
// working directory are passed as they are, so a folder named "it's here" needs no quoting.

#include <string>
#include <vector>

#include "airground/core/result.h"

namespace airground {

struct ProgramRun {
  std::string program;            ///< a path, or a name looked up in PATH
  std::vector<std::string> args;  ///< without the program itself
  std::string directory;          ///< working directory of the program; empty: ours
  std::string stderr_file;        ///< its standard error goes there (truncated; relative to
                                  ///< our working directory); empty: ours
};

/// Runs the program and waits for it. Returns its exit status (0: success; 128 + N when
/// signal N ended it), or an error naming the program when it could not be started.
Result<int> runProgram(const ProgramRun& run);

}  // namespace airground
