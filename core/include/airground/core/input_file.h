#pragma once
// Files a user names: what the project reads from them and how it writes its results.
//
// Every reader of a user's file goes through readInputFile (or checkInputFile when a library
// opens the file itself), so that a folder, a fifo, a device such as /dev/zero or a file far
// larger than any valid input is refused at once with one line naming the path, instead of
// a library's exception text or a read that never ends. Results are written with
// writeFileAtomically, so that a run refused or killed halfway never leaves a file that
// looks complete.

#include <cstdint>
#include <initializer_list>
#include <string>
#include <string_view>

#include "airground/core/result.h"

namespace airground {

/// Largest text input read by default (a world file, a camera file, a dataset's truth …):
/// 64 MiB. The largest valid input the project writes, the ground truth of a 100 000-frame
/// dataset, is about 40 MiB.
inline constexpr std::uintmax_t kMaxTextInputBytes = std::uintmax_t{64} << 20;

/// Ok when `path` names an existing regular file (links followed) of at most max_bytes;
/// else one line naming the path: "PATH: no such file", "PATH: is a folder, not a file",
/// "PATH: is not a regular file (a fifo, device or socket)", "PATH: N bytes, more than the
/// limit of M".
Status checkInputFile(const std::string& path, std::uintmax_t max_bytes = kMaxTextInputBytes);

/// The whole content of a file that passes checkInputFile; an error naming the path when
/// it cannot be opened or read.
Result<std::string> readInputFile(const std::string& path,
                                  std::uintmax_t max_bytes = kMaxTextInputBytes);

/// Ok when a file can be written at `path`: its folder exists and is writable, and `path`
/// is not a folder. Commands check their output files with it before the work whose result
/// they hold, so that a path that cannot be written is refused at once, not after the work.
/// Errors: "PATH: cannot write: folder 'F' does not exist", "… folder 'F' is not writable",
/// "PATH: cannot write: it is a folder".
Status checkOutputFile(const std::string& path);

/// checkOutputFile on each of `paths` that is not empty (an output not asked for); the
/// first error.
Status checkOutputFiles(std::initializer_list<std::string> paths);

/// Creates the folder `dir` (and its parents) when missing; ok when it is then a writable
/// folder, else "DIR: cannot create the folder (REASON)", "DIR: is not a folder" or "DIR:
/// the folder is not writable (REASON)". For an output folder, before the work.
Status prepareOutputFolder(const std::string& dir);

/// Writes `content` to `path` so that `path` either keeps what it had or holds all of
/// `content`: it is written to a temporary file in the same folder, flushed, then renamed
/// over `path`. The error names `path`.
Status writeFileAtomically(const std::string& path, std::string_view content);

}  // namespace airground
