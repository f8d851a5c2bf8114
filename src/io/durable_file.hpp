#pragma once
// Durable replacement of a file: the new content was written to `tmp`; it is fsync'd, renamed
// over `path` (atomic on POSIX) and the directory entry fsync'd, so after a crash at any
// moment `path` holds either the old content or the whole new one, never half of either.
// A failure (a full disk, a failing device: fsync reports both) throws naming `path` and the
// system's reason, removes `tmp` and leaves `path` as it was.
//
// Fault injection for tests: with LIQ_FAIL_WRITE=N:ENOSPC (or N:EIO) in the environment the Nth
// commit of this process fails so, as a disk that fills up or fails at that moment would;
// N:KILL kills the process with SIGKILL in the Nth commit, its new content written but not
// yet in place (a SIGKILL in the middle of writing a file).
#include <string>

namespace liq::io {

void commit_file(const std::string& tmp, const std::string& path);

}  // namespace liq::io
