// `surfelgrasp info INPUT`: what a frame file holds, before running anything
// on it. Unorganized PCDs are reported ("organized: no", exit 0) since info
// is a diagnostic; only the methods require organized clouds.
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <limits>
#include <memory>
#include <string>

#include "algorithms/core/frame.h"
#include "algorithms/normals/depth_noise_estimate.h"
#include "datasets/cornell.h"
#include "datasets/frame_loader.h"
#include "datasets/pcd_header.h"
#include "experiments/cli/commands.h"

namespace sg::cli {
namespace {

// Fields and encoding as the file states them: PCD headers list both; a
// depth image pair is described by its kind.
Status DescribeStorage(const std::string& input, std::string* fields,
                       std::string* encoding) {
  if (ClassifyFrameInput(input) == FrameInputKind::kPcd) {
    PcdHeaderInfo header;
    SG_RETURN_IF_ERROR(ReadPcdHeader(input, &header));
    *fields = header.FieldNames();
    *encoding = PcdEncodingName(header.encoding);
  } else if (ClassifyFrameInput(input) == FrameInputKind::kCornellTiff) {
    *fields =
        "cornell depth tiff + rgb (rgb: " + CornellRgbPathForDepth(input) + ")";
  } else {
    *fields = "depth rgb (image pair, rgb: " + RgbPathForDepth(input) + ")";
    *encoding = "image";
  }
  return Status::Ok();
}

std::string Fixed(double value, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.*f", decimals, value);
  return buffer;
}

void PrintFrame(const Frame& frame, std::ostream& out) {
  const std::size_t valid = frame.CountValid();
  float min_z = std::numeric_limits<float>::infinity();
  float max_z = -min_z;
  for (std::size_t i = 0; i < frame.size(); ++i) {
    if (!frame.IsValid(i)) continue;
    min_z = std::min(min_z, frame.points[i].z());
    max_z = std::max(max_z, frame.points[i].z());
  }
  out << "points: " << frame.size() << "\n"
      << "valid points: " << valid << " (ratio "
      << Fixed(static_cast<double>(valid) / frame.size(), 4) << ")\n"
      << "depth range: " << Fixed(min_z, 3) << " .. " << Fixed(max_z, 3)
      << " m\n";
  if (frame.ground_truth.part_labels) {
    out << "labels: " << frame.ground_truth.part_labels->CountSegments()
        << " segments, max label " << frame.ground_truth.part_labels->MaxLabel()
        << "\n";
  } else {
    out << "labels: none\n";
  }
  // The per-frame axial noise estimate (normals.estimate_axial_noise), with
  // its 0.25 m depth bins: whether sigma_z = c z^2 fits this sensor.
  if (frame.width < 3 || frame.height < 3) return;
  DepthNoiseOptions options;
  options.bin_width_m = 0.25f;
  DepthNoiseEstimate noise;
  if (!EstimateDepthNoise(frame, options, &noise).ok()) return;
  out << noise.message << "\n";
  for (const DepthNoiseBin& bin : noise.bins) {
    out << "  depth " << Fixed(bin.z_min_m, 2) << " .. " << Fixed(bin.z_max_m, 2)
        << " m: c = " << Fixed(bin.axial_noise_per_m * 1e3, 3) << "e-3 /m ("
        << bin.samples << " samples)\n";
  }
}

}  // namespace

int PrintFrameInfo(const std::string& input, std::ostream& out) {
  std::string fields, encoding;
  Status status = DescribeStorage(input, &fields, &encoding);
  Frame frame;
  FrameLoadOptions options;
  options.require_organized = false;
  if (status.ok()) status = LoadFrame(input, &frame, options);
  if (!status.ok()) return Fail(status.ToString());
  out << "input: " << input << "\n"
      << "width: " << frame.width << "\n"
      << "height: " << frame.height << "\n"
      << "organized: " << (frame.height > 1 ? "yes" : "no") << "\n"
      << "fields: " << fields << "\n"
      << "encoding: " << encoding << "\n";
  PrintFrame(frame, out);
  return 0;
}

void AddInfoCommand(CLI::App* app, int* exit_code) {
  CLI::App* cmd = app->add_subcommand(
      "info",
      "Print width, height, organized or not, fields, encoding, valid-point "
      "ratio, depth range and axial depth noise (c of sigma_z = c z^2, per "
      "0.25 m of depth) of INPUT (an organized or unorganized .pcd, or "
      "NAME_depth.png/.tiff with NAME_rgb.png beside it).");
  auto input = std::make_shared<std::string>();
  cmd->add_option("INPUT", *input, "frame file to describe")->required();
  cmd->callback(
      [input, exit_code] { *exit_code = PrintFrameInfo(*input, std::cout); });
}

}  // namespace sg::cli
