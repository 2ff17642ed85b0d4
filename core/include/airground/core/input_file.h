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

/// Writes `content` to `path` so that `path` either keeps what it had or holds all of
/// `content`: it is written to a temporary file in the same folder, flushed, then renamed
/// over `path`. The error names `path`.
Status writeFileAtomically(const std::string& path, std::string_view content);

}  // namespace airground
