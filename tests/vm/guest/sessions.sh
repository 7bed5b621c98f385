# Sourced by socketcan.sh in the guest: whole `stance run --drivers can` sessions on vcan0
# against stance-devsim, the candump capture of them decoded with stance-candecode, and faults
# on the real bus. Expectations: scripts/vm/README.md and
# docs/can_protocol.md. Uses check / ok / not_ok / need / settle from socketcan.sh.

# The session script of every run: stand, two pulls, sit (23 s with the 5 s tail).
session_commands=/tmp/session.cmd
printf '1 stand\n8 pull FO 3\n13 pull RI 3\n18 sit\n' > "$session_commands"
session_seed=3
# Bus seconds per wall second for stance and stance-devsim (SocketCanOptions::time_scale,
# --can-time-scale / --time-scale). TCG runs the guest about 20x slower than the host, too
# slow for both processes in real time (measured before this existed: 327 control periods
# skipped in a 23 s session, samples stale past 100 ms). Both run on a bus clock slowed 4x, so
# every protocol and safety time keeps its shipped value on the bus's time line: the
# sessions run with the shipped config/safety.toml, the stimulator's 100 ms keep-alive and
# 1 kHz physics, and no period is skipped. The kernel's CAN stack, the frames and their
# order are what they are at full speed; only the clock the nodes read is slower.
time_scale="${STANCE_VM_TIME_SCALE:-0.25}"
# wall_s BUS_SECONDS: the wall seconds that many bus seconds take.
wall_s() { awk -v s="$1" -v k="$time_scale" 'BEGIN { printf "%.2f", s / k }'; }


# run_logged NAME COMMAND...: runs COMMAND with stdout+stderr in /tmp/NAME.out, which is
# printed (so a failure shows why); the status is COMMAND's.
run_logged() {
  name="$1"; shift
  "$@" > "/tmp/$name.out" 2>&1
  status=$?
  echo "--- $name (exit $status): $*"
  cat "/tmp/$name.out"
  return "$status"
}

# json_field FILE KEY: the value of "KEY" in a flat JSON object (pretty or one line).
json_field() {
  grep -o "\"$2\": *[^,}]*" "$1" | head -n1 | sed 's/^[^:]*: *//; s/"//g; s/ *$//'
}

# within A B ABS REL: |A - B| <= ABS or <= REL * |B|.
within() {
  awk -v a="$1" -v b="$2" -v abs="$3" -v rel="$4" \
    'BEGIN { d = a - b; if (d < 0) d = -d; m = b < 0 ? -b : b; exit !(d <= abs || d <= rel * m) }'
}

# Both summaries say the same thing: same upright/pull/state outcome, sway and peaks within
# noise (CAN adds sample latency, paced ticks and quantised PDO values).
same_outcome() {
  sim="$1" can="$2" result=0
  for key in stayed_upright pulls final_state; do
    a=$(json_field "$sim" "$key"); b=$(json_field "$can" "$key")
    if [ "$a" = "$b" ]; then ok "same $key over CAN and in-process ($a)"
    else not_ok "$key differs: in-process $a, CAN $b"; result=1; fi
  done
  # key, absolute tolerance, relative tolerance
  for spec in "cop_rms_mm 1.0 0.3" "peak_cop_mm 8 0.3" "peak_walker_n 15 0.3" "quiet_standing_s 0.5 0"; do
    set -- $spec
    a=$(json_field "$sim" "$1"); b=$(json_field "$can" "$1")
    if [ -n "$a" ] && [ -n "$b" ] && within "$b" "$a" "$2" "$3"; then
      ok "$1 over CAN $b within noise of in-process $a (±$2 or ±$3 relative)"
    else
      not_ok "$1 over CAN '$b' is not within ±$2 / ±$3 relative of in-process '$a'"; result=1
    fi
  done
  return "$result"
}

# start_session NAME [devsim options...]: candump -L vcan0 into /tmp/NAME.log and stance-devsim
# in the background (their pids in dump_pid / devsim_pid), then the stance run itself.
start_devices() {
  name="$1"; shift
  candump -L vcan0 > "/tmp/$name.log" &
  dump_pid=$!
  settle
  stance-devsim --can-if vcan0 --subject S1 --seed "$session_seed" --exit-when-idle 2 \
    --time-scale "$time_scale" --summary-json "/tmp/$name-devsim.json" --quiet "$@" \
    > "/tmp/$name-devsim.out" 2>&1 &
  devsim_pid=$!
  settle  # the devices must be up before the controller's bring-up
}
run_controller() {
  name="$1"
  run_logged "$name-stance" stance run --drivers can --can-if vcan0 --can-time-scale "$time_scale" --subject S1 \
    --seed "$session_seed" --no-telemetry --commands "$session_commands" \
    --summary-json "/tmp/$name.json" --quiet
}
stop_devices() {
  name="$1"
  # devsim leaves 2 s after the last SYNC, but never if the controller failed before its
  # first SYNC: then this watchdog ends it (status 143, a failed check).
  (sleep "$(wall_s 20)" && kill "$devsim_pid" 2>/dev/null) &
  watchdog_pid=$!
  wait "$devsim_pid"
  devsim_status=$?
  kill "$watchdog_pid" 2>/dev/null
  echo "--- $name devsim (exit $devsim_status)"; cat "/tmp/$name-devsim.out"
  kill "$dump_pid"; wait "$dump_pid"
  echo "--- $name: $(wc -l < "/tmp/$name.log") frames captured"
  return "$devsim_status"
}

# A clean session: same outcome as in-process, nothing rejected, the capture decodes as
# documented, bus load under 50 %.
section_can_session() {
  need stance stance-devsim stance-candecode candump || return
  check "reference session over the in-process simulated drivers" \
    run_logged sim-session stance run --drivers sim --subject S1 --seed "$session_seed" \
      --no-telemetry --commands "$session_commands" --summary-json /tmp/sim-session.json --quiet
  start_devices session
  check "stance run --drivers can --can-if vcan0 exits 0" run_controller session
  check "stance-devsim exits 0 when the controller has gone" stop_devices session
  check "devsim: the subject did not fall" grep -q '"stayed_upright": true' /tmp/session-devsim.json
  check "devsim: both pulls reached the subject" grep -q '"pulls": 2' /tmp/session-devsim.json
  check "stance rejected no CAN frame" sh -c '! grep -q "CAN: rejected" /tmp/session-stance.out'
  check "stance dropped no stimulator status set" \
    sh -c '! grep -q "status sets incomplete" /tmp/session-stance.out'
  check "devsim rejected no CAN frame" sh -c '! grep -q "devsim: rejected" /tmp/session-devsim.out'
  check "the candump capture decodes as documented (stance-candecode exit 0)" \
    run_logged decode stance-candecode --quiet --time-scale "$time_scale" /tmp/session.log
  load=$(sed -n 's/^worst-case load of this log: .* = \([0-9.]*\) % of 1 Mbit\/s$/\1/p' /tmp/decode.out)
  check "worst-case bus load '$load' % is under 50 %" within "${load:-100}" 0 49.999 0
  same_outcome /tmp/sim-session.json /tmp/session.json
}

# Faults on the real bus during a session. What is checked is that the CAN layer sees and
# reports each one (the supervisor's reaction is the safety room's, tested there).
section_can_faults() {
  need stance stance-devsim stance-candecode candump cansend || return
  # Garbage, an actuator fault, then bus-off and its restart, from devsim; error-passive
  # injected from the shell with cansend, as a foreign node would.
  # Times are devsim's, from its start; stance starts ~2 s later and needs up to ~7 s in the
  # guest to load its libraries, so every fault comes 10 s or more after the devices.
  start_devices faults --fault drive-fault@10:FO --fault garbage@13 --fault bus-off@16 \
    --fault restart@17
  (sleep "$(wall_s 11)" && cansend vcan0 20000004#0030000000000000) &
  injector_pid=$!
  check "faults session: stance run exits 0" run_controller faults
  wait "$injector_pid"
  check "faults session: stance-devsim exits 0" stop_devices faults
  check "garbage: stance logged rejected frames" grep -q "CAN: rejected" /tmp/faults-stance.out
  check "garbage: the capture does not pass the decoder as clean" \
    sh -c '! stance-candecode --quiet /tmp/faults.log > /tmp/faults-decode-strict.out'
  check "garbage: the capture decodes with the 6 garbage frames allowed" \
    run_logged faults-decode stance-candecode --quiet --time-scale "$time_scale" --max-bad 6 /tmp/faults.log
  for node in 221 222 223 224; do
    check "actuator fault: drive $node got quick stop (controlword 0x0002)" \
      grep -qE " vcan0 $node#0200" /tmp/faults.log
  done
  check "error-passive (cansend CAN_ERR_CRTL) reported by stance" \
    grep -q "error-passive" /tmp/faults-stance.out
  check "bus-off (CAN_ERR_BUSOFF) reported by stance" grep -q "bus-off" /tmp/faults-stance.out
  # The controller cannot send while bus-off (1 s), so the stimulator's keep-alive trips and
  # holds its baseline; once the bus is back stance takes it over at the held output
  # (docs/can_protocol.md, "Taking over after a hold") instead of letting it ramp down.
  check "after bus-off: stance took the stimulator over from its keep-alive hold" \
    grep -q "stimulator taken over from its keep-alive hold" /tmp/faults-stance.out
  check "faults session: devsim: the subject did not fall" \
    grep -q '"stayed_upright": true' /tmp/faults-devsim.json

  start_devices heartbeat --fault stim-heartbeat-stop@10
  check "heartbeat session: stance run exits 0" run_controller heartbeat
  check "heartbeat session: stance-devsim exits 0" stop_devices heartbeat
  check "stimulator heartbeat stop: stance reports heartbeat lost" \
    grep -q "heartbeat lost" /tmp/heartbeat-stance.out
  check "stimulator heartbeat stop: the capture has no 0x710 heartbeat after the fault" \
    sh -c '[ "$(grep -c " vcan0 710#" /tmp/heartbeat.log)" -lt "$(grep -c " vcan0 721#" /tmp/heartbeat.log)" ]'
}
