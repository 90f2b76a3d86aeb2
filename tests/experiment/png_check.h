// Decodes the PNG files headless Chromium writes (8-bit RGB or RGBA, non-interlaced) into
// pixels, with zlib: enough to count the pixels of a colour in a screenshot.
#pragma once

#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include <zlib.h>

namespace shepherd::experiment::testing {

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  // width * height * 3
  std::string error;

  // Pixels within `tolerance` (per channel) of the colour "#rrggbb".
  int CountNear(const std::string& hex, int tolerance) const {
    const int r = std::stoi(hex.substr(1, 2), nullptr, 16), g = std::stoi(hex.substr(3, 2), nullptr, 16),
              b = std::stoi(hex.substr(5, 2), nullptr, 16);
    int n = 0;
    for (size_t i = 0; i + 2 < rgb.size(); i += 3) {
      n += std::abs(rgb[i] - r) <= tolerance && std::abs(rgb[i + 1] - g) <= tolerance &&
           std::abs(rgb[i + 2] - b) <= tolerance;
    }
    return n;
  }
};

inline Image DecodePng(const std::string& file) {
  Image img;
  auto u32 = [&](size_t at) {
    return (std::uint32_t(std::uint8_t(file[at])) << 24) | (std::uint32_t(std::uint8_t(file[at + 1])) << 16) |
           (std::uint32_t(std::uint8_t(file[at + 2])) << 8) | std::uint32_t(std::uint8_t(file[at + 3]));
  };
  if (file.size() < 8 || file.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0) {
    img.error = "not a PNG";
    return img;
  }
  size_t at = 8;
  int channels = 0;
  std::string idat;
  while (at + 8 <= file.size()) {
    const std::uint32_t length = u32(at);
    const std::string type = file.substr(at + 4, 4);
    if (at + 12 + length > file.size()) break;
    if (type == "IHDR") {
      img.width = static_cast<int>(u32(at + 8));
      img.height = static_cast<int>(u32(at + 12));
      const int depth = std::uint8_t(file[at + 16]), color = std::uint8_t(file[at + 17]);
      const int interlace = std::uint8_t(file[at + 20]);
      if (depth != 8 || interlace != 0 || (color != 2 && color != 6)) {
        img.error = "unsupported PNG format";
        return img;
      }
      channels = color == 2 ? 3 : 4;
    } else if (type == "IDAT") {
      idat += file.substr(at + 8, length);
    } else if (type == "IEND") {
      break;
    }
    at += 12 + length;
  }
  if (channels == 0) {
    img.error = "no IHDR";
    return img;
  }
  const size_t stride = static_cast<size_t>(img.width) * channels;
  std::vector<std::uint8_t> raw((stride + 1) * img.height);
  uLongf raw_size = raw.size();
  if (uncompress(raw.data(), &raw_size, reinterpret_cast<const Bytef*>(idat.data()), idat.size()) != Z_OK ||
      raw_size != raw.size()) {
    img.error = "bad image data";
    return img;
  }
  std::vector<std::uint8_t> prev(stride, 0), line(stride);
  img.rgb.reserve(static_cast<size_t>(img.width) * img.height * 3);
  for (int y = 0; y < img.height; ++y) {
    const std::uint8_t filter = raw[y * (stride + 1)];
    const std::uint8_t* src = &raw[y * (stride + 1) + 1];
    for (size_t x = 0; x < stride; ++x) {
      const int a = x >= size_t(channels) ? line[x - channels] : 0;
      const int b = prev[x];
      const int c = x >= size_t(channels) ? prev[x - channels] : 0;
      int value = src[x];
      switch (filter) {
        case 0: break;
        case 1: value += a; break;
        case 2: value += b; break;
        case 3: value += (a + b) / 2; break;
        case 4: {
          const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
          value += (pa <= pb && pa <= pc) ? a : (pb <= pc ? b : c);
          break;
        }
        default: img.error = "bad filter"; return img;
      }
      line[x] = static_cast<std::uint8_t>(value);
    }
    for (int x = 0; x < img.width; ++x) {
      for (int k = 0; k < 3; ++k) img.rgb.push_back(line[x * channels + k]);
    }
    std::swap(prev, line);
  }
  return img;
}

}  // namespace shepherd::experiment::testing
