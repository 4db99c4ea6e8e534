# Pure algorithms: depends on OpenCV and Eigen only, never on hal/ or the OS.
add_library(bodynav_core STATIC features.cpp rig_training.cpp place_graph.cpp guidance.cpp shift.cpp vocabulary.cpp loop_closure.cpp resection.cpp
  map_file.cpp)
target_include_directories(bodynav_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(bodynav_core PUBLIC bodynav_common PRIVATE opencv_core opencv_imgproc opencv_features2d)
