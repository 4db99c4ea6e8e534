# arm64 (aarch64) boards: Raspberry Pi 3/4/5, Zero 2 W, Rock, Jetson... Debian bookworm sysroot.
#   scripts/make-sysroot.sh arm64 && cmake --preset arm64   (add -DBODYNAV_CPU=cortex-a76 for a Pi 5)
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(BODYNAV_CROSS_ARCH arm64)
set(BODYNAV_CROSS_TRIPLET aarch64-linux-gnu)
set(BODYNAV_CROSS_QEMU qemu-aarch64-static)
set(BODYNAV_CROSS_DEFAULT_CPU "")
include(${CMAKE_CURRENT_LIST_DIR}/bodynav-cross.cmake)
