// PNG round trip and errors.
#include "render/image.h"

#include <doctest/doctest.h>

#include <filesystem>
#include <stdexcept>

namespace chutesim::render {

TEST_CASE("a PNG written and read back gives the same pixels") {
  Image im(37, 21);
  for (int y = 0; y < im.height; ++y) {
    for (int x = 0; x < im.width; ++x) {
      std::uint8_t* p = im.pixel(x, y);
      p[0] = static_cast<std::uint8_t>(x * 7);
      p[1] = static_cast<std::uint8_t>(y * 11);
      p[2] = static_cast<std::uint8_t>((x * y) & 0xff);
      p[3] = static_cast<std::uint8_t>(255 - x);
    }
  }
  const auto path = (std::filesystem::temp_directory_path() / "chutesim_image_test.png").string();
  writePng(im, path);
  const Image back = readPng(path);
  std::filesystem::remove(path);
  CHECK(back.width == im.width);
  CHECK(back.height == im.height);
  CHECK(back.rgba == im.rgba);
}

TEST_CASE("PNG errors name the path") {
  const Image im(4, 4);
  CHECK_THROWS_WITH_AS(writePng(im, "/nonexistent-dir/x.png"), doctest::Contains("/nonexistent-dir/x.png"),
                       std::runtime_error);
  CHECK_THROWS_WITH_AS(readPng("/nonexistent-dir/y.png"), doctest::Contains("/nonexistent-dir/y.png"),
                       std::runtime_error);
  const std::string empty = (std::filesystem::temp_directory_path() / "chutesim_empty.png").string();
  CHECK_THROWS_AS(writePng(Image(), empty), std::runtime_error);  // an empty image is refused, nothing written
  CHECK_FALSE(std::filesystem::exists(empty));
}

}  // namespace chutesim::render
