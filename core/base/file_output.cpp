// Output files that are reported when they fail and never look complete when cut short
// (file_output.hpp).
#include "core/base/file_output.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "core/base/error.hpp"

namespace bitsim::core {

void write_file(const std::string& path, const std::function<void(std::ostream&)>& fill) {
  errno = 0;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw RunError(path + ": cannot create file" + (errno ? std::string(": ") + std::strerror(errno) : ""));
  fill(out);
  out.close();
  if (!out) throw RunError(path + ": cannot write file" + (errno ? std::string(": ") + std::strerror(errno) : ""));
  sync_to_disk(path);
}

void sync_to_disk(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  struct stat status {};
  // Only a regular file has a disk copy to wait for (not /dev/null, a pipe, a terminal); the
  // open does not wait for a pipe to have a writer.
  const bool synced = fd >= 0 && ::fstat(fd, &status) == 0 && (!S_ISREG(status.st_mode) || ::fsync(fd) == 0);
  const int error = errno;
  if (fd >= 0) ::close(fd);
  if (!synced) throw RunError(path + ": cannot write file to disk: " + std::strerror(error));
}

void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& fill) {
  const std::string staging = path + ".partial";
  std::error_code ec;
  try {
    write_file(staging, fill);
  } catch (...) {
    std::filesystem::remove(staging, ec);
    throw;
  }
  std::filesystem::rename(staging, path, ec);
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(staging, ignored);
    throw RunError(path + ": cannot move the new file into place: " + ec.message());
  }
}

}  // namespace bitsim::core
