#pragma once
/** @file Reading PNG files back (tests, checks): RGB bytes, rows bottom to top (VTK's order). */
#include <string>
#include <vector>

namespace bioloco {

struct RgbImage {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;   ///< width·height·3, rows bottom to top
  const unsigned char* at(int x, int y) const { return &rgb[3 * (std::size_t(y) * width + x)]; }
};

/** Reads a PNG (gray, RGB or RGBA; alpha dropped); throws std::runtime_error naming the file when unreadable. */
RgbImage readPng(const std::string& path);

}  // namespace bioloco
