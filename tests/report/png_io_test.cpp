#include "skyleaf/report/png_io.h"

#include "skyleaf/core/atomic_file.h"
#include "skyleaf/core/error.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace skyleaf {
namespace {

std::string fresh_dir(const std::string& name) {
  const std::string dir = testing::TempDir() + "skyleaf_png_test_" + name;
  std::filesystem::remove_all(dir);
  make_directories(dir);
  return dir;
}

RgbImage pattern(int width, int height) {
  RgbImage image = make_rgb_image(width, height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      image.set(x, y, Rgb{static_cast<std::uint8_t>(x * 37), static_cast<std::uint8_t>(y * 11),
                          static_cast<std::uint8_t>((x ^ y) * 5)});
  return image;
}

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void expect_input_error_naming(const std::string& path) {
  try {
    read_png(path);
    ADD_FAILURE() << "no exception for " << path;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

TEST(PngIo, RoundTripKeepsPixels) {
  const std::string path = fresh_dir("roundtrip") + "/p.png";
  const RgbImage image = pattern(31, 17);
  write_png(path, image);
  const RgbImage back = read_png(path);
  EXPECT_EQ(back.width, 31);
  EXPECT_EQ(back.height, 17);
  EXPECT_EQ(back.rgb, image.rgb);
}

TEST(PngIo, WriteLeavesNoTemporaryFiles) {
  const std::string dir = fresh_dir("no_tmp");
  write_png(dir + "/a.png", pattern(4, 4));
  write_png(dir + "/a.png", pattern(5, 5));
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    names.push_back(entry.path().filename().string());
  EXPECT_EQ(names, std::vector<std::string>{"a.png"});
  EXPECT_EQ(read_png(dir + "/a.png").width, 5);
}

TEST(PngIo, TruncatedFileThrowsInputErrorNamingIt) {
  const std::string dir = fresh_dir("truncated");
  write_png(dir + "/good.png", pattern(64, 64));
  const std::string bytes = read_bytes(dir + "/good.png");
  ASSERT_GT(bytes.size(), 100u);
  const std::string half = dir + "/half.png";
  std::ofstream(half, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  expect_input_error_naming(half);
  const std::string header_only = dir + "/header_only.png";
  std::ofstream(header_only, std::ios::binary) << bytes.substr(0, 20);
  expect_input_error_naming(header_only);
}

TEST(PngIo, NonPngThrowsInputErrorNamingIt) {
  const std::string dir = fresh_dir("not_png");
  const std::string text = dir + "/text.png";
  std::ofstream(text) << "P3\n1 1\n255\n0 0 0\n";
  expect_input_error_naming(text);
  const std::string empty = dir + "/empty.png";
  std::ofstream{empty};
  expect_input_error_naming(empty);
  expect_input_error_naming(dir + "/missing.png");
}

TEST(PngIo, UnwritableDirectoryThrowsIoError) {
  EXPECT_THROW(write_png(fresh_dir("unwritable") + "/no/such/dir/a.png", pattern(2, 2)), IoError);
}

TEST(PngIo, EmptyImageIsABug) {
  EXPECT_THROW(write_png(fresh_dir("empty_image") + "/a.png", RgbImage{}), std::logic_error);
}

}  // namespace
}  // namespace skyleaf
