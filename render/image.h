#pragma once
// An RGBA8 image, rows top-down (row 0 is the top of the picture), and its PNG file form.
#include <cstdint>
#include <string>
#include <vector>

namespace chutesim::render {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  // width * height * 4 bytes, top row first

  Image() = default;
  Image(int w, int h) : width(w), height(h), rgba(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4, 0) {}

  // The four bytes of pixel (x, y), y counted from the top.
  const std::uint8_t* pixel(int x, int y) const { return &rgba[(static_cast<std::size_t>(y) * width + x) * 4]; }
  std::uint8_t* pixel(int x, int y) { return &rgba[(static_cast<std::size_t>(y) * width + x) * 4]; }
};

// Writes `image` as an 8-bit RGBA PNG; any failure is a std::runtime_error naming `path`.
void writePng(const Image& image, const std::string& path);

// Reads any PNG into RGBA8; any failure is a std::runtime_error naming `path`.
Image readPng(const std::string& path);

}  // namespace chutesim::render
