#include "render/image.hpp"

#include <stb_image.h>
#include <stb_image_write.h>

#include <cstdlib>
#include <stdexcept>

#include "core/csv.hpp"
#include "core/errors.hpp"

namespace animat::render {

std::string encode_png(const Image& img, int level) {
  std::string out;
  // stbi_write_png_compression_level is a global of libstb; PNG writing happens on one thread
  // at a time in this program (the capture worker), and every writer sets the same value.
  stbi_write_png_compression_level = level;
  auto sink = [](void* ctx, void* data, int size) { static_cast<std::string*>(ctx)->append(static_cast<const char*>(data), size); };
  if (!stbi_write_png_to_func(sink, &out, img.width, img.height, 4, img.rgba.data(), img.width * 4))
    throw std::runtime_error("PNG encoding failed");
  return out;
}

void write_png(const Image& img, const std::string& path, int level) {
  const std::string bytes = encode_png(img, level);
  AtomicFile f(path);
  f.write(bytes);
  f.commit();
}

Image read_png(const std::string& path) {
  int w = 0, h = 0, n = 0;
  unsigned char* data = stbi_load(path.c_str(), &w, &h, &n, 4);
  if (!data) throw InputError(path, std::string("cannot read PNG: ") + (stbi_failure_reason() ? stbi_failure_reason() : "unknown"));
  Image img;
  img.width = w;
  img.height = h;
  img.rgba.assign(data, data + static_cast<size_t>(w) * h * 4);
  stbi_image_free(data);
  return img;
}

ImageDiff compare(const Image& a, const Image& b, int tolerance) {
  if (a.width != b.width || a.height != b.height) throw std::invalid_argument("compare: image sizes differ");
  ImageDiff d;
  const size_t n = static_cast<size_t>(a.width) * a.height;
  for (size_t i = 0; i < n; ++i) {
    int m = 0;
    for (int c = 0; c < 4; ++c) m = std::max(m, std::abs(int(a.rgba[i * 4 + c]) - int(b.rgba[i * 4 + c])));
    d.max_channel_diff = std::max(d.max_channel_diff, m);
    if (m > tolerance) ++d.pixels_over;
  }
  d.fraction_over = n ? static_cast<double>(d.pixels_over) / n : 0.0;
  return d;
}

}  // namespace animat::render
