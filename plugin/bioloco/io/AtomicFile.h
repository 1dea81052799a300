#pragma once
/** @file Atomic result files: a reader sees either the old complete file or the new complete file. */
#include <string>

namespace bioloco {

/** Writes `text` to `path` atomically: a temporary file in the same folder, fsync'ed, then rename(2)d over
 *  `path`. Creates missing parent folders. Throws std::runtime_error naming the path on failure. */
void writeFileAtomically(const std::string& path, const std::string& text);

}  // namespace bioloco
