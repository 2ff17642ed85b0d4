#pragma once
// A temporary folder that belongs to this test process alone. ctest runs every test in a
// process of its own and `ctest -j` runs several at once, so a fixed name under /tmp would
// be removed and rewritten by two tests at the same time.

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <system_error>
#include <string>

namespace airground::test {

inline std::filesystem::path processTempDir() {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("airground-test-" + std::to_string(::getpid()));
  static pid_t made_for = 0;  // a forked child makes its own
  if (made_for != ::getpid()) {
    // A folder of that name can only be a leftover of an earlier process with this id
    // (killed before its atexit ran); start empty.
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    made_for = ::getpid();
    // Removed when the test process ends, whatever the test left in it.
    std::atexit([] {
      std::error_code ignored;
      std::filesystem::remove_all(std::filesystem::temp_directory_path() /
                                      ("airground-test-" + std::to_string(::getpid())),
                                  ignored);
    });
  }
  return dir;
}

/// A new, empty folder under processTempDir(), named prefix_N (N counts calls).
inline std::filesystem::path uniqueTempDir(const std::string& prefix) {
  static int count = 0;  // tests run on one thread; the process id keeps processes apart
  const std::filesystem::path dir = processTempDir() / (prefix + "_" + std::to_string(count++));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace airground::test
