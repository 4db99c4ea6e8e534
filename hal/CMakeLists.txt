# HAL: interfaces (include/bodynav/hal), the registry, and one folder per backend.
add_library(bodynav_hal STATIC core/registry.cpp core/clock.cpp core/sections.cpp)
target_include_directories(bodynav_hal PUBLIC include ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bodynav_hal PUBLIC bodynav_common)

if(BODYNAV_BACKEND_NULL)
  add_library(bodynav_hal_null STATIC null/null_backends.cpp)
  target_link_libraries(bodynav_hal_null PRIVATE bodynav_hal)
  target_compile_definitions(bodynav_hal PRIVATE BODYNAV_HAVE_NULL)
  target_link_libraries(bodynav_hal PUBLIC bodynav_hal_null)
endif()
if(BODYNAV_BACKEND_REPLAY)
  add_library(bodynav_hal_replay STATIC replay/replay.cpp)
  target_link_libraries(bodynav_hal_replay PUBLIC bodynav_hal PRIVATE opencv_core opencv_imgproc opencv_imgcodecs)
  target_compile_definitions(bodynav_hal PRIVATE BODYNAV_HAVE_REPLAY)
  target_link_libraries(bodynav_hal PUBLIC bodynav_hal_replay)
endif()
if(BODYNAV_BACKEND_SIM)
  add_library(bodynav_hal_sim STATIC sim/sim_backends.cpp)
  target_link_libraries(bodynav_hal_sim PUBLIC bodynav_hal bodynav_sim)
  target_compile_definitions(bodynav_hal PRIVATE BODYNAV_HAVE_SIM)
  target_link_libraries(bodynav_hal PUBLIC bodynav_hal_sim)
endif()

# The backends and bodynav_hal call each other (registry <-> backends <-> shared section readers):
# a cycle of static libraries, which the linker resolves only if the cycle is repeated often enough
# on the command line. Twice (CMake's default) left readCameraMounts unresolved on armhf.
set_property(TARGET bodynav_hal PROPERTY LINK_INTERFACE_MULTIPLICITY 3)
