// PNG write/read: round trip, deterministic bytes, errors name the path and leave no temp file.
#include <gtest/gtest.h>

#include "temp_dir_test.h"
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>

#include "image/atomic_file.h"
#include "image/png.h"

namespace fs = std::filesystem;
using ambient::image::Image;
using ambient::image::ImageError;
using ambient::image::PngLevel;
using ambient::image::readPng;
using ambient::image::writePng;

namespace {

// a fresh directory per test, removed afterwards
class PngTest : public ambient::testing::TempDirTest {
 protected:
};

Image randomImage(int w, int h, unsigned seed, bool opaque) {
  Image im(w, h);
  std::mt19937 rng(seed);
  for (size_t i = 0; i < im.rgba.size(); ++i) im.rgba[i] = static_cast<uint8_t>(rng());
  if (opaque) {
    for (size_t i = 3; i < im.rgba.size(); i += 4) im.rgba[i] = 255;
  }
  return im;
}

std::string bytesOf(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

TEST_F(PngTest, RoundTripRgbaAndOpaqueAtBothLevels) {
  // odd sizes catch row-stride mistakes; translucent and opaque take the RGBA and RGB paths
  for (bool opaque : {false, true}) {
    for (PngLevel level : {PngLevel::Fast, PngLevel::Small}) {
      const Image im = randomImage(37, 23, opaque ? 1u : 2u, opaque);
      writePng(im, file("a.png"), level);
      const Image back = readPng(file("a.png"));
      ASSERT_EQ(back.width, im.width);
      ASSERT_EQ(back.height, im.height);
      EXPECT_EQ(back.rgba, im.rgba) << "opaque=" << opaque << " level=" << int(level);
    }
  }
  EXPECT_EQ(entries(), 1);
}

TEST_F(PngTest, OpaqueImageIsStoredAsRgb) {
  // IHDR colour type is byte 25 of the file: 2 = RGB, 6 = RGBA
  writePng(randomImage(8, 8, 3, true), file("rgb.png"));
  writePng(randomImage(8, 8, 3, false), file("rgba.png"));
  EXPECT_EQ(bytesOf(file("rgb.png")).at(25), 2);
  EXPECT_EQ(bytesOf(file("rgba.png")).at(25), 6);
}

TEST_F(PngTest, SameImageGivesIdenticalBytes) {
  const Image im = randomImage(64, 48, 7, true);
  for (PngLevel level : {PngLevel::Fast, PngLevel::Small}) {
    writePng(im, file("1.png"), level);
    writePng(im, file("2.png"), level);
    const std::string a = bytesOf(file("1.png"));
    EXPECT_FALSE(a.empty());
    EXPECT_EQ(a.find("tIME"), std::string::npos);  // no timestamp chunk
    EXPECT_EQ(a, bytesOf(file("2.png")));
  }
}

TEST_F(PngTest, SmallIsSmallerThanFastOnSmoothContent) {
  // a gradient: the filters of Small should pay off clearly
  Image im(200, 100);
  for (int y = 0; y < im.height; ++y) {
    for (int x = 0; x < im.width; ++x) {
      uint8_t* p = im.pixel(x, y);
      p[0] = static_cast<uint8_t>(x), p[1] = static_cast<uint8_t>(y * 2), p[2] = 128, p[3] = 255;
    }
  }
  writePng(im, file("fast.png"), PngLevel::Fast);
  writePng(im, file("small.png"), PngLevel::Small);
  EXPECT_LT(fs::file_size(file("small.png")), fs::file_size(file("fast.png")));
  EXPECT_EQ(readPng(file("small.png")).rgba, im.rgba);
}

TEST_F(PngTest, UnwritablePathNamesPathAndLeavesNoTempFile) {
  const std::string missing = file("no_such_dir/x.png");
  try {
    writePng(randomImage(4, 4, 1, true), missing);
    FAIL() << "expected ImageError";
  } catch (const ImageError& e) {
    EXPECT_NE(std::string(e.what()).find(missing), std::string::npos) << e.what();
  }

  // the final path is a directory: the rename fails after the temp file was fully written
  fs::create_directories(file("taken.png"));
  try {
    writePng(randomImage(4, 4, 1, true), file("taken.png"));
    FAIL() << "expected ImageError";
  } catch (const ImageError& e) {
    EXPECT_NE(std::string(e.what()).find(file("taken.png")), std::string::npos) << e.what();
  }
  EXPECT_EQ(entries(), 1);  // only the directory "taken.png"
  EXPECT_EQ(ambient::image::liveTempFileCount(), 0);
}

TEST_F(PngTest, EmptyImageThrows) {
  EXPECT_THROW(writePng(Image(), file("e.png")), ImageError);
  EXPECT_EQ(entries(), 0);
}

TEST_F(PngTest, ReadingNonPngOrMissingFileThrowsNamingPath) {
  std::ofstream(file("not.png")) << "this is not a png file, just text";
  for (const std::string& path : {file("not.png"), file("missing.png")}) {
    try {
      readPng(path);
      FAIL() << "expected ImageError for " << path;
    } catch (const ImageError& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
  }
}

TEST_F(PngTest, TempFileCommitDiscardAndSignalCleanup) {
  using ambient::image::TempFile;
  {
    // committed: only the final file remains
    TempFile t(file("c.txt"));
    EXPECT_EQ(fs::path(t.path()).parent_path(), dir_);
    std::ofstream(t.path()) << "x";
    t.commit();
  }
  EXPECT_TRUE(fs::exists(file("c.txt")));
  {
    // not committed: removed by the destructor
    TempFile t(file("d.txt"));
    std::ofstream(t.path()) << "x";
    EXPECT_TRUE(fs::exists(t.path()));
  }
  EXPECT_FALSE(fs::exists(file("d.txt")));
  {
    // removeAllTempFiles deletes live temp files without touching the objects
    TempFile a(file("e.txt")), b(file("f.txt"), ".mp4");
    EXPECT_NE(a.path(), b.path());
    EXPECT_EQ(fs::path(b.path()).extension(), ".mp4");
    std::ofstream(a.path()) << "x";
    std::ofstream(b.path()) << "x";
    EXPECT_EQ(ambient::image::liveTempFileCount(), 2);
    ambient::image::removeAllTempFiles();
    EXPECT_FALSE(fs::exists(a.path()));
    EXPECT_FALSE(fs::exists(b.path()));
  }
  EXPECT_EQ(ambient::image::liveTempFileCount(), 0);
  EXPECT_EQ(entries(), 1);
}

namespace {

// CRC-32 of a PNG chunk's type and data (the PNG specification's polynomial)
uint32_t pngCrc(const std::string& bytes) {
  uint32_t c = 0xffffffffu;
  for (unsigned char b : bytes) {
    c ^= b;
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
  }
  return c ^ 0xffffffffu;
}

std::string bigEndian(uint32_t v) {
  return {char(v >> 24), char(v >> 16), char(v >> 8), char(v)};
}

// one chunk: length, type and data, CRC
std::string chunk(const std::string& type, const std::string& data) {
  const std::string body = type + data;
  return bigEndian(uint32_t(data.size())) + body + bigEndian(pngCrc(body));
}

// a PNG claiming width x height (8-bit RGBA) whose image data is a truncated zlib stream
std::string pngHeader(uint32_t width, uint32_t height) {
  return std::string("\x89PNG\r\n\x1a\n", 8) +
         chunk("IHDR", bigEndian(width) + bigEndian(height) + std::string("\x08\x06\0\0\0", 5)) +
         chunk("IDAT", "\x78\x9c") + chunk("IEND", "");
}

}  // namespace

TEST_F(PngTest, HugeHeaderIsRefusedBeforeAllocating) {
  // 1e6 x 1e6 px would be 4 TB of RGBA; libpng itself accepts up to 1e6 per side
  for (const auto& [w, h] : {std::pair{1'000'000u, 1'000'000u}, std::pair{16385u, 1u}}) {
    std::ofstream(file("huge.png"), std::ios::binary) << pngHeader(w, h);
    try {
      readPng(file("huge.png"));
      FAIL() << "expected ImageError for " << w << "x" << h;
    } catch (const ImageError& e) {
      EXPECT_NE(std::string(e.what()).find("larger than the 16384 px"), std::string::npos) << e.what();
    }
  }
  // at the limit the header passes and the missing image data is the error
  std::ofstream(file("edge.png"), std::ios::binary) << pngHeader(16384, 1);
  try {
    readPng(file("edge.png"));
    FAIL() << "expected ImageError for a header without data";
  } catch (const ImageError& e) {
    EXPECT_EQ(std::string(e.what()).find("larger than"), std::string::npos) << e.what();
  }
}

TEST_F(PngTest, HeaderLargerThanItsDataCanHoldIsRefused) {
  // 4096 x 4096 px (64 MB of RGBA) from a 40-odd byte file: deflate cannot expand that far
  const std::string bytes = pngHeader(4096, 4096);
  try {
    ambient::image::decodePng(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size(), "short.png");
    FAIL() << "expected ImageError";
  } catch (const ImageError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot be held in"), std::string::npos) << e.what();
  }
}

TEST_F(PngTest, DecodeFromMemoryMatchesTheFile) {
  const Image im = randomImage(7, 5, 3, false);
  writePng(im, file("m.png"));
  const std::string bytes = bytesOf(file("m.png"));
  const Image back = ambient::image::decodePng(reinterpret_cast<const uint8_t*>(bytes.data()),
                                               bytes.size(), "memory");
  EXPECT_EQ(back.rgba, im.rgba);
  EXPECT_THROW(ambient::image::decodePng(nullptr, 0, "empty"), ImageError);
}
