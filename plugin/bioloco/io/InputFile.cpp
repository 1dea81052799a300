#include "bioloco/io/InputFile.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "bioloco/io/InputError.h"

namespace bioloco {

namespace {
constexpr std::uintmax_t kMiB = 1024 * 1024;
const char* kindName(InputFileKind kind) {
  switch (kind) {
    case InputFileKind::kYaml: return "YAML";
    case InputFileKind::kCsv: return "CSV";
    case InputFileKind::kText: return "text";
  }
  return "input";
}
}  // namespace

std::uintmax_t inputFileLimitBytes(InputFileKind kind) {
  switch (kind) {
    case InputFileKind::kYaml: return 16 * kMiB;
    case InputFileKind::kCsv: return 512 * kMiB;
    case InputFileKind::kText: return 64 * kMiB;
  }
  return 16 * kMiB;
}

std::string readInputFile(const std::string& path, InputFileKind kind) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open file");
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);  // no size (a pipe, /dev/stdin): read it
  const std::uintmax_t limit = inputFileLimitBytes(kind);
  if (!ec && size > limit)
    throw InputError(path + ": the file has " + std::to_string(size) + " bytes, more than the " +
                     std::to_string(limit / kMiB) + " MiB limit for " + kindName(kind) +
                     " files (docs/reliability.md); refusing to read it");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace bioloco
