#include "io/durable_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <signal.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace liq::io {
namespace {

void fsync_path(const std::string& path, int flags) {
  const int fd = ::open(path.c_str(), flags);
  if (fd < 0) throw std::runtime_error(path + ": cannot open to sync: " + std::strerror(errno));
  const int rc = ::fsync(fd);
  const int err = errno;
  ::close(fd);
  if (rc != 0) throw std::runtime_error(path + ": fsync failed: " + std::strerror(err));
}

// The injected fault (LIQ_FAIL_WRITE=N:ENOSPC|EIO): the commit to fail and its errno; 0 = none.
struct Injected {
  long at = 0;
  int err = 0;
};
Injected injected() {
  static const Injected f = [] {
    Injected i;
    const char* v = std::getenv("LIQ_FAIL_WRITE");
    if (!v) return i;
    const std::string s = v;
    const auto colon = s.find(':');
    i.at = std::atol(s.substr(0, colon).c_str());
    const std::string e = colon == std::string::npos ? "EIO" : s.substr(colon + 1);
    i.err = e == "ENOSPC" ? ENOSPC : e == "KILL" ? -1 : EIO;
    return i;
  }();
  return f;
}
std::atomic<long> g_commits{0};

}  // namespace

void commit_file(const std::string& tmp, const std::string& path) {
  try {
    if (const Injected f = injected(); f.at > 0 && ++g_commits == f.at) {
      if (f.err < 0) ::kill(::getpid(), SIGKILL);
      throw std::runtime_error(path + ": cannot write: " + std::strerror(f.err) + " (injected by LIQ_FAIL_WRITE)");
    }
    fsync_path(tmp, O_RDONLY);
    if (std::rename(tmp.c_str(), path.c_str()) != 0)
      throw std::runtime_error(path + ": cannot rename into place: " + std::strerror(errno));
  } catch (...) {
    std::remove(tmp.c_str());
    throw;
  }
  const auto dir = std::filesystem::path(path).parent_path();
  fsync_path(dir.empty() ? "." : dir.string(), O_RDONLY | O_DIRECTORY);
}

}  // namespace liq::io
