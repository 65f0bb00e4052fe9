// Image files: sRGB encoding, PNG and EXR round trips, atomic writes and texture decoding.
#include "kdtrace/image_io.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <string>

#include "kdtrace/error.h"

namespace kdtrace {
namespace {

namespace fs = std::filesystem;

/// A fresh, empty folder per test, removed afterwards.
class ImageIo : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("kdtrace_image_io_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::vector<std::string> listing() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_)) names.push_back(e.path().filename());
    std::sort(names.begin(), names.end());
    return names;
  }
  void writeBytes(const std::string& name, const std::string& bytes) const {
    std::ofstream(dir_ / name, std::ios::binary) << bytes;
  }

  fs::path dir_;
};

Image testImage(int w, int h) {
  Image image;
  image.width = w;
  image.height = h;
  for (int i = 0; i < w * h; ++i)
    image.rgb.push_back({float(i) / float(w * h), 0.5f, i % 2 ? 2.0f : -0.25f});
  return image;
}

TEST(Srgb, EncodingOfKnownValues) {
  EXPECT_EQ(linearToSrgb8(0.0f), 0);
  EXPECT_EQ(linearToSrgb8(1.0f), 255);
  EXPECT_EQ(linearToSrgb8(0.5f), 188);
  EXPECT_EQ(linearToSrgb8(0.0031308f), 10);  // the end of the linear segment: 12.92·x·255
  EXPECT_EQ(linearToSrgb8(-1.0f), 0);
  EXPECT_EQ(linearToSrgb8(7.0f), 255);
  EXPECT_EQ(linearToSrgb8(std::numeric_limits<float>::quiet_NaN()), 0);
  EXPECT_EQ(packRgba8({1.0f, 0.5f, 0.0f}), 0xFF00BCFFu);
}

TEST_F(ImageIo, PngRoundTripKeepsThe8BitValuesAndLeavesNoTemporaryFile) {
  const Image image = testImage(5, 3);
  writeImage(dir_ / "out.png", image);
  EXPECT_EQ(listing(), std::vector<std::string>{"out.png"});
  const Image back = readImage(dir_ / "out.png");
  ASSERT_EQ(back.width, 5);
  ASSERT_EQ(back.height, 3);
  for (std::size_t i = 0; i < image.rgb.size(); ++i)
    for (int c = 0; c < 3; ++c)
      EXPECT_EQ(linearToSrgb8(back.rgb[i][c]), linearToSrgb8(image.rgb[i][c]))
          << "pixel " << i << " channel " << c << " wrote " << image.rgb[i][c];
}

TEST_F(ImageIo, ExrRoundTripIsExactIncludingAovs) {
  Image image = testImage(4, 2);
  for (int i = 0; i < 8; ++i) {
    image.depth.push_back(i == 3 ? std::numeric_limits<float>::infinity() : 0.1f * float(i));
    image.normal.push_back(glm::normalize(glm::vec3(float(i), 1.0f, -2.0f)));
    image.primId.push_back(i == 3 ? kdt::kNoHit : 16777217u + std::uint32_t(i));  // > 2^24
    image.instanceId.push_back(i % 2 ? 0xFFFFFFFFu : 33554435u * std::uint32_t(i));
  }
  writeImage(dir_ / "out.exr", image);
  EXPECT_EQ(listing(), std::vector<std::string>{"out.exr"});
  const Image back = readImage(dir_ / "out.exr");
  EXPECT_EQ(back.rgb, image.rgb);
  EXPECT_EQ(back.depth, image.depth);
  EXPECT_EQ(back.normal, image.normal);
  EXPECT_EQ(back.primId, image.primId);
  EXPECT_EQ(back.instanceId, image.instanceId);
}

TEST_F(ImageIo, FailedWriteLeavesNothingBehindAndNamesThePath) {
  const fs::path target = dir_ / "missing_folder" / "out.png";
  try {
    writeImage(target, testImage(2, 2));
    ADD_FAILURE() << "wrote into a missing folder";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), target.string());
  }
  EXPECT_TRUE(listing().empty());
  EXPECT_THROW(writeImage(dir_ / "out.jpg", testImage(2, 2)), InputError);
  EXPECT_THROW(writeImage(dir_ / "out", testImage(2, 2)), InputError);
  Image broken = testImage(2, 2);
  broken.width = 3;
  EXPECT_THROW(writeImage(dir_ / "out.png", broken), InputError);
  Image partialAovs = testImage(2, 2);
  partialAovs.depth.assign(4, 1.0f);  // no normals or ids
  EXPECT_THROW(writeImage(dir_ / "out.exr", partialAovs), InputError);
  EXPECT_TRUE(listing().empty());
}

TEST_F(ImageIo, WriteReplacesAnExistingFile) {
  writeImage(dir_ / "out.png", testImage(2, 2));
  writeImage(dir_ / "out.png", testImage(3, 1));
  EXPECT_EQ(listing(), std::vector<std::string>{"out.png"});
  EXPECT_EQ(readImage(dir_ / "out.png").width, 3);
}

TEST_F(ImageIo, GreyTextureIsSpreadToRgbAndDecodedFromSrgb) {
  writeBytes("grey.pgm", std::string("P5\n2 1\n255\n") + char(0) + char(188));
  const Texture tex = readTexture(dir_ / "grey.pgm");
  ASSERT_EQ(tex.width, 2);
  ASSERT_EQ(tex.height, 1);
  EXPECT_EQ(tex.texels[0], glm::vec3(0.0f));
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(tex.texels[1][c], 0.5f, 0.003f);
  EXPECT_EQ(linearToSrgb8(tex.texels[1].x), 188);
}

TEST_F(ImageIo, SixteenBitTextureIsDecodedFromSrgb) {
  // 0xFFFF and 0x8000 (encoded 0.50001 -> linear 0.21404). OpenImageIO's PNM reader rescales
  // 16-bit values by a float factor and reads 0xFFFF as 1 - 1.5e-5, hence the 1e-4.
  writeBytes("grey16.pgm",
             std::string("P5\n2 1\n65535\n") + char(0xFF) + char(0xFF) + char(0x80) + char(0x00));
  const Texture tex = readTexture(dir_ / "grey16.pgm");
  EXPECT_NEAR(tex.texels[0].x, 1.0f, 1e-4f);
  EXPECT_NEAR(tex.texels[1].y, 0.21404f, 1e-4f);
}

TEST_F(ImageIo, AlphaIsDroppedNotMultipliedIn) {
  // Uncompressed 32-bit TGA, top-left origin, 1×1 BGRA pixel with alpha 0.
  std::string tga(18, '\0');
  tga[2] = 2;
  tga[12] = 1;
  tga[14] = 1;
  tga[16] = 32;
  tga[17] = 0x28;
  tga += std::string{char(0), char(188), char(255), char(0)};
  writeBytes("rgba.tga", tga);
  const Texture tex = readTexture(dir_ / "rgba.tga");
  ASSERT_EQ(tex.texels.size(), 1u);
  EXPECT_NEAR(tex.texels[0].x, 1.0f, 1e-6f);
  EXPECT_NEAR(tex.texels[0].y, 0.5f, 0.003f);
  EXPECT_EQ(tex.texels[0].z, 0.0f);
}

TEST_F(ImageIo, FloatTextureIsTakenAsLinear) {
  const Image image = testImage(3, 2);
  writeImage(dir_ / "linear.exr", image);
  const Texture tex = readTexture(dir_ / "linear.exr");
  EXPECT_EQ(tex.texels, image.rgb);
}

TEST_F(ImageIo, OversizedMissingAndCorruptTexturesAreRefused) {
  writeBytes("huge.pgm", "P5\n20000 20000\n255\n");
  EXPECT_THROW(readTexture(dir_ / "huge.pgm"), InputError);
  EXPECT_THROW(readTexture(dir_ / "absent.png"), InputError);
  writeBytes("junk.png", "this is not a png");
  try {
    readTexture(dir_ / "junk.png");
    ADD_FAILURE() << "read a junk file";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), (dir_ / "junk.png").string());
  }
}

}  // namespace
}  // namespace kdtrace
