#include "algorithms/core/frame.h"

#include <algorithm>
#include <limits>

namespace sg {

Frame Frame::Allocate(std::string id, int width, int height) {
  Frame frame;
  frame.id = std::move(id);
  frame.width = width;
  frame.height = height;
  const std::size_t n = static_cast<std::size_t>(width) * height;
  constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
  frame.points.assign(n, Eigen::Vector3f(kNaN, kNaN, kNaN));
  frame.colors.assign(n, Rgb8{});
  return frame;
}

std::size_t Frame::CountValid() const {
  return static_cast<std::size_t>(
      std::count_if(points.begin(), points.end(), IsValidPoint));
}

bool Frame::IsConsistent() const {
  const std::size_t n = static_cast<std::size_t>(width) * height;
  return width >= 0 && height >= 0 && points.size() == n && colors.size() == n;
}

}  // namespace sg
