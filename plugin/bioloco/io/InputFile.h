#pragma once
/** @file
 * The one place where input files are opened and read whole: a file larger than its kind's documented limit is
 * refused before it is read or parsed (bounded cost: a wrong path to a huge file, or a runaway writer, cannot make
 * bioloco allocate gigabytes or parse for minutes). Limits (docs/reliability.md, "Bounded cost"): YAML files
 * (models, muscle sets, controllers, scenarios, summary.yaml) 16 MiB — the largest shipped file is ~20 KiB;
 * CSV tables (time series, reference data) 512 MiB — a 1000 s run recorded at 100 Hz is ~150 MiB; other text
 * files (optimizer checkpoints) 64 MiB.
 */
#include <cstdint>
#include <string>

namespace bioloco {

enum class InputFileKind { kYaml, kCsv, kText };

/** Largest accepted size of a file of `kind` (bytes). */
std::uintmax_t inputFileLimitBytes(InputFileKind kind);

/** The file's contents. InputError "PATH: cannot open file" when it cannot be read, and "PATH: the file has N bytes,
 *  more than the L MiB limit for KIND files (docs/reliability.md); refusing to read it" when it is too large. */
std::string readInputFile(const std::string& path, InputFileKind kind);

}  // namespace bioloco
