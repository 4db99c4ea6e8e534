# Pure algorithms: depends on OpenCV and Eigen only, never on hal/ or the OS.
add_library(bodynav_core INTERFACE)
target_include_directories(bodynav_core INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/..)
