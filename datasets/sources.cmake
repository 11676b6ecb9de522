# Frame I/O (issue 2). Dataset loaders append their files below.
list(APPEND SG_DATASETS_SOURCES
  file_checks.cc
  frame_loader.cc
  image_io.cc
  pcd_header.cc
  pcd_io.cc
  ply_io.cc
)

# loaders: dataset readers (Cornell, OSD/mOSD, WRGBD) and the Cornell depth
# model calibration.
list(APPEND SG_DATASETS_SOURCES
  dataset_reader.cc
  cornell.cc
  cornell_depth_model.cc
  cornell_depth_calibration.cc
  mat_checks.cc
  osd.cc
  wrgbd.cc)

# Live (OpenNI2) and recorded (PCD directory) streams on PCL's grabbers: a
# library of their own (sg::datasets_stream), linked by the `stream` command
# only, so the targets that never stream (the ASan subset) do not build it.
list(APPEND SG_DATASETS_STREAM_SOURCES grabber_stream.cc)

# PCL console verbosity for the executable (pcl_console.h).
list(APPEND SG_DATASETS_SOURCES pcl_console.cc)
