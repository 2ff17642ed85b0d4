#include "airground/core/input_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <system_error>

#include <unistd.h>

namespace airground {

namespace fs = std::filesystem;

Status checkInputFile(const std::string& path, std::uintmax_t max_bytes) {
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);  // follows links
  if (ec || !fs::exists(status)) {
    if (ec && ec != std::errc::no_such_file_or_directory) return makeError(path + ": " + ec.message());
    return makeError(path + ": no such file");
  }
  if (fs::is_directory(status)) return makeError(path + ": is a folder, not a file");
  if (!fs::is_regular_file(status)) {
    return makeError(path + ": is not a regular file (a fifo, device or socket)");
  }
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) return makeError(path + ": " + ec.message());
  if (size > max_bytes) {
    return makeError(path + ": " + std::to_string(size) + " bytes, more than the limit of " +
                     std::to_string(max_bytes));
  }
  return okStatus();
}

Result<std::string> readInputFile(const std::string& path, std::uintmax_t max_bytes) {
  if (const Status ok = checkInputFile(path, max_bytes); !ok) return ok.error();
  std::ifstream in(path, std::ios::binary);
  if (!in) return makeError(path + ": cannot be opened: " + std::strerror(errno));
  std::string content;
  // Read at most max_bytes + 1 even if the file grew since it was checked.
  char buffer[1 << 16];
  while (in && content.size() <= max_bytes) {
    in.read(buffer, sizeof buffer);
    content.append(buffer, static_cast<size_t>(in.gcount()));
  }
  if (in.bad()) return makeError(path + ": read error");
  if (content.size() > max_bytes) {
    return makeError(path + ": more than the limit of " + std::to_string(max_bytes) + " bytes");
  }
  return content;
}

Status checkOutputFile(const std::string& path) {
  const fs::path p(path);
  const fs::path folder = p.has_parent_path() ? p.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) return makeError(path + ": cannot write: folder '" + folder.string() + "' does not exist");
  if (::access(folder.c_str(), W_OK | X_OK) != 0)
    return makeError(path + ": cannot write: folder '" + folder.string() + "' is not writable");
  if (fs::is_directory(p, ec)) return makeError(path + ": cannot write: it is a folder");
  return okStatus();
}

Status checkOutputFiles(std::initializer_list<std::string> paths) {
  for (const std::string& path : paths) {
    if (path.empty()) continue;
    if (Status writable = checkOutputFile(path); !writable) return writable;
  }
  return okStatus();
}

Status prepareOutputFolder(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return makeError(dir + ": cannot create the folder (" + ec.message() + ")");
  if (!fs::is_directory(dir, ec)) return makeError(dir + ": is not a folder");
  if (::access(dir.c_str(), W_OK | X_OK) != 0)
    return makeError(dir + ": the folder is not writable (" + std::strerror(errno) + ")");
  return okStatus();
}

Status writeFileAtomically(const std::string& path, std::string_view content) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) return makeError(path + ": is a folder, cannot write a file over it");
  const fs::path target(path);
  const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
  if (!fs::is_directory(folder, ec)) return makeError(path + ": folder " + folder.string() + " does not exist");
  const fs::path temporary =
      folder / ("." + target.filename().string() + ".tmp-" + std::to_string(::getpid()));
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) return makeError(path + ": cannot be written: " + std::strerror(errno));
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    if (!out) {
      out.close();
      fs::remove(temporary, ec);
      return makeError(path + ": write error (disk full?)");
    }
  }
  fs::rename(temporary, target, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
    return makeError(path + ": cannot be written: " + ec.message());
  }
  return okStatus();
}

}  // namespace airground
