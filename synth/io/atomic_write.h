#pragma once
// Writes a file so that readers see either the old content or the complete new one, never a
// half-written file (docs/decisions.md, "Outputs"):
//
//   1. create a temporary file in the same directory (mkstemp, so the rename stays within one
//      file system), 2. write all of `text`, 3. fsync it, 4. rename it over `path` (atomic on
//      POSIX), 5. fsync the directory (best effort) so the rename itself is durable.
//
// On any failure the temporary file is removed, `path` is left as it was, and a
// std::system_error naming the path and the failing step is thrown. The new file gets mode
// 0644 (mkstemp creates 0600). Not safe against two processes writing one path at once (the
// last rename wins, but each file is complete).

#include <string>

namespace ftc::io {

void WriteFileAtomically(const std::string& path, const std::string& text);

}  // namespace ftc::io
