# Shared part of the ARM toolchain files: set BODYNAV_CROSS_ARCH (Debian arch), BODYNAV_CROSS_TRIPLET
# (GNU triplet), BODYNAV_CROSS_QEMU (qemu-user program) and BODYNAV_CROSS_DEFAULT_CPU, then include.
#
# The sysroot is the Debian bookworm one that scripts/make-sysroot.sh builds (cached under
# $BODYNAV_CACHE or .cache/); BODYNAV_SYSROOT overrides its path. Test binaries run under qemu-user
# through CMAKE_CROSSCOMPILING_EMULATOR, so plain `ctest` works on an x86 host.
#
# Per-board CPU tuning: -DBODYNAV_CPU=cortex-a72 (Raspberry Pi 4), cortex-a76 (Pi 5), cortex-a53
# (Pi 3 / Zero 2 W), ... becomes -mcpu=; empty means the architecture's baseline.

set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_LIBRARY_ARCHITECTURE ${BODYNAV_CROSS_TRIPLET})

get_filename_component(_bodynav_root "${CMAKE_CURRENT_LIST_DIR}/.." ABSOLUTE)
if(NOT BODYNAV_SYSROOT)
  if(DEFINED ENV{BODYNAV_SYSROOT})
    set(BODYNAV_SYSROOT "$ENV{BODYNAV_SYSROOT}")
  elseif(DEFINED ENV{BODYNAV_CACHE})
    set(BODYNAV_SYSROOT "$ENV{BODYNAV_CACHE}/sysroot-${BODYNAV_CROSS_ARCH}")
  else()
    set(BODYNAV_SYSROOT "${_bodynav_root}/.cache/sysroot-${BODYNAV_CROSS_ARCH}")
  endif()
endif()
if(NOT EXISTS "${BODYNAV_SYSROOT}/.bodynav-sysroot")
  message(FATAL_ERROR "no ${BODYNAV_CROSS_ARCH} sysroot at ${BODYNAV_SYSROOT}: "
                      "run scripts/make-sysroot.sh ${BODYNAV_CROSS_ARCH} first")
endif()
# Try-compile projects get the same sysroot and CPU.
list(APPEND CMAKE_TRY_COMPILE_PLATFORM_VARIABLES BODYNAV_SYSROOT BODYNAV_CPU)

set(CMAKE_SYSROOT "${BODYNAV_SYSROOT}")
set(CMAKE_C_COMPILER ${BODYNAV_CROSS_TRIPLET}-gcc)
set(CMAKE_CXX_COMPILER ${BODYNAV_CROSS_TRIPLET}-g++)

set(BODYNAV_CPU "${BODYNAV_CROSS_DEFAULT_CPU}" CACHE STRING
    "Target CPU for -mcpu= (cortex-a72: Pi 4, cortex-a76: Pi 5); empty: architecture baseline")
if(BODYNAV_CPU)
  set(CMAKE_C_FLAGS_INIT "-mcpu=${BODYNAV_CPU}")
  set(CMAKE_CXX_FLAGS_INIT "-mcpu=${BODYNAV_CPU}")
endif()

set(CMAKE_FIND_ROOT_PATH "${BODYNAV_SYSROOT}")
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)

# pkg-config (libsystemd) looks only into the sysroot.
set(ENV{PKG_CONFIG_SYSROOT_DIR} "${BODYNAV_SYSROOT}")
set(ENV{PKG_CONFIG_LIBDIR}
    "${BODYNAV_SYSROOT}/usr/lib/${BODYNAV_CROSS_TRIPLET}/pkgconfig:${BODYNAV_SYSROOT}/usr/share/pkgconfig")
unset(ENV{PKG_CONFIG_PATH})

find_program(_bodynav_qemu ${BODYNAV_CROSS_QEMU})
if(_bodynav_qemu)
  # -L: the target's dynamic loader and libraries come from the sysroot.
  set(CMAKE_CROSSCOMPILING_EMULATOR "${_bodynav_qemu};-L;${BODYNAV_SYSROOT}")
else()
  message(WARNING "${BODYNAV_CROSS_QEMU} not found (qemu-user-static): tests cannot run here")
endif()

