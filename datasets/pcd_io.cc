#include "datasets/pcd_io.h"

#include <pcl/PCLPointCloud2.h>
#include <pcl/console/print.h>
#include <pcl/io/pcd_io.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <limits>

#include "datasets/file_checks.h"

namespace sg {
namespace {

// PCL prints its own errors to the console; ours are Statuses. The level is
// process-global, so it is restored on exit.
class QuietPcl {
 public:
  QuietPcl() : previous_(pcl::console::getVerbosityLevel()) {
    pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
  }
  ~QuietPcl() { pcl::console::setVerbosityLevel(previous_); }
  QuietPcl(const QuietPcl&) = delete;
  QuietPcl& operator=(const QuietPcl&) = delete;

 private:
  pcl::console::VERBOSITY_LEVEL previous_;
};

double ReadScalar(const std::uint8_t* p, std::uint8_t datatype) {
  auto get = [p](auto v) {
    std::memcpy(&v, p, sizeof(v));
    return static_cast<double>(v);
  };
  switch (datatype) {
    case pcl::PCLPointField::INT8:
      return get(std::int8_t{});
    case pcl::PCLPointField::UINT8:
      return get(std::uint8_t{});
    case pcl::PCLPointField::INT16:
      return get(std::int16_t{});
    case pcl::PCLPointField::UINT16:
      return get(std::uint16_t{});
    case pcl::PCLPointField::INT32:
      return get(std::int32_t{});
    case pcl::PCLPointField::UINT32:
      return get(std::uint32_t{});
    case pcl::PCLPointField::FLOAT32:
      return get(float{});
    case pcl::PCLPointField::FLOAT64:
      return get(double{});
    default:
      return std::numeric_limits<double>::quiet_NaN();
  }
}

const pcl::PCLPointField* FindPclField(const pcl::PCLPointCloud2& cloud,
                                       const std::string& name) {
  for (const auto& f : cloud.fields) {
    if (f.name == name) return &f;
  }
  return nullptr;
}

Status CheckFieldsUsable(const PcdHeaderInfo& h) {
  std::string missing;
  for (const char* name : {"x", "y", "z"}) {
    const int i = h.FindField(name);
    if (i < 0) {
      if (!missing.empty()) missing += ' ';
      missing += name;
    } else if (h.fields[i].type != 'F') {
      return DataLossError(h.path + ": field " + name +
                           " is not floating point");
    }
  }
  if (!missing.empty()) {
    return FailedPreconditionError(h.path + ": no x/y/z fields (missing " +
                                   missing + "; fields are " + h.FieldNames() +
                                   ")");
  }
  for (const char* name : {"rgba", "rgb"}) {
    const int i = h.FindField(name);
    if (i >= 0 && h.fields[i].size_bytes != 4) {
      return DataLossError(h.path + ": colour field " + name +
                           " is not 4 bytes");
    }
  }
  return Status::Ok();
}

Status ReadBodyWithPcl(const PcdHeaderInfo& h, pcl::PCLPointCloud2* cloud) {
  QuietPcl quiet;
  int result = -1;
  try {
    pcl::PCDReader reader;
    Eigen::Vector4f origin;
    Eigen::Quaternionf orientation;
    int version = 0;
    result = reader.read(h.path, *cloud, origin, orientation, version);
  } catch (const std::exception& e) {
    return InternalError(h.path + ": PCL failed to read the file: " + e.what());
  } catch (...) {
    return InternalError(h.path + ": PCL failed to read the file");
  }
  if (result < 0) {
    return DataLossError(h.path + ": corrupt or truncated " +
                         PcdEncodingName(h.encoding) + " body");
  }
  const auto points = static_cast<std::uint64_t>(h.points);
  if (static_cast<std::uint64_t>(cloud->width) * cloud->height != points ||
      cloud->data.size() < points * cloud->point_step) {
    return DataLossError(h.path + ": body holds fewer points than the header");
  }
  return Status::Ok();
}

// Copies x y z and colour; non-finite or all-zero coordinates make the
// point invalid.
void ConvertPoints(const pcl::PCLPointCloud2& cloud, Frame* frame) {
  const pcl::PCLPointField* fx = FindPclField(cloud, "x");
  const pcl::PCLPointField* fy = FindPclField(cloud, "y");
  const pcl::PCLPointField* fz = FindPclField(cloud, "z");
  const pcl::PCLPointField* fc = FindPclField(cloud, "rgba");
  if (!fc) fc = FindPclField(cloud, "rgb");
  constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
  for (std::size_t i = 0; i < frame->size(); ++i) {
    const std::uint8_t* p = cloud.data.data() + i * cloud.point_step;
    const Eigen::Vector3f xyz(
        static_cast<float>(ReadScalar(p + fx->offset, fx->datatype)),
        static_cast<float>(ReadScalar(p + fy->offset, fy->datatype)),
        static_cast<float>(ReadScalar(p + fz->offset, fz->datatype)));
    // (0, 0, 0) is how some grabbers store "no return" instead of NaN.
    const bool valid = xyz.allFinite() && !xyz.isZero(0.0f);
    frame->points[i] = valid ? xyz : Eigen::Vector3f(kNaN, kNaN, kNaN);
    if (fc) {
      std::uint32_t packed = 0;
      std::memcpy(&packed, p + fc->offset, sizeof(packed));
      frame->colors[i] = Rgb8{static_cast<std::uint8_t>(packed >> 16),
                              static_cast<std::uint8_t>(packed >> 8),
                              static_cast<std::uint8_t>(packed)};
    }
  }
}

Status ConvertLabels(const pcl::PCLPointCloud2& cloud, const std::string& path,
                     Frame* frame) {
  const pcl::PCLPointField* fl = FindPclField(cloud, "label");
  if (!fl) return Status::Ok();
  LabelImage labels(frame->width, frame->height);
  for (std::size_t i = 0; i < labels.size(); ++i) {
    const double v = ReadScalar(
        cloud.data.data() + i * cloud.point_step + fl->offset, fl->datatype);
    if (!(v >= 0 && v <= 65535) || v != std::floor(v)) {
      const std::size_t u = i % frame->width, row = i / frame->width;
      char value[32];
      std::snprintf(value, sizeof(value), "%.10g", v);
      return DataLossError(path + ": label " + value + " at pixel (" +
                           std::to_string(u) + ", " + std::to_string(row) +
                           ") is not an integer in 0..65535");
    }
    labels[i] = static_cast<Label>(v);
  }
  frame->ground_truth.part_labels = std::move(labels);
  return Status::Ok();
}

}  // namespace

// Organized clouds from depth cameras were made by back-projecting each
// pixel, so u = fx * x / z + cx and v = fy * y / z + cy hold for every valid
// point: two linear least-squares fits recover the camera. Returns false when
// the points are not such a projection (RMS above kMaxFitRmsPx).
bool FitIntrinsics(const Frame& frame, CameraIntrinsics* intrinsics) {
  constexpr double kMaxFitRmsPx = 0.5;
  // Sums for u ~ a * s + b over (s = x/z, u) and (t = y/z, v).
  double n = 0, su = 0, suu = 0, pu = 0, u_sum = 0, uu = 0;
  double sv = 0, svv = 0, pv = 0, v_sum = 0, vv = 0;
  for (int v = 0; v < frame.height; ++v) {
    for (int u = 0; u < frame.width; ++u) {
      const Eigen::Vector3f& p =
          frame.points[static_cast<std::size_t>(v) * frame.width + u];
      if (!Frame::IsValidPoint(p) || p.z() <= 0) continue;
      const double s = p.x() / p.z(), t = p.y() / p.z();
      n += 1;
      su += s, suu += s * s, pu += s * u, u_sum += u, uu += double(u) * u;
      sv += t, svv += t * t, pv += t * v, v_sum += v, vv += double(v) * v;
    }
  }
  if (n < 100) return false;
  auto fit = [n](double s, double ss, double ps, double y, double yy,
                 double* slope, double* offset) {
    const double det = n * ss - s * s;
    if (det <= 0) return false;
    *slope = (n * ps - s * y) / det;
    *offset = (y - *slope * s) / n;
    // Residual sum of squares of y - (slope * s + offset), expanded.
    const double rss = yy - 2 * *slope * ps - 2 * *offset * y +
                       *slope * *slope * ss + 2 * *slope * *offset * s +
                       *offset * *offset * n;
    return *slope > 0 && rss / n <= kMaxFitRmsPx * kMaxFitRmsPx;
  };
  double fx, cx, fy, cy;
  if (!fit(su, suu, pu, u_sum, uu, &fx, &cx) ||
      !fit(sv, svv, pv, v_sum, vv, &fy, &cy)) {
    return false;
  }
  *intrinsics =
      CameraIntrinsics{static_cast<float>(fx), static_cast<float>(fy),
                       static_cast<float>(cx), static_cast<float>(cy)};
  return true;
}

Status ReadPcd(const std::string& path, Frame* frame,
               const PcdReadOptions& options, PcdHeaderInfo* header) {
  PcdHeaderInfo h;
  SG_RETURN_IF_ERROR(ReadPcdHeader(path, &h));
  if (header) *header = h;
  SG_RETURN_IF_ERROR(CheckFieldsUsable(h));
  if (options.require_organized && !h.organized()) {
    return FailedPreconditionError(
        path + ": not organized (height 1, " + std::to_string(h.width) +
        " points); methods need an organized cloud (WIDTH x HEIGHT image)");
  }
  pcl::PCLPointCloud2 cloud;
  SG_RETURN_IF_ERROR(ReadBodyWithPcl(h, &cloud));
  Frame out =
      Frame::Allocate(std::filesystem::path(path).stem().string(),
                      static_cast<int>(h.width), static_cast<int>(h.height));
  ConvertPoints(cloud, &out);
  if (!h.organized() || !FitIntrinsics(out, &out.intrinsics)) {
    out.intrinsics = CameraIntrinsics::KinectV1();
  }
  SG_RETURN_IF_ERROR(ConvertLabels(cloud, path, &out));
  if (options.require_valid_point && out.CountValid() == 0) {
    return FailedPreconditionError(path +
                                   ": no valid point (every point is NaN)");
  }
  *frame = std::move(out);
  return Status::Ok();
}

Status WritePcd(const std::string& path, const Frame& frame,
                PcdEncoding encoding, const LabelImage* labels) {
  PcdWriteOptions options;
  options.encoding = encoding;
  return WritePcd(path, frame, options, labels);
}

namespace {

void AddField(const std::string& name, std::uint8_t datatype,
              pcl::PCLPointCloud2* cloud) {
  pcl::PCLPointField f;
  f.name = name;
  f.offset = cloud->point_step;
  f.datatype = datatype;
  f.count = 1;
  cloud->fields.push_back(f);
  cloud->point_step += 4;
}

pcl::PCLPointCloud2 ToPcl(const Frame& frame, const PcdWriteOptions& options,
                          const LabelImage* labels) {
  pcl::PCLPointCloud2 cloud;
  cloud.width = static_cast<std::uint32_t>(frame.width);
  cloud.height = static_cast<std::uint32_t>(frame.height);
  cloud.is_bigendian = false;
  cloud.is_dense = frame.CountValid() == frame.size();
  cloud.point_step = 0;
  AddField("x", pcl::PCLPointField::FLOAT32, &cloud);
  AddField("y", pcl::PCLPointField::FLOAT32, &cloud);
  AddField("z", pcl::PCLPointField::FLOAT32, &cloud);
  const bool rgba = options.color_field == PcdColorField::kRgba;
  AddField(rgba ? "rgba" : "rgb",
           rgba ? pcl::PCLPointField::UINT32 : pcl::PCLPointField::FLOAT32,
           &cloud);
  if (labels) AddField("label", pcl::PCLPointField::UINT32, &cloud);
  cloud.row_step = cloud.point_step * cloud.width;
  cloud.data.resize(static_cast<std::size_t>(cloud.row_step) * cloud.height);
  for (std::size_t i = 0; i < frame.size(); ++i) {
    std::uint8_t* p = cloud.data.data() + i * cloud.point_step;
    std::memcpy(p, frame.points[i].data(), 3 * sizeof(float));
    const Rgb8 c = frame.colors[i];
    const std::uint32_t packed = 0xff000000u | (std::uint32_t{c.r} << 16) |
                                 (std::uint32_t{c.g} << 8) | c.b;
    std::memcpy(p + 12, &packed, sizeof(packed));
    if (labels) {
      const std::uint32_t label = (*labels)[i];
      std::memcpy(p + 16, &label, sizeof(label));
    }
  }
  return cloud;
}

}  // namespace

Status WritePcd(const std::string& path, const Frame& frame,
                const PcdWriteOptions& options, const LabelImage* labels) {
  if (!frame.IsConsistent() || frame.size() == 0) {
    return InvalidArgumentError(path + ": frame '" + frame.id +
                                "' is empty or inconsistent");
  }
  if (labels &&
      (labels->width() != frame.width || labels->height() != frame.height)) {
    return InvalidArgumentError(path +
                                ": label image size differs from the "
                                "frame's");
  }
  SG_RETURN_IF_ERROR(CheckWritableLocation(path));
  const pcl::PCLPointCloud2 cloud = ToPcl(frame, options, labels);
  QuietPcl quiet;
  int result = -1;
  try {
    pcl::PCDWriter writer;
    switch (options.encoding) {
      case PcdEncoding::kAscii:
        result = writer.writeASCII(path, cloud);
        break;
      case PcdEncoding::kBinary:
        result = writer.writeBinary(path, cloud);
        break;
      case PcdEncoding::kBinaryCompressed:
        result = writer.writeBinaryCompressed(path, cloud);
        break;
    }
  } catch (const std::exception& e) {
    return InternalError(path + ": PCL failed to write the file: " + e.what());
  }
  if (result < 0) return InternalError(path + ": PCL could not write the file");
  return Status::Ok();
}

}  // namespace sg
