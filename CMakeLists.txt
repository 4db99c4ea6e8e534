cmake_minimum_required(VERSION 3.25)
project(bodynav VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

option(BODYNAV_BUILD_TESTS "Build the unit and scenario tests" ON)
option(BODYNAV_BUILD_BENCH "Build the benchmarks" ON)
option(BODYNAV_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
# Backends compiled into the HAL registry (see hal/CMakeLists.txt).
option(BODYNAV_BACKEND_NULL "null backend" ON)
option(BODYNAV_BACKEND_REPLAY "replay backend (recorded dataset folder)" ON)
option(BODYNAV_BACKEND_SIM "sim backend (rendered world)" ON)
option(BODYNAV_BACKEND_GPIOD "gpiod backend (belt and buttons on GPIO lines, libgpiod)" ON)
option(BODYNAV_BACKEND_V4L2 "v4l2 backend (Video4Linux cameras)" ON)
option(BODYNAV_BACKEND_ALSA "alsa backend (audio cues through libasound)" ON)
option(BODYNAV_BACKEND_LIBCAMERA "libcamera backend (CSI cameras)" ON)

add_compile_options(-Wall -Wextra -Wpedantic -Wno-missing-field-initializers)
if(BODYNAV_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs features2d)
find_package(yaml-cpp REQUIRED)
find_package(Threads REQUIRED)

# Where the executable finds the shipped worlds, boards and configs when run from the build tree.
set(BODYNAV_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")

add_subdirectory(src/common)
add_subdirectory(src/core)
add_subdirectory(src/sim)
add_subdirectory(hal)
add_subdirectory(src/app)

include(cmake/packaging.cmake)

if(BODYNAV_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
