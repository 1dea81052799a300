#pragma once
/** @file
 * The project's one text hash: 64-bit FNV-1a (Fowler–Noll–Vo) over the bytes of a text, written as 16 lower-case
 * hex digits. Used for the optimizer's problem fingerprint (model, muscle set and initial controller files) and
 * for the checksum line of its checkpoint. Not cryptographic: it detects accidental and hand edits, not tampering.
 *
 * The start value (offset basis) is 1469598103934665603, not FNV's published 14695981039346656037 (a digit was
 * lost when the hash was first written); the multiply-xor steps are FNV-1a's. It is kept because checkpoints
 * already on disk hold fingerprints made with it: changing it would make every such run refuse to resume.
 */
#include <cstdint>
#include <string>

namespace bioloco {

/** The hash of `text` as a number. */
std::uint64_t textHash64(const std::string& text);
/** The hash of `text` as 16 hex digits, e.g. "3b1f0c9a5d2e4f60". */
std::string textHash(const std::string& text);
/** textHash of a file's bytes, or "missing" when it cannot be read. */
std::string fileHash(const std::string& path);

}  // namespace bioloco
