#!/usr/bin/env bash
# A fleet across three "hosts" on one machine (issue 14): Linux network namespaces joined by veth
# pairs on a bridge that lives in a namespace of its own, with private addresses that exist only
# there and no route out. Nothing is attached to the machine's own namespace, so DDS traffic never
# leaves the namespaces. Needs root.
#
#   scripts/netns-fleet.sh up      make the namespaces gf-orch, gf-w1, gf-w2 (and the bridge, gf-br)
#   scripts/netns-fleet.sh demo    up, run experiments/quick.toml with the orchestrator on gf-orch and
#                                  one worker on each of gf-w1 and gf-w2 over Cyclone DDS unicast,
#                                  every host dropping LOSS_PERCENT of the UDP it receives (nftables)
#                                  and its input delayed and reordered (tc netem where the kernel has
#                                  it, else gf-link-delay in user space); cut gf-w1's link in the
#                                  middle of a job and bring it back; kill the orchestrator's host
#                                  in the middle of the run and resume it (`run --resume`) while the
#                                  workers go on; print what the database recorded, check it (exit 1
#                                  if a check fails), and tear everything down
#   scripts/netns-fleet.sh down    delete the namespaces (and with them the links)
#
# Environment: GUIDEFLEET (default build/guidefleet), WORK (default a temporary directory: the DDS
# configurations, logs and the database), DEMO_TIMEOUT_S (default 600: the demo stops by itself),
# LOSS_PERCENT (default 5; 0 for none), NETEM (default "delay 50ms 10ms reorder 10%", tc netem on
# every host's link where the kernel has it - CONFIG_NET_SCH_NETEM; "" for no delay at all),
# LINK_DELAY (default build/tests/fleet/gf-link-delay: where the kernel has no netem, the same
# delay of DELAY_MS, default 50, +- JITTER_MS, default 10, on every host's input, in user space
# through an iptables NFQUEUE rule; packets whose delays cross are reordered), KILL_ORCHESTRATOR
# (default 1; 0 to leave the orchestrator's host alone).
# docs/deployment.md explains the same steps on real machines.
set -euo pipefail
cd "$(dirname "$0")/.."

GUIDEFLEET=${GUIDEFLEET:-build/guidefleet}
NET=10.213.77
HOSTS=(orch w1 w2)
declare -A ADDRESS=([orch]=$NET.1 [w1]=$NET.2 [w2]=$NET.3)
DEMO_TIMEOUT_S=${DEMO_TIMEOUT_S:-600}
LOSS_PERCENT=${LOSS_PERCENT:-5}
NETEM=${NETEM-delay 50ms 10ms reorder 10%}
LINK_DELAY=${LINK_DELAY:-build/tests/fleet/gf-link-delay}
DELAY_MS=${DELAY_MS:-50}
JITTER_MS=${JITTER_MS:-10}
KILL_ORCHESTRATOR=${KILL_ORCHESTRATOR:-1}

ns() { echo "gf-$1"; }

# Stops what still runs on the hosts while their links exist, then deletes the namespaces, the
# bridge's last. The order matters: a Cyclone DDS participant whose interface has vanished cannot
# wake its receive thread and never finishes shutting down (seen: a worker left hanging, and its
# namespace with it, when the bridge went first).
down() {
  local pids=() p
  for h in "${HOSTS[@]}"; do
    if ip netns list | grep -qw "$(ns "$h")"; then
      for p in $(ip netns pids "$(ns "$h")" 2>/dev/null); do pids+=("$p"); done
    fi
  done
  if ((${#pids[@]})); then
    kill "${pids[@]}" 2>/dev/null || true
    for _ in $(seq 50); do  # up to 10 s for a clean exit
      local alive=()
      for p in "${pids[@]}"; do kill -0 "$p" 2>/dev/null && alive+=("$p"); done
      ((${#alive[@]})) || break
      sleep 0.2
    done
    for p in "${pids[@]}"; do kill -0 "$p" 2>/dev/null && kill -9 "$p" 2>/dev/null; done
  fi
  for h in "${HOSTS[@]}" br; do
    if ip netns list | grep -qw "$(ns "$h")"; then ip netns delete "$(ns "$h")"; fi
  done
}

# Sends signal SIG to every process named COMM on the given hosts: signal_named SIG COMM HOST...
signal_named() {
  local sig=$1 comm=$2 h p
  shift 2
  for h in "$@"; do
    for p in $(ip netns pids "$(ns "$h")" 2>/dev/null); do
      if [ "$(cat "/proc/$p/comm" 2>/dev/null)" = "$comm" ]; then kill -s "$sig" "$p" 2>/dev/null || true; fi
    done
  done
}

up() {
  down
  ip netns add "$(ns br)"
  ip -n "$(ns br)" link add br0 type bridge
  ip -n "$(ns br)" link set br0 up
  for h in "${HOSTS[@]}"; do
    ip netns add "$(ns "$h")"
    ip -n "$(ns "$h")" link set lo up
    # Both ends are made inside the namespaces: nothing touches the machine's own.
    ip link add eth0 netns "$(ns "$h")" type veth peer name "$h" netns "$(ns br)"
    ip -n "$(ns br)" link set "$h" master br0
    ip -n "$(ns br)" link set "$h" up
    ip -n "$(ns "$h")" addr add "${ADDRESS[$h]}/24" dev eth0
    ip -n "$(ns "$h")" link set eth0 up
  done
  echo "up: $(for h in "${HOSTS[@]}"; do printf '%s=%s ' "$(ns "$h")" "${ADDRESS[$h]}"; done)(bridge in $(ns br); no route out)"
}

# The Cyclone DDS configuration of a host: its namespace's eth0 only, no multicast, the other hosts
# as unicast peers.
dds_config() {
  local file=$1
  {
    echo '<CycloneDDS xmlns="https://cdds.io/config"><Domain id="any">'
    echo '<General><Interfaces><NetworkInterface name="eth0"/></Interfaces>'
    echo '<AllowMulticast>false</AllowMulticast></General>'
    echo '<Discovery><ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>20</MaxAutoParticipantIndex><Peers>'
    for h in "${HOSTS[@]}"; do echo "<Peer address=\"${ADDRESS[$h]}\"/>"; done
    echo '</Peers></Discovery></Domain></CycloneDDS>'
  } >"$file"
}

sql() { sqlite3 -batch "$WORK/netns.db" "$1"; }

demo() {
  [ -x "$GUIDEFLEET" ] || { echo "$GUIDEFLEET: not built (run scripts/run-tests.sh or cmake --build build)" >&2; exit 2; }
  WORK=${WORK:-$(mktemp -d /tmp/gf-netns.XXXXXX)}
  mkdir -p "$WORK"
  trap 'down' EXIT
  up
  local netem_applied=yes
  for h in "${HOSTS[@]}"; do
    dds_config "$WORK/$h.xml"
    if [ "$LOSS_PERCENT" -gt 0 ]; then
      ip netns exec "$(ns "$h")" nft -f - <<EOF
table inet guidefleet_loss {
  chain input { type filter hook input priority 0; meta l4proto udp numgen random mod 100 < $LOSS_PERCENT drop; }
}
EOF
    fi
    # shellcheck disable=SC2086  # NETEM is a list of netem arguments
    if [ -n "$NETEM" ] && ! tc -n "$(ns "$h")" qdisc add dev eth0 root netem $NETEM 2>/dev/null; then
      netem_applied=no
    fi
  done
  [ "$LOSS_PERCENT" -eq 0 ] || echo "==> every host drops ${LOSS_PERCENT}% of the UDP it receives (nftables)"
  if [ -n "$NETEM" ]; then
    if [ $netem_applied = yes ]; then
      echo "==> every host's link: netem $NETEM"
    elif [ -x "$LINK_DELAY" ] && command -v iptables >/dev/null; then
      # The same delay in user space: each host's UDP input goes through NFQUEUE queue 0 to a
      # gf-link-delay of its own, which holds every packet DELAY_MS +- JITTER_MS (seeded per host).
      local seed=1
      for h in "${HOSTS[@]}"; do
        ip netns exec "$(ns "$h")" iptables -A INPUT -i eth0 -p udp -j NFQUEUE --queue-num 0 --queue-bypass
        ip netns exec "$(ns "$h")" timeout -k 5 "$DEMO_TIMEOUT_S" "$LINK_DELAY" --queue 0 \
          --delay-ms "$DELAY_MS" --jitter-ms "$JITTER_MS" --seed "$seed" >"$WORK/delay-$h.log" 2>&1 &
        seed=$((seed + 1))
      done
      echo "==> no netem in this kernel (CONFIG_NET_SCH_NETEM): every host's input delayed ${DELAY_MS} ms +- ${JITTER_MS} ms in user space (gf-link-delay), reordering packets whose delays cross"
    else
      echo "==> no netem in this kernel (CONFIG_NET_SCH_NETEM) and no $LINK_DELAY or iptables: links not delayed"
    fi
  fi
  echo "==> orchestrator on $(ns orch), workers r1 on $(ns w1) and r2 on $(ns w2); logs in $WORK"
  ip netns exec "$(ns orch)" timeout -k 10 "$DEMO_TIMEOUT_S" "$GUIDEFLEET" run experiments/quick.toml \
    --workers external --db "$WORK/netns.db" --dds-config "$WORK/orch.xml" --port 8095 \
    >"$WORK/orch.log" 2>&1 &
  local orch=$!
  for w in w1 w2; do
    local id=r${w#w}
    ip netns exec "$(ns "$w")" timeout -k 10 "$DEMO_TIMEOUT_S" "$GUIDEFLEET" worker --robot-id "$id" \
      --dds-config "$WORK/$w.xml" >"$WORK/$w.log" 2>&1 &
  done
  # Wait for a job on r1 to be running, then cut r1's host off for 6 s.
  local waited=0
  until grep -q "on r1" "$WORK/orch.log" 2>/dev/null || [ $waited -ge 120 ]; do sleep 1; waited=$((waited + 1)); done
  sleep 3
  local cut_at
  cut_at=$(date +%s%N)
  echo "==> cutting $(ns w1)'s link"
  ip -n "$(ns w1)" link set eth0 down
  sleep 6
  echo "==> bringing it back"
  ip -n "$(ns w1)" link set eth0 up
  local killed_at=""
  if [ "$KILL_ORCHESTRATOR" = 1 ]; then
    # Once a job is done, the orchestrator's host dies: its guidefleet is killed (SIGKILL: nothing
    # is flushed or closed) and its link goes down for 3 s. Then the run resumes on it, while the
    # workers on the other hosts went on.
    local done_jobs=0
    waited=0
    until [ "$done_jobs" -ge 1 ] || [ $waited -ge 200 ]; do
      sleep 1
      waited=$((waited + 1))
      done_jobs=$(sql "SELECT count(*) FROM jobs WHERE status = 'done'" 2>/dev/null || echo 0)
    done
    sleep 2
    echo "==> killing the orchestrator's host ($done_jobs job(s) done)"
    killed_at=$(date +%s%N)
    signal_named KILL guidefleet orch
    wait "$orch" 2>/dev/null || true
    ip -n "$(ns orch)" link set eth0 down
    sleep 3
    ip -n "$(ns orch)" link set eth0 up
    echo "==> resuming the run on $(ns orch)"
    ip netns exec "$(ns orch)" timeout -k 10 "$DEMO_TIMEOUT_S" "$GUIDEFLEET" run experiments/quick.toml \
      --workers external --resume --db "$WORK/netns.db" --dds-config "$WORK/orch.xml" --port 8095 \
      >"$WORK/orch-resumed.log" 2>&1 &
    orch=$!
  fi
  status=0
  wait "$orch" || status=$?
  local final_log="$WORK/orch.log"
  [ -z "$killed_at" ] || final_log="$WORK/orch-resumed.log"
  echo "==> the orchestrator ended with status $status; the end of its log:"
  tail -n 8 "$final_log"
  if ls "$WORK"/delay-*.log >/dev/null 2>&1; then
    signal_named TERM gf-link-delay "${HOSTS[@]}"
    sleep 1
    echo "==> the links' delays"
    for h in "${HOSTS[@]}"; do echo "$(ns "$h"): $(tail -n 1 "$WORK/delay-$h.log")"; done
  fi
  echo "==> what the database recorded"
  local jobs open lost rejoined integrity
  jobs=$(sql "SELECT count(*) FROM jobs WHERE status != 'done'")
  open=$(sql "SELECT count(*) FROM guidance_requests WHERE answered_ns IS NULL AND withdrawn_ns IS NULL")
  lost=$(sql "SELECT ifnull(printf('%.2f', (min(lost_ns) - $cut_at) / 1e9), '') FROM workers WHERE robot_id = 'r1' AND lost_ns >= $cut_at")
  rejoined=$(sql "SELECT count(*) FROM workers WHERE robot_id = 'r1' AND joined_ns > $cut_at")
  integrity=$(sql "PRAGMA integrity_check")
  echo "jobs by status:        $(sql "SELECT group_concat(status || ' ' || n, ', ') FROM (SELECT status, count(*) n FROM jobs GROUP BY status)")"
  echo "interruptions:         $(sql "SELECT count(*) || ' (' || ifnull(group_concat(robot_id || ': ' || reason, '; '), '') || ')' FROM job_interruptions")"
  echo "r1 lost after the cut: ${lost:-never} s"
  echo "r1 joined again:       $([ "$rejoined" -gt 0 ] && echo yes || echo no)"
  echo "requests:              $(sql "SELECT count(*) FROM guidance_requests") asked, $(sql "SELECT count(*) FROM guidance_requests WHERE answered_ns IS NOT NULL") answered, $(sql "SELECT count(*) FROM guidance_requests WHERE withdrawn_ns IS NOT NULL") withdrawn, $open open"
  echo "refused on the wire:   $(grep -h -o 'the wire: refused samples.*' "$WORK/orch.log" "$final_log" | sort -u | tr '\n' ' ' || echo none)"
  local results_off=0 resumed_left_open=0
  if [ -n "$killed_at" ]; then
    # Every done job has one result for its last attempt; the stopped orchestrator's requests were
    # closed when the run resumed.
    results_off=$(sql "SELECT count(*) FROM jobs j WHERE j.status = 'done' AND (SELECT count(*) FROM job_results r WHERE r.job_id = j.id AND r.attempt = j.attempts) != 1")
    resumed_left_open=$(sql "SELECT count(*) FROM workers WHERE lost_ns IS NULL AND joined_ns < $killed_at")
    echo "orchestrator killed:   after $(sql "SELECT count(*) FROM jobs WHERE status = 'done' AND id IN (SELECT job_id FROM job_results WHERE recorded_ns < $killed_at)") job(s); resumed: $(grep -o '[0-9]* of [0-9]* jobs already done' "$final_log" || echo '?')"
    echo "stopped with it:       $(sql "SELECT count(*) FROM job_interruptions WHERE reason = 'the orchestrator stopped'") job(s) interrupted, $(sql "SELECT count(*) FROM guidance_requests WHERE withdraw_reason = 'the orchestrator stopped'") request(s) withdrawn"
  fi
  echo "integrity:             $integrity"
  local failed=0
  check() { if [ "$1" = ok ]; then echo "check: $2"; else echo "CHECK FAILED: $2"; failed=1; fi; }
  check "$([ "$status" -eq 0 ] && echo ok)" "the orchestrator ended cleanly"
  check "$([ "$jobs" -eq 0 ] && echo ok)" "every job done"
  check "$([ -n "$lost" ] && awk "BEGIN { exit !($lost <= 2.0) }" && echo ok)" "r1 noticed lost within 2 s"
  check "$([ "$rejoined" -gt 0 ] && echo ok)" "r1 rejoined after its link came back"
  check "$([ "$open" -eq 0 ] && echo ok)" "every request answered or withdrawn"
  check "$([ "$integrity" = ok ] && echo ok)" "the database passes PRAGMA integrity_check"
  if [ -n "$killed_at" ]; then
    check "$([ "$results_off" -eq 0 ] && echo ok)" "every done job has one result for its last attempt"
    check "$([ "$resumed_left_open" -eq 0 ] && echo ok)" "the resumed run closed what the killed orchestrator left open"
    check "$(grep -q 'jobs already done' "$final_log" && echo ok)" "the run resumed where it stopped"
  fi
  return $failed
}

case "${1:-}" in
  up) up ;;
  down) down; echo "down" ;;
  demo) demo ;;
  *) echo "usage: $0 up|down|demo" >&2; exit 2 ;;
esac
