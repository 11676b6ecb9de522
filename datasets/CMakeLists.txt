# sg::datasets: frame I/O, dataset loaders (OSD/mOSD, Cornell, WRGBD) and the
# synthetic scene generator. The only producer of Frame.
set(SG_DATASETS_SOURCES "")
set(SG_DATASETS_STREAM_SOURCES "")
# zlib: mat_checks.cc inflates compressed MAT variables to check them.
find_package(ZLIB REQUIRED)
include("${CMAKE_CURRENT_SOURCE_DIR}/sources.cmake" OPTIONAL)
include("${CMAKE_CURRENT_SOURCE_DIR}/synthetic/sources.cmake" OPTIONAL)
sg_add_library(datasets
  SOURCES ${SG_DATASETS_SOURCES}
  PUBLIC_DEPS sg::core
  PRIVATE_DEPS ${PCL_LIBRARIES} opencv_core opencv_imgproc opencv_imgcodecs
               PkgConfig::MATIO ZLIB::ZLIB Ceres::ceres)
if(TARGET sg_datasets AND SG_DATASETS_SOURCES)
  target_include_directories(sg_datasets SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
  target_compile_definitions(sg_datasets PRIVATE ${PCL_DEFINITIONS})
endif()

# sg::datasets_stream: the grabber streams (grabber_stream.h), on PCL's io.
sg_add_library(datasets_stream
  SOURCES ${SG_DATASETS_STREAM_SOURCES}
  PUBLIC_DEPS sg::datasets
  PRIVATE_DEPS ${PCL_LIBRARIES})
if(TARGET sg_datasets_stream AND SG_DATASETS_STREAM_SOURCES)
  target_include_directories(sg_datasets_stream SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
  target_compile_definitions(sg_datasets_stream PRIVATE ${PCL_DEFINITIONS})
endif()
