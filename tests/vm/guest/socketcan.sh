#!/bin/sh
# The SocketCAN test run inside the QEMU guest (busybox sh), as /stance/test.sh. The guest's
# /init (scripts/vm/guest-init) has loaded the CAN modules and created vcan0 (FD, mtu 72)
# and vcan1 (classic). STANCE_VM_SECTIONS (set by tests/vm/CMakeLists.txt from the targets
# that exist) says which sections run; a section whose binary is missing fails, it is never
# skipped. Exit status: the number of failed checks (0 = pass).
failures=0
ok() { echo "ok: $*"; }
not_ok() { echo "NOT OK: $*"; failures=$((failures + 1)); }
# check DESCRIPTION COMMAND...: one named check.
check() {
  what="$1"; shift
  if "$@"; then ok "$what"; else not_ok "$what"; fi
}
need() {
  for binary in "$@"; do
    command -v "$binary" >/dev/null || { not_ok "binary $binary is not in the guest"; return 1; }
  done
}
# Background candump needs a moment to bind before the first frame is sent; TCG is slow.
settle() { sleep 1; }

# The raw-socket smoke test (tests/vm/vcan_smoke.cpp): frames, filters, error frames, FD.
section_smoke() {
  need vcan_smoke || return
  check "vcan_smoke (raw AF_CAN socket behaviour)" vcan_smoke
}

# can-utils on the real stack: cansend frames, candump -L captures them in the log format the
# decoder reads, and error frames (CAN_ERR_FLAG ids) are injectable with cansend but reach
# only a candump that set an error mask (",#FFFFFFFF").
section_canutils() {
  need candump cansend || return
  timeout 20 candump -L -n 4 vcan0 > /tmp/data.log &
  data_pid=$!
  timeout 20 candump -L -n 2 'vcan0,0~0,#FFFFFFFF' > /tmp/errors.log &
  errors_pid=$!
  settle
  check "cansend classic frame" cansend vcan0 123#DEADBEEF
  check "cansend extended frame" cansend vcan0 12345678#11
  check "cansend FD frame with bit rate switch" cansend vcan0 18A##11122334455667788
  check "cansend injects bus-off (CAN_ERR_FLAG|CAN_ERR_BUSOFF)" cansend vcan0 20000040#0000000000000000
  check "cansend injects error-passive (CAN_ERR_CRTL, data[1] RX|TX passive)" \
    cansend vcan0 20000004#0030000000000000
  check "cansend remote frame" cansend vcan0 705#R
  check "data candump finished after 4 frames" wait "$data_pid"
  check "error candump finished after 2 frames" wait "$errors_pid"
  echo "--- candump -L vcan0"; cat /tmp/data.log
  echo "--- candump -L vcan0,0~0,#FFFFFFFF"; cat /tmp/errors.log
  check "log line format (timestamp) interface id#data" \
    grep -qE '^\([0-9]+\.[0-9]{6}\) vcan0 123#DEADBEEF$' /tmp/data.log
  check "extended id logged with 8 digits" grep -qE ' vcan0 12345678#11$' /tmp/data.log
  # Flags nibble after "##": BRS (1); the 6.1 kernel also marks FD frames CANFD_FDF (4).
  check "FD frame logged with ## and a flags nibble with BRS" \
    grep -qE ' vcan0 18A##[15]1122334455667788$' /tmp/data.log
  check "remote frame logged" grep -qE ' vcan0 705#R$' /tmp/data.log
  check "no error frame without an error mask" sh -c '! grep -q " vcan0 200000" /tmp/data.log'
  check "bus-off error frame captured" grep -qE ' vcan0 20000040#0000000000000000$' /tmp/errors.log
  check "error-passive error frame captured" grep -qE ' vcan0 20000004#0030000000000000$' /tmp/errors.log
  check "no data frame through the 0~0 filter" sh -c '! grep -q " vcan0 123#" /tmp/errors.log'
}

# The CAN drivers against the device simulators over vcan0 (tests/drivers/bench_vcan.cpp):
# stimulation, sensors, the trapezoid pull, heartbeat loss, keep-alive ramp-down, actuator
# fault, garbage, error-passive and bus-off, e-stop. STANCE_REQUIRE_VCAN turns its "no CAN
# here" skip into a failure.
section_can_scenarios() {
  need test_can_scenarios_vcan || return
  check "CAN scenarios on vcan0 (test_can_scenarios_vcan)" \
    env STANCE_REQUIRE_VCAN=1 STANCE_CAN_IF=vcan0 test_can_scenarios_vcan
}

# Whole sessions and faults on the real bus: tests/vm/guest/sessions.sh.
. /stance/sessions.sh

export GTEST_COLOR=no
for section in ${STANCE_VM_SECTIONS:-}; do
  echo "=== section $section"
  case "$section" in
    smoke) section_smoke ;;
    canutils) section_canutils ;;
    can_scenarios) section_can_scenarios ;;
    can_session) section_can_session ;;
    can_faults) section_can_faults ;;
    *) not_ok "unknown section '$section'" ;;
  esac
done
[ -n "${STANCE_VM_SECTIONS:-}" ] || not_ok "STANCE_VM_SECTIONS is empty: nothing to test"
echo "=== $failures failed check(s)"
exit "$failures"
