// Vector helpers for the per-surfel sums of the surfel stage (fragment
// means, the objective's references, the surfel records): x, y, z of a
// float point as the first three lanes of a double vector. Each lane is
// added in pixel order, as a scalar loop over Eigen::Vector3d would add it,
// so the sums have the same bits in every target_clones clone.
#pragma once

#include <Eigen/Core>
#include <cstring>

namespace sg {

typedef double Double4 __attribute__((vector_size(32), aligned(8)));
typedef double Double2 __attribute__((vector_size(16), aligned(8)));
typedef float Float4 __attribute__((vector_size(16), aligned(4)));

// (x, y, z, 0) of *p in double. With p_plus_one_readable (p + 1 lies inside
// the same array) the point is loaded as one 16-byte block. (An out
// parameter: returning a 32-byte vector by value changes the ABI between
// the AVX and the default clones, which GCC warns about.)
inline void LoadXyz(const Eigen::Vector3f* p, bool p_plus_one_readable,
                    Double4* out) {
  Float4 f;
  if (p_plus_one_readable) {
    std::memcpy(&f, p, sizeof(f));
    f = __builtin_shufflevector(f, Float4{}, 0, 1, 2, 4);
  } else {
    f = Float4{p->x(), p->y(), p->z(), 0.0f};
  }
  *out = __builtin_convertvector(f, Double4);
}

}  // namespace sg
