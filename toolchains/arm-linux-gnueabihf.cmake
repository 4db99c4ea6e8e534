# 32-bit ARM hard-float (armhf, ARMv7 + VFPv3-D16 as Debian builds it): Pi 2, older boards and
# 32-bit OS images. Debian bookworm sysroot.
#   scripts/make-sysroot.sh armhf && cmake --preset armhf   (-DBODYNAV_CPU=cortex-a7 for a Pi 2)
set(CMAKE_SYSTEM_PROCESSOR armv7l)
set(BODYNAV_CROSS_ARCH armhf)
set(BODYNAV_CROSS_TRIPLET arm-linux-gnueabihf)
set(BODYNAV_CROSS_QEMU qemu-arm-static)
set(BODYNAV_CROSS_DEFAULT_CPU "")
include(${CMAKE_CURRENT_LIST_DIR}/bodynav-cross.cmake)
