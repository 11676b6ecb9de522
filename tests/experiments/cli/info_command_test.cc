#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "datasets/image_io.h"
#include "datasets/pcd_io.h"
#include "tests/experiments/cli/cli_runner.h"
#include "tests/support/test_frames.h"

namespace sg {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

TEST(InfoCommandTest, DescribesAnOrganizedPcd) {
  testing::ScratchDir dir;
  const Frame frame = testing::MakeTestFrame(40, 30);
  const LabelImage labels = testing::MakeTestLabels(frame, 4);
  const std::string path = dir.File("f.pcd");
  ASSERT_TRUE(WritePcd(path, frame, PcdEncoding::kBinary, &labels).ok());
  const testing::CliResult r = testing::RunCli({"info", path}, dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_THAT(r.out, HasSubstr("width: 40\nheight: 30\norganized: yes\n"));
  EXPECT_THAT(r.out, HasSubstr("fields: x y z rgba label\n"));
  EXPECT_THAT(r.out, HasSubstr("encoding: binary\n"));
  EXPECT_THAT(r.out,
              HasSubstr("valid points: " + std::to_string(frame.CountValid()) +
                        " (ratio 0.8575)"));
  EXPECT_THAT(r.out, HasSubstr("depth range: 1.000 .. 1.097 m"));
  EXPECT_THAT(r.out, HasSubstr("labels: 4 segments"));
  EXPECT_THAT(r.out, HasSubstr("depth noise: "));
}

TEST(InfoCommandTest, ReportsUnorganizedCloudsAndExitsZero) {
  testing::ScratchDir dir;
  const std::string path = dir.File("flat.pcd");
  ASSERT_TRUE(
      WritePcd(path, testing::MakeTestFrame(25, 1), PcdEncoding::kAscii).ok());
  const testing::CliResult r = testing::RunCli({"info", path}, dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("height: 1\norganized: no\n"));
  EXPECT_THAT(r.out, HasSubstr("encoding: ascii\n"));
}

TEST(InfoCommandTest, DescribesADepthImagePair) {
  testing::ScratchDir dir;
  const Frame colors = testing::MakeTestFrame(16, 12);
  DepthImage depth{16, 12, std::vector<float>(192, 0.9f)};
  depth.depth_m[0] = 0.0f;
  ASSERT_TRUE(
      WriteDepthImage(dir.File("s_depth.png"), depth, DepthUnits::kMillimetres)
          .ok());
  ASSERT_TRUE(WriteRgbPng(dir.File("s_rgb.png"), colors).ok());
  const testing::CliResult r =
      testing::RunCli({"info", dir.File("s_depth.png")}, dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("width: 16\nheight: 12\norganized: yes\n"));
  EXPECT_THAT(r.out, HasSubstr("valid points: 191"));
  EXPECT_THAT(r.out, HasSubstr("depth range: 0.900 .. 0.900 m"));
}

// Each bad input: exit 1, nothing on stdout, exactly one line on stderr
// that names the file and the problem.
void ExpectOneLineFailure(const std::string& input, const std::string& problem,
                          const testing::ScratchDir& dir) {
  const testing::CliResult r = testing::RunCli({"info", input}, dir);
  EXPECT_EQ(r.exit_code, 1) << input;
  EXPECT_EQ(r.out, "") << input;
  EXPECT_EQ(r.ErrLines(), 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr("error: ")) << input;
  EXPECT_THAT(r.err, HasSubstr(input)) << r.err;
  EXPECT_THAT(r.err, HasSubstr(problem)) << r.err;
}

void WriteBytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

TEST(InfoCommandTest, EveryBadInputIsAOneLineErrorWithExitOne) {
  testing::ScratchDir dir;
  ExpectOneLineFailure(dir.File("missing.pcd"), "no such file", dir);
  fs::create_directory(dir.File("adir.pcd"));
  ExpectOneLineFailure(dir.File("adir.pcd"), "is a directory", dir);
  ExpectOneLineFailure(dir.File("scene.obj"), "unsupported input", dir);

  std::mt19937 rng(3);
  std::string random(4096, '\0');
  for (char& c : random) c = static_cast<char>(rng());
  WriteBytes(dir.File("random.pcd"), random);
  ExpectOneLineFailure(dir.File("random.pcd"), "not a PCD file", dir);

  const std::string huge_header =
      "VERSION 0.7\nFIELDS x y z rgba\nSIZE 4 4 4 4\nTYPE F F F U\n"
      "COUNT 1 1 1 1\nWIDTH 2000000000\nHEIGHT 2000000000\n"
      "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 4000000000000000000\nDATA ";
  WriteBytes(dir.File("huge_binary.pcd"),
             huge_header + "binary\n" + std::string(256, '\0'));
  ExpectOneLineFailure(dir.File("huge_binary.pcd"),
                       "header claims 4000000000000000000 points", dir);
  WriteBytes(dir.File("huge_ascii.pcd"), huge_header + "ascii\n1 2 3 4\n");
  ExpectOneLineFailure(dir.File("huge_ascii.pcd"), "header claims", dir);

  const Frame frame = testing::MakeTestFrame(64, 48);
  // ascii cut at 2/3 passes the header's size bound, so PCL itself finds
  // the truncation (and must print nothing).
  for (PcdEncoding e : {PcdEncoding::kAscii, PcdEncoding::kBinary,
                        PcdEncoding::kBinaryCompressed}) {
    const std::string path =
        dir.File(std::string("cut_") + PcdEncodingName(e) + ".pcd");
    ASSERT_TRUE(WritePcd(path, frame, e).ok());
    fs::resize_file(path, fs::file_size(path) * 2 / 3);
    ExpectOneLineFailure(path, "truncated", dir);
  }
  WriteBytes(dir.File("noxyz.pcd"),
             "FIELDS a b\nSIZE 4 4\nTYPE F F\nWIDTH 1\nHEIGHT 2\n"
             "DATA ascii\n1 2\n3 4\n");
  ExpectOneLineFailure(dir.File("noxyz.pcd"), "no x/y/z fields", dir);
  ASSERT_TRUE(WritePcd(dir.File("nan.pcd"), Frame::Allocate("n", 6, 4),
                       PcdEncoding::kBinary)
                  .ok());
  ExpectOneLineFailure(dir.File("nan.pcd"), "no valid point", dir);
}

TEST(InfoCommandTest, DepthRgbSizeMismatchIsAOneLineError) {
  testing::ScratchDir dir;
  DepthImage depth{16, 12, std::vector<float>(192, 0.9f)};
  ASSERT_TRUE(
      WriteDepthImage(dir.File("s_depth.tiff"), depth, DepthUnits::kMetres)
          .ok());
  ASSERT_TRUE(
      WriteRgbPng(dir.File("s_rgb.png"), testing::MakeTestFrame(8, 12)).ok());
  ExpectOneLineFailure(dir.File("s_depth.tiff"), "but RGB image", dir);
}

// One cloud of each shared folder through the binary. That each of the 47
// clouds has this header is checked in-process by datasets_tests'
// PcdHeaderTest.SharedDataHeadersAre640x480Organized: 47 runs of the binary
// cost ~20 s of CI for one code path.
TEST(InfoCommandTest, SharedDataCloudsAre640x480Organized) {
  SG_REQUIRE_SHARED_DATA(data);
  testing::ScratchDir dir;
  const std::vector<fs::path> inputs = {
      data / "osd-learn" / "learn0.pcd",
      data / "real" / "milk_cartoon_all_small_clorox.pcd"};
  for (const fs::path& p : inputs) {
    const testing::CliResult r = testing::RunCli({"info", p.string()}, dir);
    EXPECT_EQ(r.exit_code, 0) << p << ": " << r.err;
    EXPECT_THAT(r.out, HasSubstr("width: 640\nheight: 480\norganized: yes\n"))
        << p;
    EXPECT_THAT(r.out, HasSubstr("encoding: binary_compressed\n")) << p;
  }
}

}  // namespace
}  // namespace sg
