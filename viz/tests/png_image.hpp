// Reading back a PNG the pictures wrote, through cairo, to check pixels in tests.
#pragma once

#include <cairo.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "jl2p/util/read_file.hpp"

namespace jl2p::testing {

struct Rgb8 {
  int r, g, b;
};

class PngImage {
 public:
  // Fails the test (ADD_FAILURE) and stays 0 x 0 when the file is not a PNG cairo can read.
  explicit PngImage(const std::filesystem::path& path) {
    cairo_surface_t* surface = cairo_image_surface_create_from_png(path.c_str());
    if (cairo_surface_status(surface) != CAIRO_STATUS_SUCCESS) {
      ADD_FAILURE() << path << ": " << cairo_status_to_string(cairo_surface_status(surface));
      cairo_surface_destroy(surface);
      return;
    }
    width_ = cairo_image_surface_get_width(surface);
    height_ = cairo_image_surface_get_height(surface);
    const int stride = cairo_image_surface_get_stride(surface);
    const unsigned char* data = cairo_image_surface_get_data(surface);
    pixels_.resize(static_cast<std::size_t>(width_ * height_));
    for (int y = 0; y < height_; ++y) {
      for (int x = 0; x < width_; ++x) {
        std::uint32_t argb;  // native-endian 32-bit ARGB, as cairo stores it
        std::memcpy(&argb, data + y * stride + 4 * x, 4);
        pixels_[static_cast<std::size_t>(y * width_ + x)] = {static_cast<int>((argb >> 16) & 0xff),
                                                             static_cast<int>((argb >> 8) & 0xff),
                                                             static_cast<int>(argb & 0xff)};
      }
    }
    cairo_surface_destroy(surface);
  }

  int width() const { return width_; }
  int height() const { return height_; }
  Rgb8 at(int x, int y) const { return pixels_[static_cast<std::size_t>(y * width_ + x)]; }

  // Pixels in [x0, x1) x [y0, y1) for which `match` holds.
  int count(int x0, int y0, int x1, int y1, const std::function<bool(Rgb8)>& match) const {
    int n = 0;
    for (int y = std::max(0, y0); y < std::min(height_, y1); ++y) {
      for (int x = std::max(0, x0); x < std::min(width_, x1); ++x) n += match(at(x, y)) ? 1 : 0;
    }
    return n;
  }
  int count(const std::function<bool(Rgb8)>& match) const {
    return count(0, 0, width_, height_, match);
  }

 private:
  int width_ = 0, height_ = 0;
  std::vector<Rgb8> pixels_;
};

// Within `tolerance` of (r, g, b) in every channel.
inline std::function<bool(Rgb8)> near_color(int r, int g, int b, int tolerance = 12) {
  return [=](Rgb8 p) {
    return std::abs(p.r - r) <= tolerance && std::abs(p.g - g) <= tolerance &&
           std::abs(p.b - b) <= tolerance;
  };
}
inline bool not_white(Rgb8 p) {
  return p.r < 250 || p.g < 250 || p.b < 250;
}

// The file starts with the 8-byte PNG signature.
inline bool has_png_signature(const std::filesystem::path& path) {
  return read_file(path).rfind("\x89PNG\r\n\x1a\n", 0) == 0;
}

}  // namespace jl2p::testing
