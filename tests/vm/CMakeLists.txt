# SocketCAN on a real Linux CAN stack, in a QEMU guest (scripts/vm/). The host kernel has no
# AF_CAN, so nothing here runs on the host: the binaries are copied into the guest with their
# shared-library closure and run there by tests/vm/guest/socketcan.sh.

# Raw-socket smoke test: guest only, so it is built but not registered with gtest discovery.
add_executable(vcan_smoke vcan_smoke.cpp)
target_link_libraries(vcan_smoke PRIVATE GTest::gtest GTest::gtest_main stance_warnings)

set(vm_sections smoke canutils)
set(vm_binaries $<TARGET_FILE:vcan_smoke>)
# The CAN engineer's binaries (tests/ is added after every room, so their targets exist here).
# A section is listed only when its targets exist; once listed, a missing binary fails.
if(TARGET test_can_scenarios_vcan)
  list(APPEND vm_sections can_scenarios)
  list(APPEND vm_binaries $<TARGET_FILE:test_can_scenarios_vcan>)
endif()
# Whole `stance run --drivers can` sessions against stance-devsim in the guest (about 5.5 of
# the test's ~6 minutes: under TCG they run on a bus clock slowed 4x, guest/sessions.sh).
option(STANCE_VM_SESSIONS "Run whole CAN sessions in the QEMU guest" ON)
if(STANCE_VM_SESSIONS AND TARGET stance AND TARGET stance-devsim AND TARGET stance-candecode)
  list(APPEND vm_sections can_session can_faults)
  list(APPEND vm_binaries $<TARGET_FILE:stance> $<TARGET_FILE:stance-devsim>
                          $<TARGET_FILE:stance-candecode>)
endif()

set(vm_bin_args)
foreach(binary IN LISTS vm_binaries)
  list(APPEND vm_bin_args --bin ${binary})
endforeach()
list(JOIN vm_sections " " vm_sections_text)

add_test(NAME vm_socketcan
  COMMAND ${PROJECT_SOURCE_DIR}/scripts/vm/run-can-tests
    --work-dir ${PROJECT_BINARY_DIR}/vm
    --guest-script ${CMAKE_CURRENT_SOURCE_DIR}/guest/socketcan.sh
    --guest-file ${CMAKE_CURRENT_SOURCE_DIR}/guest/sessions.sh
    --config-dir ${PROJECT_SOURCE_DIR}/config
    --env "STANCE_VM_SECTIONS=${vm_sections_text}"
    --timeout 840
    ${vm_bin_args})
# 77 = QEMU cannot run here (reason printed); CI refuses that skip (scripts/test).
set_tests_properties(vm_socketcan PROPERTIES
  LABELS vm SKIP_RETURN_CODE 77 TIMEOUT 900 RUN_SERIAL TRUE)
if(STANCE_VM_SESSIONS)
  # Two vCPUs: stance and stance-devsim each get one (under one, devsim starves).
  set_tests_properties(vm_socketcan PROPERTIES ENVIRONMENT "STANCE_VM_SMP=2")
endif()
