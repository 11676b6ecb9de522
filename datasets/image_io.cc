#include "datasets/image_io.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <filesystem>
#include <fstream>
#include <limits>
#include <opencv2/core.hpp>
#include <opencv2/core/utils/logger.hpp>
#include <opencv2/imgcodecs.hpp>

#include "datasets/file_checks.h"

namespace sg {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

std::string SizeText(int width, int height) {
  return std::to_string(width) + "x" + std::to_string(height);
}

// Checks a PNG's structure before libpng sees it: libpng prints its errors
// on stderr, and a lying IHDR makes OpenCV allocate what it claims. Deflate
// compresses at most 1032:1, so more raw bytes than that cannot be real; a
// file cut short lacks the final IEND chunk.
Status CheckPngStructure(const std::string& path, std::uint64_t file_bytes) {
  unsigned char head[26] = {};
  std::ifstream in(path, std::ios::binary);
  in.read(reinterpret_cast<char*>(head), sizeof(head));
  static const unsigned char kMagic[8] = {0x89, 'P',  'N',  'G',
                                          '\r', '\n', 0x1a, '\n'};
  if (in.gcount() < 8 || !std::equal(kMagic, kMagic + 8, head)) {
    return Status::Ok();  // not a PNG: left to imread
  }
  if (in.gcount() < 26) return DataLossError(path + ": truncated PNG header");
  auto be32 = [&](int at) {
    return std::uint64_t{head[at]} << 24 | std::uint64_t{head[at + 1]} << 16 |
           std::uint64_t{head[at + 2]} << 8 | head[at + 3];
  };
  const std::uint64_t width = be32(16), height = be32(20);
  const std::uint64_t raw_bytes = width * height * (head[24] > 8 ? 2 : 1);
  if (raw_bytes > 1032 * file_bytes + 4096) {
    return DataLossError(path + ": PNG header claims " + std::to_string(width) +
                         "x" + std::to_string(height) +
                         " pixels, more than the file can hold (truncated "
                         "or corrupt)");
  }
  char tail[8] = {};
  in.clear();
  in.seekg(-12, std::ios::end);
  in.read(tail, sizeof(tail));
  if (!in || std::string(tail + 4, 4) != "IEND") {
    return DataLossError(path + ": truncated PNG (no IEND chunk at the end)");
  }
  return Status::Ok();
}

// Only the formats the datasets use (PNG, TIFF) and common RGB ones (JPEG,
// BMP, PNM) reach imread: it tries every codec OpenCV was built with, and
// Debian's GDCM (DICOM) decoder aborts on an assert for a corrupt file with
// "DICM" at byte 128 (found by image_fuzzer), so a hostile depth.png could
// kill the process.
Status CheckKnownImageFormat(const std::string& path) {
  unsigned char h[4] = {};
  std::ifstream in(path, std::ios::binary);
  in.read(reinterpret_cast<char*>(h), sizeof(h));
  const auto n = in.gcount();
  const bool png = n >= 4 && h[0] == 0x89 && h[1] == 'P' && h[2] == 'N' &&
                   h[3] == 'G';
  const bool tiff = n >= 4 && ((h[0] == 'I' && h[1] == 'I' && h[2] == 42 &&
                                h[3] == 0) ||
                               (h[0] == 'M' && h[1] == 'M' && h[2] == 0 &&
                                h[3] == 42));
  const bool jpeg = n >= 3 && h[0] == 0xff && h[1] == 0xd8 && h[2] == 0xff;
  const bool bmp = n >= 2 && h[0] == 'B' && h[1] == 'M';
  const bool pnm = n >= 2 && h[0] == 'P' && h[1] >= '1' && h[1] <= '6';
  if (png || tiff || jpeg || bmp || pnm) return Status::Ok();
  return DataLossError(path +
                       ": not a PNG, TIFF, JPEG, BMP or PNM image (unknown "
                       "file signature)");
}

// imread reports undecodable data as an empty image; some codecs throw.
Status Decode(const std::string& path, int flags, cv::Mat* image) {
  std::uint64_t file_bytes = 0;
  SG_RETURN_IF_ERROR(CheckReadableFile(path, &file_bytes));
  SG_RETURN_IF_ERROR(CheckKnownImageFormat(path));
  SG_RETURN_IF_ERROR(CheckPngStructure(path, file_bytes));
  // OpenCV logs decoder trouble on stderr; failures are reported as Status.
  cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
  try {
    *image = cv::imread(path, flags);
  } catch (const std::exception& e) {
    return DataLossError(path + ": cannot be decoded as an image: " + e.what());
  }
  if (image->empty()) {
    return DataLossError(path +
                         ": cannot be decoded as an image (truncated or not "
                         "an image file)");
  }
  return Status::Ok();
}

Status Encode(const std::string& path, const cv::Mat& image) {
  SG_RETURN_IF_ERROR(CheckWritableLocation(path));
  bool written = false;
  try {
    written = cv::imwrite(path, image);
  } catch (const std::exception& e) {
    return InternalError(path + ": cannot write the image: " + e.what());
  }
  if (!written) return InternalError(path + ": cannot write the image");
  return Status::Ok();
}

float ValidDepthOrNaN(float z_m) {
  return std::isfinite(z_m) && z_m > 0 ? z_m : kNaN;
}

}  // namespace

Status ReadDepthImage(const std::string& path, DepthUnits units,
                      DepthImage* depth) {
  cv::Mat image;
  SG_RETURN_IF_ERROR(Decode(path, cv::IMREAD_UNCHANGED, &image));
  if (image.channels() != 1) {
    return DataLossError(path + ": depth image has " +
                         std::to_string(image.channels()) +
                         " channels, expected 1");
  }
  const bool is_u16 = image.depth() == CV_16U;
  const bool is_f32 = image.depth() == CV_32F;
  if ((units == DepthUnits::kMillimetres && !is_u16) ||
      (units == DepthUnits::kMetres && !is_f32) || (!is_u16 && !is_f32)) {
    return DataLossError(
        path +
        ": depth pixels must be 16-bit unsigned (millimetres) or "
        "32-bit float (metres) as requested; this file's do not fit");
  }
  DepthImage out;
  out.width = image.cols;
  out.height = image.rows;
  out.depth_m.resize(image.total());
  for (int v = 0; v < image.rows; ++v) {
    for (int u = 0; u < image.cols; ++u) {
      const float z_m = is_u16 ? image.at<std::uint16_t>(v, u) * 0.001f
                               : image.at<float>(v, u);
      out.depth_m[static_cast<std::size_t>(v) * out.width + u] =
          ValidDepthOrNaN(z_m);
    }
  }
  *depth = std::move(out);
  return Status::Ok();
}

Status WriteDepthImage(const std::string& path, const DepthImage& depth,
                       DepthUnits units) {
  if (depth.width <= 0 || depth.height <= 0 ||
      depth.depth_m.size() !=
          static_cast<std::size_t>(depth.width) * depth.height) {
    return InvalidArgumentError(path +
                                ": depth image is empty or its size "
                                "is inconsistent");
  }
  if (units == DepthUnits::kAuto) {
    units = std::filesystem::path(path).extension() == ".png"
                ? DepthUnits::kMillimetres
                : DepthUnits::kMetres;
  }
  if (units == DepthUnits::kMetres) {
    cv::Mat image(depth.height, depth.width, CV_32F,
                  const_cast<float*>(depth.depth_m.data()));
    return Encode(path, image);
  }
  cv::Mat image(depth.height, depth.width, CV_16U);
  for (int v = 0; v < depth.height; ++v) {
    for (int u = 0; u < depth.width; ++u) {
      const float mm = std::round(
          depth.depth_m[static_cast<std::size_t>(v) * depth.width + u] *
          1000.0f);
      image.at<std::uint16_t>(v, u) = std::isfinite(mm) && mm > 0 && mm <= 65535
                                          ? static_cast<std::uint16_t>(mm)
                                          : 0;
    }
  }
  return Encode(path, image);
}

Status ReadRgbImage(const std::string& path, RgbImage* rgb) {
  cv::Mat bgr;
  SG_RETURN_IF_ERROR(Decode(path, cv::IMREAD_COLOR, &bgr));
  RgbImage out;
  out.width = bgr.cols;
  out.height = bgr.rows;
  out.pixels.resize(bgr.total());
  for (int v = 0; v < bgr.rows; ++v) {
    for (int u = 0; u < bgr.cols; ++u) {
      const cv::Vec3b c = bgr.at<cv::Vec3b>(v, u);
      out.pixels[static_cast<std::size_t>(v) * out.width + u] =
          Rgb8{c[2], c[1], c[0]};
    }
  }
  *rgb = std::move(out);
  return Status::Ok();
}

Status ReadDepthRgbPair(const std::string& depth_path,
                        const std::string& rgb_path,
                        const CameraIntrinsics& intrinsics, DepthUnits units,
                        Frame* frame) {
  if (!intrinsics.IsValid()) {
    return InvalidArgumentError(depth_path +
                                ": camera intrinsics need fx, fy > 0");
  }
  DepthImage depth;
  SG_RETURN_IF_ERROR(ReadDepthImage(depth_path, units, &depth));
  RgbImage rgb;
  SG_RETURN_IF_ERROR(ReadRgbImage(rgb_path, &rgb));
  if (depth.width != rgb.width || depth.height != rgb.height) {
    return FailedPreconditionError(depth_path + ": depth image is " +
                                   SizeText(depth.width, depth.height) +
                                   " but RGB image " + rgb_path + " is " +
                                   SizeText(rgb.width, rgb.height));
  }
  Frame out = Frame::Allocate(std::filesystem::path(depth_path).stem().string(),
                              depth.width, depth.height);
  out.intrinsics = intrinsics;
  for (int v = 0; v < depth.height; ++v) {
    for (int u = 0; u < depth.width; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * depth.width + u;
      out.colors[i] = rgb.pixels[i];
      if (std::isnan(depth.depth_m[i])) continue;
      out.points[i] = intrinsics.BackProject(
          static_cast<float>(u), static_cast<float>(v), depth.depth_m[i]);
    }
  }
  if (out.CountValid() == 0) {
    return FailedPreconditionError(
        depth_path + ": no valid point (every depth is 0 or NaN)");
  }
  *frame = std::move(out);
  return Status::Ok();
}

Status WriteLabelPng(const std::string& path, const LabelImage& labels) {
  if (labels.empty()) {
    return InvalidArgumentError(path + ": label image is empty");
  }
  cv::Mat image(labels.height(), labels.width(), CV_16U,
                const_cast<Label*>(labels.data().data()));
  return Encode(path, image);
}

Status ReadLabelPng(const std::string& path, LabelImage* labels) {
  cv::Mat image;
  SG_RETURN_IF_ERROR(Decode(path, cv::IMREAD_UNCHANGED, &image));
  if (image.channels() != 1 ||
      (image.depth() != CV_16U && image.depth() != CV_8U)) {
    return DataLossError(path +
                         ": label image must be single-channel 8- or 16-bit");
  }
  image.convertTo(image, CV_16U);
  LabelImage out(image.cols, image.rows);
  for (int v = 0; v < image.rows; ++v) {
    for (int u = 0; u < image.cols; ++u) {
      out.at(u, v) = image.at<std::uint16_t>(v, u);
    }
  }
  *labels = std::move(out);
  return Status::Ok();
}

Status WriteRgbPng(const std::string& path, const Frame& frame) {
  if (!frame.IsConsistent() || frame.size() == 0) {
    return InvalidArgumentError(path + ": frame '" + frame.id +
                                "' is empty or inconsistent");
  }
  cv::Mat bgr(frame.height, frame.width, CV_8UC3);
  for (int v = 0; v < frame.height; ++v) {
    for (int u = 0; u < frame.width; ++u) {
      const Rgb8 c =
          frame.colors[static_cast<std::size_t>(v) * frame.width + u];
      bgr.at<cv::Vec3b>(v, u) = cv::Vec3b(c.b, c.g, c.r);
    }
  }
  return Encode(path, bgr);
}

}  // namespace sg
