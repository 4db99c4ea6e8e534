add_library(bodynav_sim STATIC
  world.cpp texture.cpp renderer.cpp sensor.cpp rig.cpp walker.cpp plan.cpp session.cpp person.cpp)
target_include_directories(bodynav_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_definitions(bodynav_sim PRIVATE BODYNAV_SOURCE_DIR="${BODYNAV_SOURCE_DIR}")
target_link_libraries(bodynav_sim PUBLIC bodynav_common PRIVATE opencv_core opencv_imgproc opencv_imgcodecs)
# The renderer's per-pixel loop is the simulation's hot path: always optimise it.
set_source_files_properties(renderer.cpp PROPERTIES COMPILE_OPTIONS "-O2")
