#include "bioloco/io/TextHash.h"

#include <cstdio>
#include <fstream>
#include <sstream>

namespace bioloco {

std::uint64_t textHash64(const std::string& text) {
  std::uint64_t h = 1469598103934665603ull;  // see the header: kept for existing checkpoints
  for (char c : text) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  return h;
}

std::string textHash(const std::string& text) {
  char buf[20];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(textHash64(text)));
  return buf;
}

std::string fileHash(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "missing";
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return textHash(bytes.str());
}

}  // namespace bioloco
