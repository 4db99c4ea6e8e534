find_package(GTest REQUIRED)
include(GoogleTest)

# How tests start the bodynav executable: directly, or when cross-compiled through the emulator
# (qemu-user) by a small wrapper script, so the shell-script tests and the tests that spawn bodynav
# run the same way on an x86 host as on the board.
if(CMAKE_CROSSCOMPILING)
  if(NOT CMAKE_CROSSCOMPILING_EMULATOR)
    message(WARNING "cross-compiling without CMAKE_CROSSCOMPILING_EMULATOR: tests will not run here")
  endif()
  list(JOIN CMAKE_CROSSCOMPILING_EMULATOR "\" \"" _emu)
  file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/bodynav-emulated
       CONTENT "#!/bin/sh\nexec \"${_emu}\" \"$<TARGET_FILE:bodynav>\" \"$@\"\n"
       FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
  set(BODYNAV_TEST_BINARY ${CMAKE_CURRENT_BINARY_DIR}/bodynav-emulated)
else()
  set(BODYNAV_TEST_BINARY $<TARGET_FILE:bodynav>)
endif()

# One test binary per area, mirroring the tree.
function(bodynav_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE bodynav_app GTest::gtest GTest::gtest_main opencv_core opencv_imgproc opencv_imgcodecs)
  target_compile_definitions(${name} PRIVATE
    BODYNAV_SOURCE_DIR="${BODYNAV_SOURCE_DIR}" BODYNAV_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
    BODYNAV_BINARY="${BODYNAV_TEST_BINARY}")
  add_dependencies(${name} bodynav)
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60)
endfunction()

bodynav_test(common_tests common/config_reader_test.cpp)
bodynav_test(hal_tests hal/registry_test.cpp hal/replay_test.cpp hal/alsa_test.cpp)
if(BODYNAV_BACKEND_V4L2)
  # The v4l2 backend's frame conversion; MJPEG above all, which vivid (the hil camera) lacks.
  bodynav_test(v4l2_tests hal/v4l2_convert_test.cpp)
  target_include_directories(v4l2_tests PRIVATE ${PROJECT_SOURCE_DIR}/hal)
endif()
bodynav_test(sim_tests sim/world_test.cpp sim/renderer_test.cpp sim/walker_test.cpp sim/person_test.cpp)
bodynav_test(app_tests app/sim_walk_test.cpp app/tuning_test.cpp app/service_test.cpp
  app/batch_compare_test.cpp)
bodynav_test(core_algo_tests core/rig_training_test.cpp core/guidance_test.cpp core/shift_test.cpp
  core/loop_closure_test.cpp core/resection_test.cpp)
bodynav_test(map_tests core/map_file_test.cpp app/map_store_test.cpp)

# Command-line errors: one clear line and a non-zero exit.
function(bodynav_cli_error name regex)
  add_test(NAME cli.${name} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/app/expect_error.sh "${regex}" ${BODYNAV_TEST_BINARY} ${ARGN})
endfunction()
bodynav_cli_error(unknown_world "unknown world 'atlantis'" sim walk --world atlantis --seed 1 --out ${CMAKE_CURRENT_BINARY_DIR}/cli-out)
bodynav_cli_error(bad_seed "--seed: 'x1' is not an integer" sim walk --world home --seed x1 --out ${CMAKE_CURRENT_BINARY_DIR}/cli-out)
bodynav_cli_error(negative_seed "--seed: -4 is out of range" sim walk --world home --seed -4 --out ${CMAKE_CURRENT_BINARY_DIR}/cli-out)
bodynav_cli_error(unwritable_out "cannot create output folder" sim walk --world home --seed 1 --out /proc/bodynav-no/out)
bodynav_cli_error(compare_one_batch "sim compare needs two batch folders" sim compare ${CMAKE_CURRENT_BINARY_DIR})
bodynav_cli_error(compare_no_summary "cli-none/summary.json: no batch summary here" sim compare ${CMAKE_CURRENT_BINARY_DIR}/cli-none ${CMAKE_CURRENT_BINARY_DIR}/cli-none)
bodynav_cli_error(unknown_route "has no route 'nowhere'" sim walk --world home --route nowhere --seed 1 --out ${CMAKE_CURRENT_BINARY_DIR}/cli-out)
bodynav_cli_error(unknown_option "unknown option --speed" sim walk --world home --speed 3)
bodynav_cli_error(bad_at "--at: '1,2' is not X,Y,YAW_DEG" sim render --world home --at 1,2 --out ${CMAKE_CURRENT_BINARY_DIR}/cli-out)
bodynav_cli_error(bad_board "sim.yaml:[0-9]+: cameras.devices\\[0\\].hfov_deg: 500 is out of range" check --board ${CMAKE_CURRENT_SOURCE_DIR}/data/bad/sim.yaml)
bodynav_cli_error(compare_missing "bodynav: .*no-such\\.png: no such file" compare ${CMAKE_CURRENT_SOURCE_DIR}/no-such.png ${CMAKE_CURRENT_SOURCE_DIR}/no-such-b.png)
bodynav_cli_error(compare_not_image "CMakeLists\\.txt: cannot read the image" compare ${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt ${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt)
bodynav_cli_error(compare_one_image "compare needs two images" compare ${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt)
bodynav_cli_error(compare_bad_features "--features: 'surf' is not one of orb, sift" compare a.png b.png --features surf)
bodynav_cli_error(compare_missing_rig "no-rig\\.yaml" compare a.png b.png --rig ${CMAKE_CURRENT_SOURCE_DIR}/no-rig.yaml)
bodynav_cli_error(map_foreign "CMakeLists\\.txt: not a bodynav map \\(no BNMAP magic number at offset 0\\)" map info ${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt)
bodynav_cli_error(map_truncated "truncated\\.bnm: truncated: section 2 of 3 'RIGM' at offset 57" map info ${CMAKE_CURRENT_SOURCE_DIR}/data/bad/truncated.bnm)
bodynav_cli_error(map_missing "no-map\\.bnm: cannot read the map" map info ${CMAKE_CURRENT_SOURCE_DIR}/no-map.bnm)
bodynav_cli_error(map_plot_needs_out "map plot needs --out PNG" map plot ${CMAKE_CURRENT_SOURCE_DIR}/data/bad/truncated.bnm)

if(BODYNAV_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_executable(bench_render bench/bench_render.cpp)
  target_link_libraries(bench_render PRIVATE bodynav_sim benchmark::benchmark opencv_core opencv_imgproc)
  target_compile_definitions(bench_render PRIVATE BODYNAV_SOURCE_DIR="${BODYNAV_SOURCE_DIR}")
  add_executable(bench_features bench/bench_features.cpp)
  target_link_libraries(bench_features PRIVATE bodynav_core benchmark::benchmark opencv_core opencv_imgproc opencv_features2d)
  add_executable(bench_vocabulary bench/bench_vocabulary.cpp)
  target_link_libraries(bench_vocabulary PRIVATE bodynav_core benchmark::benchmark)
  add_executable(bench_memory bench/bench_memory.cpp)
  target_link_libraries(bench_memory PRIVATE bodynav_app benchmark::benchmark)
  target_compile_definitions(bench_memory PRIVATE BODYNAV_SOURCE_DIR="${BODYNAV_SOURCE_DIR}")
endif()

# End to end on the simulated board: rig training, a recorded walk and a guided homing walk in a
# short corridor world, checked through its report (label: scenario).
add_test(NAME scenario.corridor_homing
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/app/check_report.sh ${BODYNAV_TEST_BINARY}
          ${CMAKE_CURRENT_SOURCE_DIR}/data/worlds/corridor.yaml ${CMAKE_CURRENT_SOURCE_DIR}/data/sim-320.yaml
          ${CMAKE_CURRENT_BINARY_DIR}/scenario-corridor)
set_tests_properties(scenario.corridor_homing PROPERTIES LABELS scenario TIMEOUT 900)

# The open-loop reactive-heading probe in the same world (sim run --scenario heading).
add_test(NAME scenario.heading_probe
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/app/check_heading.sh ${BODYNAV_TEST_BINARY}
          ${CMAKE_CURRENT_SOURCE_DIR}/data/worlds/corridor.yaml ${CMAKE_CURRENT_SOURCE_DIR}/data/sim-320.yaml
          ${CMAKE_CURRENT_BINARY_DIR}/scenario-heading)
set_tests_properties(scenario.heading_probe PROPERTIES LABELS scenario TIMEOUT 600)

# The open-loop probe of the guide's "on the node's spot" test (sim run --scenario spot).
add_test(NAME scenario.spot_probe
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/app/check_spot.sh ${BODYNAV_TEST_BINARY}
          ${CMAKE_CURRENT_SOURCE_DIR}/data/worlds/corridor.yaml ${CMAKE_CURRENT_SOURCE_DIR}/data/sim-320.yaml
          ${CMAKE_CURRENT_BINARY_DIR}/scenario-spot)
set_tests_properties(scenario.spot_probe PROPERTIES LABELS scenario TIMEOUT 600)

# The open-loop probe of the filter's likelihood (sim run --scenario place).
add_test(NAME scenario.place_probe
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/app/check_place.sh ${BODYNAV_TEST_BINARY}
          ${CMAKE_CURRENT_SOURCE_DIR}/data/worlds/corridor.yaml ${CMAKE_CURRENT_SOURCE_DIR}/data/sim-320.yaml
          ${CMAKE_CURRENT_BINARY_DIR}/scenario-place)
set_tests_properties(scenario.place_probe PROPERTIES LABELS scenario TIMEOUT 600)

# Loop closure, the short way home across the closed loop, and kidnapped relocalization, in a
# corridor round one block (tests/data/worlds/ring.yaml, made by scripts/gen-campus-world.py ring).
add_test(NAME scenario.ring_loop_closure
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/app/check_loop.sh $<TARGET_FILE:bodynav>
          ${CMAKE_CURRENT_SOURCE_DIR}/data/worlds/ring.yaml ${CMAKE_CURRENT_SOURCE_DIR}/data/sim-320.yaml
          ${CMAKE_CURRENT_BINARY_DIR}/scenario-ring)
set_tests_properties(scenario.ring_loop_closure PROPERTIES LABELS scenario TIMEOUT 900)

# The device loop (`bodynav run`) on a scripted simulated board.
add_test(NAME scenario.run_loop
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/app/run_loop.sh ${BODYNAV_TEST_BINARY}
          ${CMAKE_CURRENT_SOURCE_DIR}/data/sim-run.yaml ${CMAKE_CURRENT_BINARY_DIR}/scenario-run)
set_tests_properties(scenario.run_loop PROPERTIES LABELS scenario TIMEOUT 600)

# SIGTERM while recording leaves a saved map that loads; a damaged map falls back to its backup.
add_test(NAME scenario.run_sigterm_map
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/app/run_sigterm.sh $<TARGET_FILE:bodynav>
          ${CMAKE_CURRENT_SOURCE_DIR}/data/sim-run.yaml ${CMAKE_CURRENT_BINARY_DIR}/scenario-sigterm)
set_tests_properties(scenario.run_sigterm_map PROPERTIES LABELS scenario TIMEOUT 600)

# The systemd unit: `systemd-analyze verify` without a single warning line, and the hardening
# exposure of `systemd-analyze security --offline=yes` at most 2.5; two broken units show that the
# checks catch warnings and missing hardening.
set(_unit_check ${CMAKE_CURRENT_SOURCE_DIR}/systemd/check_unit.sh)
add_test(NAME systemd.unit COMMAND ${_unit_check} ${PROJECT_SOURCE_DIR}/systemd/bodynav.service $<TARGET_FILE:bodynav> 2.5)
add_test(NAME systemd.unit_rejects_warnings COMMAND ${_unit_check} ${CMAKE_CURRENT_SOURCE_DIR}/data/bad/bodynav.service
         $<TARGET_FILE:bodynav> 2.5 "Unknown key 'WatchdogSeconds'")
add_test(NAME systemd.unit_rejects_unhardened COMMAND ${_unit_check} ${CMAKE_CURRENT_SOURCE_DIR}/data/bad/bodynav-unhardened.service
         $<TARGET_FILE:bodynav> 2.5 "exposure above 2.5")
set_tests_properties(systemd.unit systemd.unit_rejects_warnings systemd.unit_rejects_unhardened PROPERTIES
                     LABELS systemd SKIP_RETURN_CODE 77)

# `bodynav run` as the service: sd_notify readiness, watchdog pings that stop when the loop stalls,
# journal priorities; and the control socket (bad requests answered, valid ones served).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME service.watchdog
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/app/watchdog_test.py ${BODYNAV_TEST_BINARY}
          ${CMAKE_CURRENT_SOURCE_DIR}/data/sim-ctl.yaml ${CMAKE_CURRENT_SOURCE_DIR}/data/rig-ctl.yaml
          ${CMAKE_CURRENT_BINARY_DIR}/service-watchdog)
add_test(NAME service.control_socket
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/app/control_test.py ${BODYNAV_TEST_BINARY}
          ${CMAKE_CURRENT_SOURCE_DIR}/data/sim-ctl.yaml ${CMAKE_CURRENT_SOURCE_DIR}/data/rig-ctl.yaml
          ${CMAKE_CURRENT_BINARY_DIR}/service-control)
set_tests_properties(service.watchdog service.control_socket PROPERTIES LABELS service TIMEOUT 600)

# The Debian package of this build: built with CPack, listed, unpacked into a scratch root and
# checked (architecture, dependencies, unit, config, user and folders).
if(CMAKE_CROSSCOMPILING)
  set(_deb_arch ${BODYNAV_CROSS_ARCH})
else()
  execute_process(COMMAND dpkg --print-architecture OUTPUT_VARIABLE _deb_arch OUTPUT_STRIP_TRAILING_WHITESPACE)
endif()
add_test(NAME package.deb COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/packaging/check_deb.sh ${CMAKE_BINARY_DIR} ${_deb_arch})
set_tests_properties(package.deb PROPERTIES LABELS package SKIP_RETURN_CODE 77 TIMEOUT 300)
# Hardware backends against the kernel's test drivers (vivid, gpio-sim) in an emulated machine
# (label: hil). tests/hil/run-vm.sh builds its cache once (kernel and modules from Debian packages),
# boots the VM and runs bodynav_hil inside; each hil.<test> then reports that test's outcome.
if(BODYNAV_BACKEND_GPIOD AND BODYNAV_BACKEND_V4L2)
  add_executable(bodynav_hil hil/hil_main.cpp)
  target_link_libraries(bodynav_hil PRIVATE bodynav_hal bodynav_core)
  target_include_directories(bodynav_hil PRIVATE ${PROJECT_SOURCE_DIR}/hal ${PROJECT_SOURCE_DIR}/src)
  set(hil_work ${CMAKE_CURRENT_BINARY_DIR}/hil-vm)
  add_test(NAME hil.vm COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/hil/run-vm.sh ${hil_work}
           $<TARGET_FILE:bodynav_hil> $<TARGET_FILE:bodynav>)
  set_tests_properties(hil.vm PROPERTIES LABELS hil TIMEOUT 1500 FIXTURES_SETUP hil_vm
                       SKIP_RETURN_CODE 77)
  set(hil_tests v4l2-format v4l2-stream v4l2-rig v4l2-removal belt belt-watchdog belt-sigterm belt-stuck buttons run
      run-sigterm v4l2-by-path)
  if(BODYNAV_BACKEND_LIBCAMERA)
    list(APPEND hil_tests libcamera-vimc)
  endif()
  foreach(t ${hil_tests})
    add_test(NAME hil.${t} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/hil/result.sh ${hil_work} ${t})
    set_tests_properties(hil.${t} PROPERTIES LABELS hil FIXTURES_REQUIRED hil_vm SKIP_RETURN_CODE 77)
  endforeach()
  # On this machine (no vivid, no gpio-sim) the hardware tests skip rather than pass.
  add_test(NAME hil.outside_vm_skips COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/hil/expect_skip.sh
           $<TARGET_FILE:bodynav_hil>)
  set_tests_properties(hil.outside_vm_skips PROPERTIES LABELS hil)
endif()
