// The eigenvector pass of EstimateOrganizedNormals (normal_rows.h): one
// row's normals and curvatures from its window covariances.
#include <cmath>
#include <cstddef>
#include <limits>

#include "algorithms/core/simd_clones.h"
#include "algorithms/normals/normal_rows.h"

namespace sg::normals_detail {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

// The second pass of an output row, over contiguous arrays (vectorised across
// pixels; no branch, every pixel computed, NaN where the window is missing
// or line-like): the normal is the smallest-eigenvalue eigenvector of the window
// covariance. The adjugate of a symmetric PSD matrix has the same
// eigenvectors with eigenvalues l2*l3 >= l1*l3 >= l1*l2, so its largest
// column approximates the normal and a power step refines it (the error
// shrinks by l1 / l2): several times cheaper than a 3x3 eigendecomposition
// and exact for a plane. Normals are turned towards the camera.
// (Every array is a parameter of its own: GCC vectorises this loop only when
// it sees each one as a distinct restrict pointer. The AoS output is written
// by the caller: interleaved stores stop the vectorisation.)
SG_SIMD_CLONES void RowNormals(
    int w, const float* __restrict cov_abcd, const float* __restrict cov_ef,
    const float* __restrict has, const float* __restrict xyz, float* __restrict out_x,
    float* __restrict out_y, float* __restrict out_z, float* __restrict out_curvature) {
  // Sums of three terms are associated as Eigen's unrolled reductions
  // (x + (y + z)), the form this code had before it was vectorised.
  for (int u = 0; u < w; ++u) {
    const float a = cov_abcd[4 * u], b = cov_abcd[4 * u + 1], c = cov_abcd[4 * u + 2],
                d = cov_abcd[4 * u + 3], e = cov_ef[2 * u], f = cov_ef[2 * u + 1];
    // Adjugate (symmetric): columns (A00 A01 A02), (A01 A11 A12), (A02 A12 A22).
    const float a00 = d * f - e * e, a01 = c * e - b * f, a02 = b * e - c * d;
    const float a11 = a * f - c * c, a12 = b * c - a * e, a22 = a * d - b * b;
    const float s0 = a00 * a00 + (a01 * a01 + a02 * a02);
    const float s1 = a01 * a01 + (a11 * a11 + a12 * a12);
    const float s2 = a02 * a02 + (a12 * a12 + a22 * a22);
    // The largest column (the first of equal ones), as selects.
    const bool take1 = s1 > s0;
    const float best01 = take1 ? s1 : s0;
    const bool take2 = s2 > best01;
    const float best = take2 ? s2 : best01;
    float x = take2 ? a02 : (take1 ? a01 : a00);
    float y = take2 ? a12 : (take1 ? a11 : a01);
    float z = take2 ? a22 : (take1 ? a12 : a02);
    const float trace = (a + d) + f;
    // l2 * l3 << trace^2 means a rank-1 (line-like) scatter.
    const bool line_like = !(best > 1e-12f * (trace * trace) * (trace * trace));
    const float scale = 1.0f / std::sqrt(best);
    x *= scale, y *= scale, z *= scale;
    float nx = a00 * x + (a01 * y + a02 * z);  // one power step
    float ny = a01 * x + (a11 * y + a12 * z);
    float nz = a02 * x + (a12 * y + a22 * z);
    const float norm = 1.0f / std::sqrt(nx * nx + (ny * ny + nz * nz));
    nx *= norm, ny *= norm, nz *= norm;
    const float cx = a * nx + (b * ny + c * nz), cy = b * nx + (d * ny + e * nz),
                cz = c * nx + (e * ny + f * nz);
    const float rayleigh = (nx * cx + (ny * cy + nz * cz)) / trace;
    const float curvature = trace > 0 ? rayleigh : 0.0f;
    const float px = xyz[3 * u], py = xyz[3 * u + 1], pz = xyz[3 * u + 2];
    const float flip = (nx * px + (ny * py + nz * pz)) > 0 ? -1.0f : 1.0f;
    const bool keep = !line_like && has[u] != 0.0f;
    out_x[u] = keep ? nx * flip : kNaN;
    out_y[u] = keep ? ny * flip : kNaN;
    out_z[u] = keep ? nz * flip : kNaN;
    out_curvature[u] = keep ? curvature : kNaN;
  }
}

// The row's SoA normals into the AoS output (x0 y0 z0 x1 ...): a separate
// clone, since GCC vectorises the interleaving stores (with permutes) only
// in a loop of their own.
SG_SIMD_CLONES void InterleaveRow(int w, const float* __restrict x, const float* __restrict y,
                                  const float* __restrict z, float* __restrict xyz) {
  for (int u = 0; u < w; ++u) xyz[3 * u] = x[u], xyz[3 * u + 1] = y[u], xyz[3 * u + 2] = z[u];
}

}  // namespace

void RowNormalsFromCovariance(int w, const float* cov, const float* has_window,
                              const float* xyz, float* scratch, float* out_xyz,
                              float* out_curvature) {
  // The output rows are beyond the L2 (frame-sized arrays, last written a
  // frame ago): asking for them before RowNormals hides their write-allocate
  // misses (session 9: InterleaveRow's stores waited on them, 6-7 % of the
  // stage's perf samples, 2 % after).
  const char* out = reinterpret_cast<const char*>(out_xyz);
  for (std::size_t k = 0; k < 3 * sizeof(float) * w; k += 64) __builtin_prefetch(out + k, 1, 3);
  const char* curv = reinterpret_cast<const char*>(out_curvature);
  for (std::size_t k = 0; k < sizeof(float) * w; k += 64) __builtin_prefetch(curv + k, 1, 3);
  RowNormals(w, cov, cov + 4 * w, has_window, xyz, scratch, scratch + w, scratch + 2 * w,
             out_curvature);
  InterleaveRow(w, scratch, scratch + w, scratch + 2 * w, out_xyz);
}

}  // namespace sg::normals_detail
