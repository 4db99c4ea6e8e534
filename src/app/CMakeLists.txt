add_library(bodynav_app STATIC args.cpp tuning_file.cpp cmd_sim.cpp rig_file.cpp cmd_train.cpp cmd_simrun.cpp navigator.cpp cmd_run.cpp cmd_compare.cpp map_store.cpp cmd_map.cpp
  service.cpp control.cpp cmd_ctl.cpp batch_compare.cpp)
target_include_directories(bodynav_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_definitions(bodynav_app PRIVATE BODYNAV_SOURCE_DIR="${BODYNAV_SOURCE_DIR}")
target_link_libraries(bodynav_app PUBLIC Threads::Threads bodynav_core bodynav_hal bodynav_sim bodynav_common
  PRIVATE opencv_core opencv_imgcodecs)

add_executable(bodynav main.cpp)
target_link_libraries(bodynav PRIVATE bodynav_app)

# sd_notify() from libsystemd where it is installed; else service.cpp's built-in sender (the same
# datagram protocol), so the service works on a system built without libsystemd-dev.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(LIBSYSTEMD IMPORTED_TARGET libsystemd)
endif()
if(LIBSYSTEMD_FOUND)
  target_compile_definitions(bodynav_app PRIVATE BODYNAV_HAVE_LIBSYSTEMD)
  target_link_libraries(bodynav_app PRIVATE PkgConfig::LIBSYSTEMD)
  message(STATUS "sd_notify: libsystemd ${LIBSYSTEMD_VERSION}")
else()
  message(STATUS "sd_notify: libsystemd not found, using the built-in notify sender")
endif()
