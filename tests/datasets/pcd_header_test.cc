#include "datasets/pcd_header.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "tests/support/test_data.h"

namespace sg {
namespace {

using ::testing::HasSubstr;

std::string Header(const std::string& dims, const std::string& data,
                   const std::string& fields = "x y z rgba") {
  return "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS " +
         fields + "\nSIZE 4 4 4 4\nTYPE F F F U\nCOUNT 1 1 1 1\n" + dims +
         "\nVIEWPOINT 0 0 0 1 0 0 0\nDATA " + data + "\n";
}

std::string WriteFile(const testing::ScratchDir& dir, const std::string& name,
                      const std::string& bytes) {
  const std::string path = dir.File(name);
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

Status Parse(const std::string& path, PcdHeaderInfo* info) {
  return ReadPcdHeader(path, info);
}

TEST(PcdHeaderTest, ParsesAValidBinaryHeader) {
  testing::ScratchDir dir;
  const std::string header = Header("WIDTH 3\nHEIGHT 2\nPOINTS 6", "binary");
  const std::string path =
      WriteFile(dir, "a.pcd", header + std::string(6 * 16, '\0'));
  PcdHeaderInfo info;
  ASSERT_TRUE(Parse(path, &info).ok()) << Parse(path, &info).ToString();
  EXPECT_EQ(info.width, 3);
  EXPECT_EQ(info.height, 2);
  EXPECT_TRUE(info.organized());
  EXPECT_EQ(info.encoding, PcdEncoding::kBinary);
  EXPECT_EQ(info.FieldNames(), "x y z rgba");
  EXPECT_EQ(info.PointStepBytes(), 16u);
  EXPECT_EQ(info.header_bytes, header.size());
  EXPECT_EQ(info.FindField("rgba"), 3);
  EXPECT_EQ(info.FindField("label"), -1);
  EXPECT_STREQ(PcdEncodingName(info.encoding), "binary");
}

TEST(PcdHeaderTest, HeightOneIsUnorganized) {
  testing::ScratchDir dir;
  const std::string path =
      WriteFile(dir, "a.pcd",
                Header("WIDTH 4\nHEIGHT 1\nPOINTS 4", "ascii") +
                    "1 2 3 4\n1 2 3 4\n1 2 3 4\n1 2 3 4\n");
  PcdHeaderInfo info;
  ASSERT_TRUE(Parse(path, &info).ok());
  EXPECT_FALSE(info.organized());
}

struct BadHeaderCase {
  std::string name;
  std::string bytes;
  std::string expected;  // substring of the message
};

class BadHeaderTest : public ::testing::TestWithParam<BadHeaderCase> {};

TEST_P(BadHeaderTest, IsRejectedWithAMessageNamingFileAndProblem) {
  testing::ScratchDir dir;
  const std::string path = WriteFile(dir, "bad.pcd", GetParam().bytes);
  PcdHeaderInfo info;
  const Status s = Parse(path, &info);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.code(), StatusCode::kDataLoss);
  EXPECT_THAT(s.message(), HasSubstr(path));
  EXPECT_THAT(s.message(), HasSubstr(GetParam().expected));
  EXPECT_EQ(s.message().find('\n'), std::string::npos);  // one line
}

std::string Compressed(std::uint32_t compressed, std::uint32_t uncompressed,
                       std::size_t payload) {
  std::string words(8, '\0');
  std::memcpy(words.data(), &compressed, 4);
  std::memcpy(words.data() + 4, &uncompressed, 4);
  return words + std::string(payload, 'x');
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BadHeaderTest,
    ::testing::Values(
        BadHeaderCase{"Empty", "", "empty file"},
        BadHeaderCase{"PlainText", "hello world\n", "unknown header keyword"},
        BadHeaderCase{"NoData", "VERSION 0.7\nFIELDS x y z\n", "no DATA line"},
        BadHeaderCase{"HugeClaimBinary",
                      Header("WIDTH 2000000000\nHEIGHT 2000000000\nPOINTS "
                             "4000000000000000000",
                             "binary") +
                          std::string(64, '\0'),
                      "header claims 4000000000000000000 points"},
        BadHeaderCase{"HugeClaimAscii",
                      Header("WIDTH 2000000000\nHEIGHT 2000000000\nPOINTS "
                             "4000000000000000000",
                             "ascii") +
                          "1 2 3 4\n",
                      "header claims"},
        BadHeaderCase{"HugeClaimCompressed",
                      Header("WIDTH 2000000000\nHEIGHT 2000000000\nPOINTS "
                             "4000000000000000000",
                             "binary_compressed") +
                          Compressed(16, 4000000000u, 16),
                      "uncompressed size"},
        BadHeaderCase{"Overflow",
                      Header("WIDTH 9000000000000000000\nHEIGHT "
                             "9000000000000000000\nPOINTS 1",
                             "binary"),
                      "overflows"},
        BadHeaderCase{"PointsMismatch",
                      Header("WIDTH 4\nHEIGHT 2\nPOINTS 9", "binary") +
                          std::string(9 * 16, '\0'),
                      "is not WIDTH * HEIGHT"},
        BadHeaderCase{"NegativeWidth",
                      Header("WIDTH -4\nHEIGHT 2\nPOINTS 8", "binary"),
                      "WIDTH must be"},
        BadHeaderCase{"ZeroPoints",
                      Header("WIDTH 0\nHEIGHT 0\nPOINTS 0", "binary"),
                      "no points"},
        BadHeaderCase{"NoWidth", Header("HEIGHT 2\nPOINTS 8", "binary"),
                      "no WIDTH"},
        BadHeaderCase{"TruncatedBinary",
                      Header("WIDTH 4\nHEIGHT 2\nPOINTS 8", "binary") +
                          std::string(8 * 16 - 1, '\0'),
                      "truncated"},
        BadHeaderCase{
            "TruncatedCompressedWords",
            Header("WIDTH 4\nHEIGHT 2\nPOINTS 8", "binary_compressed") + "abc",
            "size words"},
        BadHeaderCase{
            "TruncatedCompressedPayload",
            Header("WIDTH 4\nHEIGHT 2\nPOINTS 8", "binary_compressed") +
                Compressed(100, 128, 99),
            "exceeds"},
        BadHeaderCase{
            "WrongUncompressedSize",
            Header("WIDTH 4\nHEIGHT 2\nPOINTS 8", "binary_compressed") +
                Compressed(10, 100, 10),
            "uncompressed size is 100"},
        BadHeaderCase{
            "TruncatedAscii",
            Header("WIDTH 4\nHEIGHT 2\nPOINTS 8", "ascii") + "1 2 3 4\n",
            "truncated"},
        BadHeaderCase{"BadEncoding",
                      Header("WIDTH 1\nHEIGHT 1\nPOINTS 1", "zip"),
                      "unsupported DATA encoding"},
        BadHeaderCase{"LengthMismatch",
                      "FIELDS x y z\nSIZE 4 4\nTYPE F F F\nWIDTH 1\n"
                      "HEIGHT 1\nDATA ascii\n1 2 3\n",
                      "differ in length"},
        BadHeaderCase{"BadType",
                      "FIELDS x y z\nSIZE 4 4 4\nTYPE F F Q\nWIDTH 1\n"
                      "HEIGHT 1\nDATA ascii\n1 2 3\n",
                      "invalid TYPE"},
        BadHeaderCase{"BadSize",
                      "FIELDS x y z\nSIZE 4 4 3\nTYPE F F F\nWIDTH 1\n"
                      "HEIGHT 1\nDATA ascii\n1 2 3\n",
                      "invalid SIZE"}),
    [](const auto& info) { return info.param.name; });

TEST(PcdHeaderTest, RandomBytesAreNotAPcdFile) {
  testing::ScratchDir dir;
  std::mt19937 rng(42);
  std::string bytes(100000, '\0');
  for (char& c : bytes) c = static_cast<char>(rng() & 0xff);
  const std::string path = WriteFile(dir, "random.pcd", bytes);
  PcdHeaderInfo info;
  const Status s = Parse(path, &info);
  ASSERT_FALSE(s.ok());
  EXPECT_THAT(s.message(), HasSubstr("not a PCD file"));
}

// Fuzzer finding (pcd_fuzzer, issue #12): PCL reads header lines past DATA,
// so a binary body starting with a keyword ("COLUMNS", "POINTS ...") made it
// read another header than the one validated here and allocate ~100 TB.
TEST(PcdHeaderTest, BodyThatPclWouldReadAsHeaderIsRejected) {
  testing::ScratchDir dir;
  const std::string header = Header("WIDTH 6\nHEIGHT 4\nPOINTS 24", "binary");
  for (const std::string start :
       {"COLUMNSvvvv", "POINTS 99999999999", "# x\n\nDATA", "FIELDSx"}) {
    std::string body = start + "\n";
    body.resize(24 * 16, '\x7f');
    const std::string path = WriteFile(dir, "body.pcd", header + body);
    PcdHeaderInfo info;
    const Status s = Parse(path, &info);
    ASSERT_FALSE(s.ok()) << start;
    EXPECT_EQ(s.code(), StatusCode::kDataLoss);
    EXPECT_THAT(s.message(), HasSubstr("which PCL would read as a header line"));
  }
  // Comment-like and empty lines PCL skips, then a non-keyword: fine.
  std::string body = "\n#\x01\x02\n\x03\x04";
  body.resize(24 * 16, '\x7f');
  PcdHeaderInfo info;
  const std::string path = WriteFile(dir, "ok.pcd", header + body);
  EXPECT_TRUE(Parse(path, &info).ok()) << Parse(path, &info).ToString();
}

// PCL ends its header at a line that is blank but not empty ("\r", spaces).
TEST(PcdHeaderTest, WhitespaceOnlyHeaderLineIsRejected) {
  testing::ScratchDir dir;
  for (const char* blank : {"\r\n", "  \n", "\t\r\n"}) {
    const std::string text =
        "VERSION 0.7\n" + std::string(blank) +
        "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 1\n"
        "HEIGHT 1\nPOINTS 1\nDATA ascii\n1 2 3\n";
    const std::string path = WriteFile(dir, "blank.pcd", text);
    PcdHeaderInfo info;
    const Status s = Parse(path, &info);
    ASSERT_FALSE(s.ok()) << blank;
    EXPECT_THAT(s.message(), HasSubstr("blank header line 2"));
  }
  // CRLF line ends and truly empty lines are fine.
  const std::string crlf =
      "VERSION 0.7\r\n\nFIELDS x y z\r\nSIZE 4 4 4\r\nTYPE F F F\r\n"
      "COUNT 1 1 1\r\nWIDTH 1\r\nHEIGHT 1\r\nPOINTS 1\r\nDATA ascii\r\n"
      "1 2 3\r\n";
  PcdHeaderInfo info;
  const std::string path = WriteFile(dir, "crlf.pcd", crlf);
  EXPECT_TRUE(Parse(path, &info).ok()) << Parse(path, &info).ToString();
}

TEST(PcdHeaderTest, MissingFileIsNotFound) {
  testing::ScratchDir dir;
  PcdHeaderInfo info;
  const Status s = Parse(dir.File("missing.pcd"), &info);
  EXPECT_EQ(s.code(), StatusCode::kNotFound);
  EXPECT_THAT(s.message(), HasSubstr("missing.pcd: no such file"));
}

// Every shared cloud (45 osd-learn + 2 real): organized 640x480, binary
// compressed. (`info` prints the same header for one cloud of each folder
// in InfoCommandTest.SharedDataCloudsAre640x480Organized.)
TEST(PcdHeaderTest, SharedDataHeadersAre640x480Organized) {
  SG_REQUIRE_SHARED_DATA(data);
  int count = 0;
  for (const char* sub : {"osd-learn", "real"}) {
    for (const auto& e : std::filesystem::directory_iterator(data / sub)) {
      if (e.path().extension() != ".pcd") continue;
      ++count;
      PcdHeaderInfo info;
      const Status s = Parse(e.path().string(), &info);
      ASSERT_TRUE(s.ok()) << s.ToString();
      EXPECT_EQ(info.width, 640) << e.path();
      EXPECT_EQ(info.height, 480) << e.path();
      EXPECT_EQ(info.encoding, PcdEncoding::kBinaryCompressed) << e.path();
      EXPECT_GT(info.compressed_bytes, 0u) << e.path();
      EXPECT_EQ(info.uncompressed_bytes, 640u * 480 * info.PointStepBytes())
          << e.path();
    }
  }
  EXPECT_EQ(count, 47);
}

}  // namespace
}  // namespace sg
