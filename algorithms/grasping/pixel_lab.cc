#include "algorithms/grasping/pixel_lab.h"

namespace sg {

PixelLab8::PixelLab8(const Frame& frame, const PointFeatures* features)
    : frame_(&frame),
      features_(features != nullptr && features->lab.size() == frame.size() &&
                        features->valid.size() == frame.size()
                    ? features
                    : nullptr),
      available_(frame.size() > 0 && frame.colors.size() == frame.size()) {}

}  // namespace sg
