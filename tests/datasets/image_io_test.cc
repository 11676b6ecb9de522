#include "datasets/image_io.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include "tests/support/test_data.h"
#include "tests/support/test_frames.h"

namespace sg {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

DepthImage MakeDepth(int width, int height) {
  DepthImage d;
  d.width = width;
  d.height = height;
  d.depth_m.resize(static_cast<std::size_t>(width) * height);
  for (std::size_t i = 0; i < d.depth_m.size(); ++i) {
    d.depth_m[i] = i % 5 == 0 ? NAN : 0.5f + 0.001f * static_cast<float>(i);
  }
  return d;
}

TEST(DepthImageTest, MillimetrePngRoundTripsToTheMillimetre) {
  testing::ScratchDir dir;
  const DepthImage depth = MakeDepth(20, 10);
  const std::string path = dir.File("d.png");
  ASSERT_TRUE(WriteDepthImage(path, depth, DepthUnits::kAuto).ok());
  DepthImage read;
  ASSERT_TRUE(ReadDepthImage(path, DepthUnits::kMillimetres, &read).ok());
  ASSERT_EQ(read.width, 20);
  ASSERT_EQ(read.height, 10);
  for (std::size_t i = 0; i < depth.depth_m.size(); ++i) {
    if (std::isnan(depth.depth_m[i])) {
      EXPECT_TRUE(std::isnan(read.depth_m[i])) << i;  // 0 mm -> invalid
    } else {
      EXPECT_NEAR(read.depth_m[i], depth.depth_m[i], 0.0005f) << i;
    }
  }
  // A 16-bit PNG is not a metre image.
  EXPECT_FALSE(ReadDepthImage(path, DepthUnits::kMetres, &read).ok());
}

TEST(DepthImageTest, FloatTiffRoundTripsExactly) {
  testing::ScratchDir dir;
  DepthImage depth = MakeDepth(16, 12);
  depth.depth_m[1] = 0.0f;  // zero depth is invalid as well
  const std::string path = dir.File("d.tiff");
  ASSERT_TRUE(WriteDepthImage(path, depth, DepthUnits::kMetres).ok());
  DepthImage read;
  ASSERT_TRUE(ReadDepthImage(path, DepthUnits::kAuto, &read).ok());
  EXPECT_TRUE(std::isnan(read.depth_m[0]));
  EXPECT_TRUE(std::isnan(read.depth_m[1]));
  EXPECT_EQ(read.depth_m[2], depth.depth_m[2]);
  EXPECT_FALSE(ReadDepthImage(path, DepthUnits::kMillimetres, &read).ok());
}

TEST(DepthRgbPairTest, BackProjectsEveryValidPixel) {
  testing::ScratchDir dir;
  const DepthImage depth = MakeDepth(32, 24);
  const Frame colors = testing::MakeTestFrame(32, 24);
  ASSERT_TRUE(
      WriteDepthImage(dir.File("a_depth.tiff"), depth, DepthUnits::kMetres)
          .ok());
  ASSERT_TRUE(WriteRgbPng(dir.File("a_rgb.png"), colors).ok());
  const CameraIntrinsics k = CameraIntrinsics::Wrgbd();
  Frame f;
  const Status s =
      ReadDepthRgbPair(dir.File("a_depth.tiff"), dir.File("a_rgb.png"), k,
                       DepthUnits::kMetres, &f);
  ASSERT_TRUE(s.ok()) << s.ToString();
  EXPECT_EQ(f.id, "a_depth");
  EXPECT_EQ(f.intrinsics.fx_px, k.fx_px);
  const std::size_t i = 7 * 32 + 9;
  ASSERT_TRUE(f.IsValid(i));
  EXPECT_FLOAT_EQ(f.points[i].z(), depth.depth_m[i]);
  const Eigen::Vector2f uv = k.Project(f.points[i]);
  EXPECT_NEAR(uv.x(), 9.0f, 1e-3);
  EXPECT_NEAR(uv.y(), 7.0f, 1e-3);
  EXPECT_FALSE(f.IsValid(0));
  EXPECT_EQ(f.colors, colors.colors);
  EXPECT_EQ(f.CountValid(), depth.depth_m.size() * 4 / 5);
}

TEST(DepthRgbPairTest, RejectsSizeMismatch) {
  testing::ScratchDir dir;
  ASSERT_TRUE(WriteDepthImage(dir.File("d.png"), MakeDepth(32, 24),
                              DepthUnits::kMillimetres)
                  .ok());
  ASSERT_TRUE(
      WriteRgbPng(dir.File("c.png"), testing::MakeTestFrame(30, 24)).ok());
  Frame f;
  const Status s =
      ReadDepthRgbPair(dir.File("d.png"), dir.File("c.png"),
                       CameraIntrinsics::KinectV1(), DepthUnits::kAuto, &f);
  EXPECT_EQ(s.code(), StatusCode::kFailedPrecondition);
  EXPECT_THAT(s.message(), HasSubstr("is 32x24 but RGB image"));
  EXPECT_THAT(s.message(), HasSubstr("is 30x24"));
}

TEST(DepthRgbPairTest, RejectsAllInvalidDepthAndMissingFiles) {
  testing::ScratchDir dir;
  DepthImage zeros = MakeDepth(8, 8);
  std::fill(zeros.depth_m.begin(), zeros.depth_m.end(), 0.0f);
  ASSERT_TRUE(
      WriteDepthImage(dir.File("z.png"), zeros, DepthUnits::kMillimetres).ok());
  ASSERT_TRUE(
      WriteRgbPng(dir.File("c.png"), testing::MakeTestFrame(8, 8)).ok());
  Frame f;
  const CameraIntrinsics k;
  Status s = ReadDepthRgbPair(dir.File("z.png"), dir.File("c.png"), k,
                              DepthUnits::kAuto, &f);
  EXPECT_THAT(s.message(), HasSubstr("no valid point"));
  s = ReadDepthRgbPair(dir.File("z.png"), dir.File("nope.png"), k,
                       DepthUnits::kAuto, &f);
  EXPECT_EQ(s.code(), StatusCode::kNotFound);
  EXPECT_THAT(s.message(), HasSubstr("nope.png: no such file"));
  s = ReadDepthRgbPair(dir.File("z.png"), dir.File("c.png"),
                       CameraIntrinsics{0, 0, 0, 0}, DepthUnits::kAuto, &f);
  EXPECT_EQ(s.code(), StatusCode::kInvalidArgument);
}

TEST(ImageReadTest, RejectsRandomBytesAndTruncatedImages) {
  testing::ScratchDir dir;
  std::mt19937 rng(7);
  std::string bytes(5000, '\0');
  for (char& c : bytes) c = static_cast<char>(rng());
  std::ofstream(dir.File("random.png"), std::ios::binary) << bytes;
  DepthImage d;
  Status s = ReadDepthImage(dir.File("random.png"), DepthUnits::kAuto, &d);
  EXPECT_EQ(s.code(), StatusCode::kDataLoss);
  EXPECT_THAT(s.message(), HasSubstr("random.png: "));

  ASSERT_TRUE(
      WriteRgbPng(dir.File("c.png"), testing::MakeTestFrame(64, 64)).ok());
  fs::resize_file(dir.File("c.png"), 100);
  RgbImage rgb;
  s = ReadRgbImage(dir.File("c.png"), &rgb);
  EXPECT_EQ(s.code(), StatusCode::kDataLoss);
  EXPECT_THAT(s.message(), HasSubstr("c.png: truncated PNG"));

  ASSERT_TRUE(WriteDepthImage(dir.File("d.tiff"), MakeDepth(64, 64),
                              DepthUnits::kMetres)
                  .ok());
  fs::resize_file(dir.File("d.tiff"), fs::file_size(dir.File("d.tiff")) / 2);
  s = ReadDepthImage(dir.File("d.tiff"), DepthUnits::kMetres, &d);
  EXPECT_EQ(s.code(), StatusCode::kDataLoss);
  EXPECT_THAT(s.message(), HasSubstr("d.tiff: cannot be decoded"));
}

// image_fuzzer crasher: a broken PNG signature, two PNG fragments and
// "DICM" at byte 128. imread handed it to the GDCM (DICOM) decoder, which
// aborted on an assert; files without a known image signature are now
// rejected before imread.
TEST(ImageReadTest, RejectsAFileOfUnknownSignatureBeforeImread) {
  testing::ScratchDir dir;
  static const char kCrasher[] =
      "\x89\x50\x4e\x00\x89\x50\x4e\x47\x0d\x0a\x1a\x0a\x00\x00\x00\x0d"
      "\x49\x48\x44\x52\x00\x00\x00\x05\x00\x00\x00\x04\x10\x00\x00\x00"
      "\x00\x34\xc8\x76\xdf\x00\x00\x00\x2d\x49\x44\x41\x54\x08\x1d\x05"
      "\xc1\x01\x11\x80\x30\x0c\x00\xb1\xf5\xf6\x0e\xf0\x80\x08\x2c\x4d"
      "\x01\x82\x63\x00\x05\x24\xb3\xd6\x96\x64\xae\x38\x49\xe6\xfe\x92"
      "\x64\x9e\x47\x0d\x0a\x1a\x0a\x00\x00\x00\x0d\x49\x17\x52\x44\x00"
      "\x00\x00\x05\x00\x00\x00\x04\x10\x00\x00\x00\x00\x33\x46\x76\xdf"
      "\x00\x00\x00\x22\x49\x44\x41\x54\x08\x1d\x63\x64\x7a\xc7\x00\x04"
      "DICM";
  std::ofstream(dir.File("depth.png"), std::ios::binary)
      .write(kCrasher, sizeof(kCrasher) - 1);
  DepthImage d;
  const Status s = ReadDepthImage(dir.File("depth.png"), DepthUnits::kAuto, &d);
  EXPECT_EQ(s.code(), StatusCode::kDataLoss);
  EXPECT_THAT(s.message(), HasSubstr("depth.png: not a PNG, TIFF"));
  LabelImage labels;
  EXPECT_EQ(ReadLabelPng(dir.File("depth.png"), &labels).code(),
            StatusCode::kDataLoss);
}

TEST(ImageReadTest, RejectsAPngClaimingMorePixelsThanItCanHold) {
  testing::ScratchDir dir;
  ASSERT_TRUE(
      WriteRgbPng(dir.File("c.png"), testing::MakeTestFrame(8, 8)).ok());
  std::fstream io(dir.File("c.png"),
                  std::ios::in | std::ios::out | std::ios::binary);
  const unsigned char huge[8] = {0x00, 0x01, 0x00, 0x00,
                                 0x00, 0x01, 0x00, 0x00};
  io.seekp(16);  // IHDR width and height: 65536 x 65536
  io.write(reinterpret_cast<const char*>(huge), 8);
  io.close();
  RgbImage rgb;
  const Status s = ReadRgbImage(dir.File("c.png"), &rgb);
  EXPECT_EQ(s.code(), StatusCode::kDataLoss);
  EXPECT_THAT(s.message(), HasSubstr("claims 65536x65536"));
}

TEST(LabelPngTest, RoundTripsSixteenBitLabels) {
  testing::ScratchDir dir;
  LabelImage labels(17, 9);
  for (std::size_t i = 0; i < labels.size(); ++i) {
    labels[i] = static_cast<Label>(i * 389);
  }
  labels[3] = 65535;
  ASSERT_TRUE(WriteLabelPng(dir.File("l.png"), labels).ok());
  LabelImage read;
  ASSERT_TRUE(ReadLabelPng(dir.File("l.png"), &read).ok());
  EXPECT_TRUE(read.SameSize(labels));
  EXPECT_EQ(read.data(), labels.data());
  EXPECT_FALSE(WriteLabelPng(dir.File("l.png"), LabelImage()).ok());
  EXPECT_FALSE(WriteLabelPng(dir.File("missing/l.png"), labels).ok());
}

TEST(LabelPngTest, RejectsColourImages) {
  testing::ScratchDir dir;
  ASSERT_TRUE(
      WriteRgbPng(dir.File("c.png"), testing::MakeTestFrame(4, 4)).ok());
  LabelImage read;
  const Status s = ReadLabelPng(dir.File("c.png"), &read);
  EXPECT_THAT(s.message(), HasSubstr("single-channel"));
}

TEST(RgbPngTest, RoundTripsFrameColours) {
  testing::ScratchDir dir;
  const Frame f = testing::MakeTestFrame(13, 7);
  ASSERT_TRUE(WriteRgbPng(dir.File("c.png"), f).ok());
  RgbImage rgb;
  ASSERT_TRUE(ReadRgbImage(dir.File("c.png"), &rgb).ok());
  EXPECT_EQ(rgb.width, 13);
  EXPECT_EQ(rgb.pixels, f.colors);
  EXPECT_FALSE(WriteRgbPng(dir.File("e.png"), Frame{}).ok());
}

TEST(DepthRgbPairSharedDataTest, CornellSampleReadsAsOrganizedFrame) {
  SG_REQUIRE_SHARED_DATA(data);
  const fs::path depth = data / "cornell-sample" / "pcd0100d.tiff";
  const fs::path rgb = data / "cornell-sample" / "pcd0100r.png";
  Frame f;
  const Status s = ReadDepthRgbPair(depth.string(), rgb.string(),
                                    CameraIntrinsics{585, 585, 320, 240},
                                    DepthUnits::kMetres, &f);
  ASSERT_TRUE(s.ok()) << s.ToString();
  EXPECT_EQ(f.width, 640);
  EXPECT_EQ(f.height, 480);
  EXPECT_GT(static_cast<double>(f.CountValid()) / f.size(), 0.9);
  const Eigen::Vector3f& p = f.points[240 * 640 + 320];
  EXPECT_GT(p.z(), 0.3f);
  EXPECT_LT(p.z(), 3.0f);
}

}  // namespace
}  // namespace sg
