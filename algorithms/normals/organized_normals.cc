#include "algorithms/normals/organized_normals.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "algorithms/normals/normal_rows.h"

namespace sg {
namespace {

// NearEdgeFill's per-thread buffers, reused across frames.
thread_local std::vector<std::size_t> waiting;
thread_local std::vector<std::pair<std::size_t, std::size_t>> copies[2];

}  // namespace

bool NormalOptions::IsValid(std::string* why) const {
  auto fail = [&](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (!(support_radius_m > 0)) return fail("normals.support_radius_m must be > 0");
  if (min_half_window_px < 1) return fail("normals.min_half_window_px must be >= 1");
  if (max_half_window_px < min_half_window_px ||
      max_half_window_px > normals_detail::kMaxHalfWindowPx)
    return fail("normals.max_half_window_px must be in [min_half_window_px, 50]");
  if (!(target_noise_rad >= 0 && target_noise_rad <= 1))
    return fail("normals.target_noise_rad must be in [0, 1] (0: off)");
  if (!(axial_noise_per_m > 0 && axial_noise_per_m <= 1))
    return fail("normals.axial_noise_per_m must be in (0, 1]");
  if (estimate_axial_noise && !(target_noise_rad > 0))
    return fail("normals.estimate_axial_noise needs normals.target_noise_rad > 0");
  if (!(max_depth_change_factor > 0))
    return fail("normals.max_depth_change_factor must be > 0");
  if (!(min_valid_fraction > 0 && min_valid_fraction <= 1))
    return fail("normals.min_valid_fraction must be in (0, 1]");
  return true;
}

std::size_t NormalImage::CountValid() const {
  return static_cast<std::size_t>(std::count_if(
      normals.begin(), normals.end(),
      [](const Eigen::Vector3f& n) { return std::isfinite(n.x()); }));
}

namespace normals_detail {

NearEdgeFill::NearEdgeFill(const Frame& frame, float depth_change_factor, NormalImage* out)
    : frame_(frame), factor_(depth_change_factor), out_(out), todo_(waiting),
      previous_(copies[0]), current_(copies[1]) {
  todo_.clear(), previous_.clear(), current_.clear();
}

std::size_t NearEdgeFill::Source(std::size_t i) const {
  const int w = frame_.width, h = frame_.height;
  const int u = static_cast<int>(i % w), v = static_cast<int>(i / w);
  const float zi = frame_.points[i].z();
  float best_dz = factor_ * zi;
  std::size_t best = i;
  if (u > 0 && v > 0 && u + 1 < w && v + 1 < h) {
    // Inside the image: the same scan without bounds checks and with
    // selects instead of branches (whether a neighbour has a normal, and
    // whether it is the nearest in depth so far, are data-dependent:
    // session 8 measured the branchy scan at ~3 % of the front end).
    const std::size_t row = frame_.width;
    const std::size_t first = i - row - 1;
    for (std::size_t r = 0; r < 3; ++r) {
      for (std::size_t c = 0; c < 3; ++c) {
        const std::size_t j = first + r * row + c;
        const float dz = std::fabs(frame_.points[j].z() - zi);
        const bool take = out_->IsValid(j) & (dz <= best_dz);
        best_dz = take ? dz : best_dz;
        best = take ? j : best;
      }
    }
    return best;
  }
  for (int dv = -1; dv <= 1; ++dv) {
    for (int du = -1; du <= 1; ++du) {
      const int uu = u + du, vv = v + dv;
      if (uu < 0 || vv < 0 || uu >= w || vv >= h) continue;
      const std::size_t j = static_cast<std::size_t>(vv) * w + uu;
      if (!out_->IsValid(j)) continue;
      const float dz = std::fabs(frame_.points[j].z() - zi);
      if (dz <= best_dz) best_dz = dz, best = j;
    }
  }
  return best;
}

void NearEdgeFill::Apply(std::vector<std::pair<std::size_t, std::size_t>>* copies) {
  for (const auto& [i, j] : *copies) {
    out_->normals[i] = out_->normals[j];
    out_->curvature[i] = out_->curvature[j];
  }
  copies->clear();
}

void NearEdgeFill::RowDone(int v) {
  if (v == 0) return;
  const std::size_t end = static_cast<std::size_t>(v) * frame_.width;  // row v's first pixel
  for (; scanned_ < todo_.size() && todo_[scanned_] < end; ++scanned_) {
    const std::size_t i = todo_[scanned_], j = Source(i);
    if (j != i) current_.emplace_back(i, j);
  }
  Apply(&previous_);  // row v - 2: both its neighbour rows are scanned
  std::swap(previous_, current_);
}

void NearEdgeFill::Finish(int waves) {
  // The first wave (always run: waves = max_half_window_px + 1 >= 2) ends.
  for (; scanned_ < todo_.size(); ++scanned_) {
    const std::size_t i = todo_[scanned_], j = Source(i);
    if (j != i) current_.emplace_back(i, j);
  }
  Apply(&previous_), Apply(&current_);
  std::erase_if(todo_, [&](std::size_t i) { return out_->IsValid(i); });
  for (int wave = 1; wave < waves && !todo_.empty(); ++wave) {
    for (const std::size_t i : todo_) {
      const std::size_t j = Source(i);
      if (j != i) current_.emplace_back(i, j);
    }
    if (current_.empty()) break;
    Apply(&current_);
    std::erase_if(todo_, [&](std::size_t i) { return out_->IsValid(i); });
  }
}

}  // namespace normals_detail

Status EstimateOrganizedNormals(const Frame& frame, const NormalOptions& options,
                                NormalImage* out) {
  std::string why;
  if (!options.IsValid(&why)) return InvalidArgumentError(why);
  if (!frame.IsConsistent() || frame.width == 0 || frame.height == 0) {
    return InvalidArgumentError("frame '" + frame.id +
                                "' is empty or its sizes disagree");
  }
  const std::size_t n = frame.size();
  out->width = frame.width;
  out->height = frame.height;
  // Every pixel is written below (NaN where there is no normal).
  out->normals.resize(n);
  out->curvature.resize(n);
  out->axial_noise_per_m = options.target_noise_rad > 0 ? options.axial_noise_per_m : 0.0f;
  out->noise_estimate.reset();
  NormalOptions used = options;
  if (options.estimate_axial_noise) {
    // Only with the noise window on (IsValid), so the default path neither
    // measures nor changes anything.
    DepthNoiseOptions noise;
    noise.max_depth_change_factor = options.max_depth_change_factor;
    DepthNoiseEstimate& e = out->noise_estimate.emplace();
    SG_RETURN_IF_ERROR(EstimateDepthNoise(frame, noise, &e));
    if (e.ok) {
      used.axial_noise_per_m = static_cast<float>(e.axial_noise_per_m);
      out->axial_noise_per_m = used.axial_noise_per_m;
    } else {
      e.message += "; normals use normals.axial_noise_per_m instead";
    }
  }
  normals_detail::NearEdgeFill fill(frame, options.max_depth_change_factor, out);
  normals_detail::EstimateRowNormals(frame, used, out, &fill);
  fill.Finish(options.max_half_window_px + 1);
  return Status::Ok();
}

}  // namespace sg
