// PNG in and out (stb_image_write / stb_image) and image comparison for golden tests.
#pragma once
#include <string>

#include "render/gl_renderer.hpp"

namespace animat::render {

// PNG bytes of an RGBA image (stb_image_write, compression level `level`, 1..9).
std::string encode_png(const Image& img, int level = 6);
// Writes through AtomicFile: the file appears complete or not at all (InputError naming it).
void write_png(const Image& img, const std::string& path, int level = 6);
// Reads a PNG as RGBA; InputError naming the file if unreadable.
Image read_png(const std::string& path);

struct ImageDiff {
  int max_channel_diff = 0;   // largest |a - b| over all channels of all pixels
  long pixels_over = 0;       // pixels with some channel differing by more than the tolerance
  double fraction_over = 0;   // pixels_over / pixel count
};
// Sizes must match (std::invalid_argument otherwise).
ImageDiff compare(const Image& a, const Image& b, int tolerance);

}  // namespace animat::render
