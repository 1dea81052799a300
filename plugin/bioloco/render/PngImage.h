#pragma once
/** @file PNG files as RGB bytes, rows bottom to top (VTK's order): read back (tests, checks) and written
 * atomically (composed images such as a two-row filmstrip). */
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

/** Writes `image` as an RGB PNG atomically (io/AtomicFile.h). */
void writePng(const std::string& path, const RgbImage& image);

/** `top` above `bottom` (equal widths; throws std::invalid_argument otherwise). */
RgbImage stackVertically(const RgbImage& top, const RgbImage& bottom);

}  // namespace bioloco
