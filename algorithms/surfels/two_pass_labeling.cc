#include "algorithms/surfels/two_pass_labeling.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <optional>
#include <utility>
#include <vector>

#include "algorithms/core/simd_clones.h"
#include "algorithms/surfels/two_pass_rows.h"

namespace sg {
namespace {

using two_pass_detail::EquivalenceTable;
using two_pass_detail::LabelRow;
using two_pass_detail::LabelRowScratchBytes;

// The link code of every pixel of one row (the labelling loop reads only
// these): bit 3 = the pixel is valid, bits 0, 1, 2 = Eq. 1 joins it with its
// left, left-top, top neighbour (D_c^2 < threshold^2) and that neighbour is
// valid; 0 for an invalid pixel. `prev` is the row above (for row 0 any
// row, with valid_above all 0); valid flags are 0 or 1 (PointFeatures). An
// invalid pixel has a NaN point, beta or gamma, so a comparison with it is
// false; the validity masks make the code safe even for features whose
// valid flags and NaNs disagree.
struct RowArrays {
  const float *x, *y, *z, *beta, *gamma;
};
struct ComparatorConstants {
  float t2, inv_beta, inv_gamma, inv_fx, step_per_m2, diagonal;
};

// Cloned for AVX-512 / AVX2 (dispatched at load time), SSE2 otherwise; no
// FMA, so every clone gives the same bits. One loop for the three
// neighbours: the pixel's point, features and Eq. 2's spacing are loaded and
// computed once (the top and left terms share 1 / spacing; the same
// expressions as before, so the same bits). `bits` is a row of scratch.
// The arrays are copied into local restrict pointers: the outputs may alias
// anything, and GCC would otherwise reload the struct's pointers after
// every store and vectorise nothing.
SG_SIMD_CLONES void RowComparisons(int w, const RowArrays& cur, const RowArrays& prev,
                                   const ComparatorConstants& c,
                                   const std::uint8_t* __restrict valid,
                                   const std::uint8_t* __restrict valid_above,
                                   std::uint32_t* __restrict bits,
                                   std::uint8_t* __restrict code) {
  const float* __restrict x = cur.x;
  const float* __restrict y = cur.y;
  const float* __restrict z = cur.z;
  const float* __restrict beta = cur.beta;
  const float* __restrict gamma = cur.gamma;
  const float* __restrict px = prev.x;
  const float* __restrict py = prev.y;
  const float* __restrict pz = prev.z;
  const float* __restrict pb = prev.beta;
  const float* __restrict pg = prev.gamma;
  const float t2 = c.t2, inv_beta = c.inv_beta, inv_gamma = c.inv_gamma;
  const float inv_fx = c.inv_fx, step_per_m2 = c.step_per_m2, diagonal = c.diagonal;
  // D_c^2 of Eq. 2 between (u, this row) and (ub, row q).
  auto d2 = [&](int u, const float* qx, const float* qy, const float* qz, const float* qb,
                const float* qg, int ub, float inv_spacing) {
    const float dx = x[u] - qx[ub], dy = y[u] - qy[ub], dz = z[u] - qz[ub];
    const float dp2 = (dx * dx + dy * dy + dz * dz) * (inv_spacing * inv_spacing);
    const float db = (beta[u] - qb[ub]) * inv_beta;
    const float dg = (gamma[u] - qg[ub]) * inv_gamma;
    return dp2 + db * db + dg * dg;
  };
  // The comparator bits (without validity) go to 32-bit words, then the
  // codes to bytes in a second loop: with the byte output in the float loop
  // GCC's AVX-512 clone took 64 pixels per step (4 float vectors of each
  // input, spilling registers) and left up to 63 pixels of every row to a
  // scalar epilogue, which made the one loop slower than three.
  {
    const float footprint = z[0] * inv_fx, step = step_per_m2 * z[0] * z[0];
    const float inv_side = 1.0f / (footprint + step);
    bits[0] = d2(0, px, py, pz, pb, pg, 0, inv_side) < t2 ? 4u : 0u;
  }
  for (int u = 1; u < w; ++u) {
    const float footprint = z[u] * inv_fx, step = step_per_m2 * z[u] * z[u];
    const float inv_side = 1.0f / (footprint + step);
    const float inv_diagonal = 1.0f / (diagonal * footprint + step);
    const std::uint32_t left = d2(u, x, y, z, beta, gamma, u - 1, inv_side) < t2 ? 1u : 0u;
    const std::uint32_t diag = d2(u, px, py, pz, pb, pg, u - 1, inv_diagonal) < t2 ? 2u : 0u;
    const std::uint32_t top = d2(u, px, py, pz, pb, pg, u, inv_side) < t2 ? 4u : 0u;
    bits[u] = left | diag | top;
  }
  code[0] = static_cast<std::uint8_t>((8u | (bits[0] & (valid_above[0] << 2))) * valid[0]);
  for (int u = 1; u < w; ++u) {
    const std::uint32_t mask = valid[u - 1] | (valid_above[u - 1] << 1) | (valid_above[u] << 2);
    code[u] = static_cast<std::uint8_t>((8u | (bits[u] & mask)) * valid[u]);
  }
}

// Structure-of-arrays copy of the points (vectorised de-interleave).
SG_SIMD_CLONES void SplitXyz(
    std::size_t n, const float* __restrict xyz, float* __restrict x, float* __restrict y,
    float* __restrict z) {
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = xyz[3 * i], y[i] = xyz[3 * i + 1], z[i] = xyz[3 * i + 2];
  }
}

// Second-pass lookup: every provisional label to its final label.
SG_SIMD_CLONES void Relabel(std::size_t n, const std::uint32_t* __restrict final_label,
                            std::uint32_t* __restrict lab) {
  for (std::size_t i = 0; i < n; ++i) lab[i] = final_label[lab[i]];
}

}  // namespace

float ComparatorDistance(const Frame& frame, const PointFeatures& features,
                         const ComparatorOptions& options, std::size_t i,
                         std::size_t j, float d_px) {
  const Eigen::Vector3f& pi = frame.points[i];
  const float spacing = LocalSpacingM(pi.z(), d_px, frame.intrinsics.fx_px,
                                      options.depth_step_per_m2);
  const float dp = (pi - frame.points[j]).norm() / spacing;
  const float db =
      (features.beta_rad[i] - features.beta_rad[j]) / options.beta_scale_rad;
  const float dg =
      (features.gamma_rad[i] - features.gamma_rad[j]) / options.gamma_scale_rad;
  return std::sqrt(dp * dp + db * db + dg * dg);
}

namespace {

// The two passes, the first one row by row: Row(v) labels row v once rows
// v - 1 and v of the features are final (TwoPassLabeling calls it for every
// row in turn; ComputeFeaturesAndTwoPass as soon as the features stage has
// finished the row); Finish() runs the second pass. Sizes are checked by the
// caller.
class TwoPassLabeler {
 public:
  TwoPassLabeler(const Frame& frame, const PointFeatures& features,
                 const ComparatorOptions& options, std::vector<std::uint32_t>* labels)
      : frame_(frame),
        features_(features),
        c_{options.threshold * options.threshold, 1.0f / options.beta_scale_rad,
           1.0f / options.gamma_scale_rad, 1.0f / frame.intrinsics.fx_px,
           options.depth_step_per_m2, std::numbers::sqrt2_v<float>},
        w_(frame.width),
        table_(frame.size()) {
    // Structure-of-arrays points of the current and the previous row only
    // (per-thread, reused across frames): a frame-sized copy would cost a
    // second pass over memory for nothing.
    thread_local std::vector<float> xyz_buffer;
    thread_local std::vector<std::uint8_t> bits_buffer;
    xyz_buffer.resize(6 * static_cast<std::size_t>(w_));
    thread_local std::vector<std::uint32_t> links_buffer;
    links_buffer.resize(w_);
    links_ = links_buffer.data();
    bits_buffer.resize(2 * static_cast<std::size_t>(w_) + LabelRowScratchBytes(w_));
    cur_xyz_ = xyz_buffer.data(), prev_xyz_ = cur_xyz_ + 3 * w_;
    code_ = bits_buffer.data(), no_row_ = code_ + w_, work_ = no_row_ + w_;
    std::fill(no_row_, no_row_ + w_, 0);  // validity of the row above row 0
    labels->resize(frame.size());         // every pixel is written by LabelRow
    lab_ = labels->data();
  }

  // First pass over row v (rows 0 .. v - 1 done).
  void Row(int v) {
    static_assert(sizeof(Eigen::Vector3f) == 3 * sizeof(float));
    const int w = w_;
    const std::size_t row = static_cast<std::size_t>(v) * w;
    const float* points = frame_.points.data()->data();
    const float *beta = features_.beta_rad.data(), *gamma = features_.gamma_rad.data();
    const std::uint8_t* valid = features_.valid.data();
    SplitXyz(w, points + 3 * row, cur_xyz_, cur_xyz_ + w, cur_xyz_ + 2 * w);
    const RowArrays cur{cur_xyz_, cur_xyz_ + w, cur_xyz_ + 2 * w, beta + row, gamma + row};
    const std::size_t above = v > 0 ? row - w : row;  // unused when v = 0
    const RowArrays prev{prev_xyz_, prev_xyz_ + w, prev_xyz_ + 2 * w, beta + above,
                         gamma + above};
    // Row 0 compares with itself; no_row_ (all 0) drops those links.
    RowComparisons(w, cur, v > 0 ? prev : cur, c_, valid + row, v > 0 ? valid + above : no_row_,
                   links_, code_);
    // The rows below are written later, so a run's fill may spill into them.
    const int limit = v + 1 < frame_.height ? 2 * w : w;
    LabelRow(w, code_, lab_ + above, &table_, lab_ + row, limit, work_);
    std::swap(cur_xyz_, prev_xyz_);
  }

  // Second pass: every provisional label becomes its set's final label,
  // numbered in raster order of first appearance. Provisional labels are
  // created in raster order and a set's root is its smallest label, so the
  // sets appear in the order of their roots: one sweep over the table in
  // label order resolves every label (a root numbers its set, any other
  // label copies its parent's number), then the image is a lookup.
  // Returns the number of segments.
  std::uint32_t Finish() {
    const std::uint32_t num_provisional = table_.size();
    thread_local std::vector<std::uint32_t> final_label;
    // A label's parent is not larger than it (unions hang the larger root
    // under the smaller, path halving only shortens paths), so in label
    // order its parent's number is final before it is needed: no Find, and
    // a select, not a branch, between a root's new number and its parent's.
    // Every entry 1 .. num_provisional - 1 is written before it is used, so
    // no clearing pass (a root reads its own stale entry and drops it).
    if (final_label.size() < num_provisional) final_label.resize(num_provisional);
    const std::uint32_t* parent = table_.parent();
    std::uint32_t* out = final_label.data();
    out[0] = 0;
    std::uint32_t next = 0;
    for (std::uint32_t x = 1; x < num_provisional; ++x) {
      const std::uint32_t p = parent[x];
      const std::uint32_t root = p == x ? 1u : 0u;
      next += root;
      const std::uint32_t inherited = out[p];
      out[x] = root != 0 ? next : inherited;
    }
    Relabel(frame_.size(), final_label.data(), lab_);  // final_label[0] = 0
    return next;
  }

 private:
  const Frame& frame_;
  const PointFeatures& features_;
  const ComparatorConstants c_;
  const int w_;
  EquivalenceTable table_;
  float *cur_xyz_, *prev_xyz_;
  std::uint32_t* links_;  // comparator bits of the current row
  std::uint8_t *code_, *no_row_, *work_;
  std::uint32_t* lab_;
};

}  // namespace

Status TwoPassLabeling(const Frame& frame, const PointFeatures& features,
                       const ComparatorOptions& options,
                       std::vector<std::uint32_t>* labels,
                       std::uint32_t* num_segments) {
  if (!frame.IsConsistent() || features.width != frame.width ||
      features.height != frame.height || features.valid.size() != frame.size()) {
    return InvalidArgumentError("two-pass labelling: features of frame '" +
                                frame.id + "' do not match its size");
  }
  TwoPassLabeler labeler(frame, features, options, labels);
  for (int v = 0; v < frame.height; ++v) labeler.Row(v);
  *num_segments = labeler.Finish();
  return Status::Ok();
}

Status ComputeFeaturesAndTwoPass(const Frame& frame, const NormalImage& normals, int sigma_px,
                                 const ComparatorOptions& options, PointFeatures* features,
                                 std::vector<std::uint32_t>* labels,
                                 std::uint32_t* num_segments, StageTimings* timings) {
  // The labeller's constructor sizes the labels only; it reads the features
  // row by row, after ComputePointFeatures has sized and finished them.
  std::optional<TwoPassLabeler> labeler;
  using Clock = std::chrono::steady_clock;
  Clock::duration first_pass{};
  const Clock::time_point start = Clock::now();
  const double start_cpu_ms = ProcessCpuMs();
  SG_RETURN_IF_ERROR(ComputePointFeatures(frame, normals, sigma_px, features, [&](int v) {
    const Clock::time_point t0 = Clock::now();
    if (v == 0) labeler.emplace(frame, *features, options, labels);
    labeler->Row(v);
    first_pass += Clock::now() - t0;
  }));
  const Clock::time_point second_pass = Clock::now();
  *num_segments = labeler ? labeler->Finish() : 0;
  if (labeler == std::nullopt) labels->clear();
  if (timings != nullptr) {
    // Wall time of each stage as measured; the CPU time of the fused call is
    // split between them in the same proportion (one thread).
    const Clock::time_point end = Clock::now();
    const double wall_ms = std::chrono::duration<double, std::milli>(end - start).count();
    const double two_pass_ms =
        std::chrono::duration<double, std::milli>(first_pass + (end - second_pass)).count();
    const double cpu_ms = ProcessCpuMs() - start_cpu_ms;
    const double share = wall_ms > 0.0 ? two_pass_ms / wall_ms : 0.0;
    timings->push_back({"features", wall_ms - two_pass_ms, cpu_ms * (1.0 - share)});
    timings->push_back({"two_pass", two_pass_ms, cpu_ms * share});
  }
  return Status::Ok();
}

}  // namespace sg
