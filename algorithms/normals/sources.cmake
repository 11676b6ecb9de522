# Organized normal estimation (Sec. 3.1 input).
list(APPEND SG_ALGORITHMS_SOURCES normals/organized_normals.cc normals/normal_windows.cc
     normals/depth_noise_estimate.cc
     normals/normal_eigen.cc normals/normal_edge_distance.cc)
