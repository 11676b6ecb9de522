#include "experiments/results_io.h"

#include <unistd.h>

#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <system_error>

#include "datasets/image_io.h"

namespace sg::experiments {
namespace {

namespace fs = std::filesystem;

// A temporary name beside `path` that keeps its extension (OpenCV picks
// the encoder by it) and is unique per process.
std::string TempPathFor(const std::string& path) {
  const fs::path p(path);
  // Appended piecewise: GCC 12 reports a false -Wrestrict for
  // "literal" + std::string&& here (GCC bug 105651).
  std::string name = ".";
  name += p.stem().string();
  name += ".tmp";
  name += std::to_string(::getpid());
  name += p.extension().string();
  return (p.parent_path() / name).string();
}

Status RenameInto(const std::string& tmp, const std::string& path) {
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    return InternalError(
        path + ": cannot move the written file into place: " + ec.message());
  }
  return Status::Ok();
}

// Deterministic, well separated colours per label (golden-angle hues).
cv::Scalar LabelColor(Label label) {
  cv::Mat hsv(1, 1, CV_8UC3,
              cv::Scalar((label * 137) % 180, 200 + (label * 53) % 56, 255));
  cv::Mat bgr;
  cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
  const cv::Vec3b c = bgr.at<cv::Vec3b>(0, 0);
  return cv::Scalar(c[0], c[1], c[2]);
}

void DrawBoundaries(const SegmentationResult& seg, cv::Mat* image) {
  const LabelImage& labels = seg.object_labels;
  if (labels.width() != image->cols || labels.height() != image->rows) return;
  std::vector<char> support(labels.MaxLabel() + 1, 0);
  for (const ObjectHypothesis& h : seg.objects) {
    if (h.label < support.size()) support[h.label] = h.is_support;
  }
  for (int v = 0; v < labels.height(); ++v) {
    for (int u = 0; u < labels.width(); ++u) {
      const Label l = labels.at(u, v);
      if (l == kUnlabeled) continue;
      const bool edge = (u + 1 < labels.width() && labels.at(u + 1, v) != l) ||
                        (v + 1 < labels.height() && labels.at(u, v + 1) != l) ||
                        (u > 0 && labels.at(u - 1, v) != l) ||
                        (v > 0 && labels.at(u, v - 1) != l);
      if (!edge) continue;
      const cv::Scalar c =
          support[l] ? cv::Scalar(160, 160, 160) : LabelColor(l);
      image->at<cv::Vec3b>(v, u) = cv::Vec3b(c[0], c[1], c[2]);
    }
  }
}

cv::Point ToPoint(const Eigen::Vector2f& p) {
  return cv::Point(cvRound(p.x()), cvRound(p.y()));
}

void DrawGrasp(const Grasp& g, const CameraIntrinsics& intrinsics, bool best,
               cv::Mat* image) {
  const cv::Scalar color =
      best ? cv::Scalar(0, 0, 255) : cv::Scalar(0, 220, 255);
  std::vector<cv::Point> corners;
  for (const Eigen::Vector2f& c : g.rect_px) corners.push_back(ToPoint(c));
  cv::polylines(*image, corners, true, cv::Scalar(0, 200, 0), 2, cv::LINE_AA);
  cv::line(*image, ToPoint(g.pixel_g), ToPoint(g.pixel_q), color, 2,
           cv::LINE_AA);
  const Eigen::Vector3f p_m = 0.5f * (g.p_g + g.q_g);
  if (g.approach_point_m.z() > 0 && p_m.z() > 0) {
    cv::arrowedLine(*image, ToPoint(intrinsics.Project(g.approach_point_m)),
                    ToPoint(intrinsics.Project(p_m)), cv::Scalar(255, 80, 0), 2,
                    cv::LINE_AA, 0, 0.2);
  }
}

}  // namespace

Status WriteFileAtomic(const std::string& path, const std::string& contents) {
  const std::string tmp = TempPathFor(path);
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) return InternalError(path + ": cannot create the file");
    out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
    out.close();
    if (!out) {
      std::error_code ec;
      fs::remove(tmp, ec);
      return InternalError(path + ": cannot write the file");
    }
  }
  return RenameInto(tmp, path);
}

bool IsTemporaryName(const std::string& name) {
  if (name.size() < 6 || name[0] != '.') return false;
  const std::size_t at = name.rfind(".tmp");
  return at != std::string::npos && at > 0 && at + 4 < name.size() &&
         std::isdigit(static_cast<unsigned char>(name[at + 4]));
}

int RemoveTemporaries(const std::string& dir) {
  int removed = 0;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    if (!IsTemporaryName(entry.path().filename().string())) continue;
    std::error_code remove_ec;
    if (fs::remove_all(entry.path(), remove_ec) > 0) ++removed;
  }
  return removed;
}

Status WriteLabelPngAtomic(const std::string& path, const LabelImage& labels) {
  const std::string tmp = TempPathFor(path);
  Status status = WriteLabelPng(tmp, labels);
  if (!status.ok()) {
    std::error_code ec;
    fs::remove(tmp, ec);
    return InternalError(path + ": " + status.message());
  }
  return RenameInto(tmp, path);
}

Status WriteOverlayPng(const std::string& path, const Frame& frame,
                       const PipelineResult& result) {
  if (!frame.IsConsistent() || frame.size() == 0) {
    return InvalidArgumentError(path + ": frame '" + frame.id + "' is empty");
  }
  cv::Mat image(frame.height, frame.width, CV_8UC3);
  for (int v = 0; v < frame.height; ++v) {
    for (int u = 0; u < frame.width; ++u) {
      const Rgb8& c =
          frame.colors[static_cast<std::size_t>(v) * frame.width + u];
      image.at<cv::Vec3b>(v, u) = cv::Vec3b(c.b, c.g, c.r);
    }
  }
  DrawBoundaries(result.segmentation, &image);
  // Draw the best last so that it stays on top.
  for (std::size_t k = result.grasps.size(); k-- > 0;) {
    DrawGrasp(result.grasps[k], frame.intrinsics, k == 0, &image);
  }
  const std::string tmp = TempPathFor(path);
  bool written = false;
  try {
    written = cv::imwrite(tmp, image);
  } catch (const cv::Exception&) {
    written = false;
  }
  if (!written) {
    std::error_code ec;
    fs::remove(tmp, ec);
    return InternalError(path + ": cannot write the overlay image");
  }
  return RenameInto(tmp, path);
}

Status WriteProcessOutputs(const std::string& dir, const Frame& frame,
                           const RunInfo& info, const PipelineResult& result) {
  const fs::path d(dir);
  const SegmentationResult& seg = result.segmentation;
  SG_RETURN_IF_ERROR(
      WriteLabelPngAtomic((d / "surfels.png").string(), seg.surfel_labels));
  // A method without objects (a superpixel baseline) writes an all-zero image
  // of the input's size, so that every output stays aligned with the input.
  const LabelImage objects = seg.object_labels.empty()
                                 ? LabelImage(frame.width, frame.height)
                                 : seg.object_labels;
  SG_RETURN_IF_ERROR(
      WriteLabelPngAtomic((d / "objects.png").string(), objects));
  SG_RETURN_IF_ERROR(WriteFileAtomic((d / "grasps.json").string(),
                                     GraspsJson(frame.id, result.grasps)));
  SG_RETURN_IF_ERROR(
      WriteOverlayPng((d / "overlay.png").string(), frame, result));
  return WriteFileAtomic((d / "report.json").string(),
                         ReportJson(info, result));
}

}  // namespace sg::experiments
