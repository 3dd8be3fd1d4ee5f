// A PNG that `doodle render` wrote, read back (stb_image) as RGB for the render tests to look at.
#pragma once
#include <stb/stb_image.h>

#include <cstdint>
#include <filesystem>
#include <vector>

namespace doodle::test {

struct Image {
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;
  const uint8_t* at(int x, int y) const { return &rgb[(size_t(y) * size_t(width) + size_t(x)) * 3]; }
};

// Empty (0 x 0) when the file is missing or not an image.
inline Image load_png(const std::filesystem::path& path) {
  Image image;
  int channels = 0;
  unsigned char* data = stbi_load(path.c_str(), &image.width, &image.height, &channels, 3);
  if (data) image.rgb.assign(data, data + size_t(image.width) * size_t(image.height) * 3);
  stbi_image_free(data);
  return image;
}

}  // namespace doodle::test
