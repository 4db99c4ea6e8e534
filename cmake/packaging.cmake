# Installation layout and the Debian package (CPack DEB): `cmake --build B --target package` (or
# `cd B && cpack -G DEB`) makes bodynav_VERSION_ARCH.deb for the build's target (amd64 natively,
# arm64/armhf with the cross presets).
#   /usr/bin/bodynav                                the executable
#   /usr/share/bodynav/{board,config,worlds}/       shipped boards, tunings, simulated worlds
#   /etc/bodynav/board.yaml                         the service's board (a conffile; edit it)
#   /usr/lib/systemd/system/bodynav.service         the unit
#   /usr/lib/sysusers.d/bodynav.conf, /usr/lib/tmpfiles.d/bodynav.conf, /usr/lib/udev/rules.d/
include(GNUInstallDirs)

install(TARGETS bodynav RUNTIME DESTINATION bin)
install(DIRECTORY board/ DESTINATION share/bodynav/board FILES_MATCHING PATTERN "*.yaml")
install(DIRECTORY config/ DESTINATION share/bodynav/config FILES_MATCHING PATTERN "*.yaml")
install(DIRECTORY src/sim/worlds/ DESTINATION share/bodynav/worlds FILES_MATCHING PATTERN "*.yaml")
install(FILES README.md DESTINATION share/doc/bodynav)
install(FILES systemd/bodynav.service DESTINATION lib/systemd/system)
install(FILES systemd/bodynav.sysusers DESTINATION lib/sysusers.d RENAME bodynav.conf)
install(FILES systemd/bodynav.tmpfiles DESTINATION lib/tmpfiles.d RENAME bodynav.conf)
install(FILES systemd/60-bodynav.rules DESTINATION lib/udev/rules.d)
# An absolute destination: /etc whatever the prefix (the package's prefix is /usr).
install(FILES systemd/board.yaml DESTINATION /etc/bodynav)

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME bodynav)
set(CPACK_PACKAGE_VENDOR "bodynav")
set(CPACK_PACKAGE_CONTACT "bodynav maintainers <bodynav@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "wearable guidance unit for blind users")
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
    "Cameras around the body learn a route as a graph of places; a belt of vibration motors\n"
    " then guides the wearer back along it. Ships the device service (systemd unit with a\n"
    " watchdog and a local control socket), the tools and the simulated worlds.")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION misc)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
if(BODYNAV_CROSS_ARCH)
  set(CPACK_DEBIAN_PACKAGE_ARCHITECTURE ${BODYNAV_CROSS_ARCH})
endif()
# Dependencies: dpkg-shlibdeps on a native build. A cross build has no dpkg database for the
# target (the sysroot is extracted, not installed), so there the list below is used; it names the
# same Debian 12 runtime packages for every architecture, and tests/packaging/check_deb.sh checks
# it against the executable's NEEDED libraries.
set(_deb_depends
    "libc6 (>= 2.34), libstdc++6 (>= 12), libgcc-s1 (>= 3.0), libopencv-core406, libopencv-imgproc406, libopencv-imgcodecs406, libopencv-features2d406, libyaml-cpp0.7, libsystemd0")
# The hardware backends' libraries, as far as they are built in.
if(BODYNAV_BACKEND_GPIOD)
  string(APPEND _deb_depends ", libgpiod2")
endif()
if(BODYNAV_BACKEND_ALSA)
  string(APPEND _deb_depends ", libasound2")
endif()
if(BODYNAV_BACKEND_LIBCAMERA)
  string(APPEND _deb_depends ", libcamera0.0.3")
endif()
set(BODYNAV_DEB_DEPENDS "" CACHE STRING
    "Depends: of the .deb when dpkg-shlibdeps cannot run (cross builds); empty: the list above")
if(BODYNAV_DEB_DEPENDS STREQUAL "")
  set(BODYNAV_DEB_DEPENDS "${_deb_depends}")
endif()
if(CMAKE_CROSSCOMPILING)
  set(CPACK_DEBIAN_PACKAGE_DEPENDS "${BODYNAV_DEB_DEPENDS}")
else()
  set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
endif()
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "systemd")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "opencv-doc")
set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA
    ${CMAKE_CURRENT_SOURCE_DIR}/packaging/conffiles ${CMAKE_CURRENT_SOURCE_DIR}/packaging/postinst
    ${CMAKE_CURRENT_SOURCE_DIR}/packaging/prerm ${CMAKE_CURRENT_SOURCE_DIR}/packaging/postrm)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
# The packaged executable without its debug information (the build tree keeps it).
set(CPACK_STRIP_FILES ON)
include(CPack)
