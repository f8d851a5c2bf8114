#pragma once
// Durable replacement of a file: the new content was written to `tmp`; it is fsync'd, renamed
// over `path` (atomic on POSIX) and the directory entry fsync'd, so after a crash at any
// moment `path` holds either the old content or the whole new one, never half of either.
#include <string>

namespace liq::io {

void commit_file(const std::string& tmp, const std::string& path);

}  // namespace liq::io
