# Grasp stage (Sec. 3.3): surfel boundaries with their normals (alpha, beta),
# reflection-symmetric grasping pairs, the shape descriptor, ranking and
# selection with the gripper pose, and the GraspSelector.
list(APPEND SG_ALGORITHMS_SOURCES
  grasping/grasp_options.cc
  grasping/surfel_boundary.cc
  grasping/symmetric_pairs.cc
  grasping/shape_descriptor.cc
  grasping/grasp_selection.cc
  grasping/pixel_lab.cc
  grasping/support_protrusions.cc
  grasping/object_outline.cc
  grasping/surfel_grasp_selector.cc)
# findContours for the boundary tracing (inside surfel_boundary.cc) and
# connected components (support_protrusions.cc).
list(APPEND SG_ALGORITHMS_PRIVATE_DEPS opencv_core opencv_imgproc)
