#pragma once
/** @file Atomic result files: a reader sees either the old complete file or the new complete file. */
#include <string>
#include <vector>

namespace bioloco {

/** Writes `text` to `path` atomically: a temporary file in the same folder (temporaryPathFor(path)), fsync'ed,
 *  then rename(2)d over `path`. Creates missing parent folders. Throws std::runtime_error naming the path on
 *  failure. */
void writeFileAtomically(const std::string& path, const std::string& text);

/** The temporary name of `path` for this process: `path.tmp.PID` (also used for staging folders, e.g. the vtp
 *  export's frames). A process killed while writing leaves it behind. */
std::string temporaryPathFor(const std::string& path);

/** Removes what killed writers left in `dir` (not in its subfolders): files and folders named `NAME.tmp.PID`
 *  whose PID is not a running process. Returns the removed paths. Call it while holding the folder's FolderLock,
 *  so no live writer of the folder is affected; the temporaries of running processes (this one, or e.g. an
 *  export into the same folder) are kept. PIDs are checked on this host only. */
std::vector<std::string> removeStaleTemporaryFiles(const std::string& dir);

}  // namespace bioloco
