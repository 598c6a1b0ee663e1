#!/usr/bin/env bash
# A fleet across three network namespaces (scripts/netns-fleet.sh demo): the orchestrator on one
# "host", a worker on each of two others, 5% of UDP dropped and every packet delayed 50 +- 10 ms
# (reordered) on every host, one worker's link cut in the middle of a job and brought back, the
# orchestrator's host killed in the middle of the run and the run resumed. The demo checks what the database recorded and exits 1 if
# a check fails. Skipped (77) where namespaces cannot be made: not root, or no ip/nft.
# Usage: netns_fleet_test.sh GUIDEFLEET SOURCE_DIR
set -uo pipefail
guidefleet=$1
source_dir=$2
if [ "$(id -u)" -ne 0 ] || ! command -v ip >/dev/null || ! command -v nft >/dev/null; then
  echo "skipped: needs root, ip and nft"
  exit 77
fi
# What the demo needs, tried in a namespace of its own: a veth pair and an nftables table.
probe=gf-probe-$$
if ! ip netns add "$probe" 2>/dev/null; then
  echo "skipped: cannot make a network namespace here"
  exit 77
fi
usable=yes
ip -n "$probe" link add probe0 type veth peer name probe1 2>/dev/null || usable=no
ip netns exec "$probe" nft add table inet guidefleet_probe 2>/dev/null || usable=no
ip netns delete "$probe"
if [ $usable = no ]; then
  echo "skipped: this kernel cannot make veth pairs or nftables tables in a namespace"
  exit 77
fi
if ip netns list | grep -qE '^gf-(orch|w1|w2|br)\b'; then
  echo "skipped: the namespaces gf-orch, gf-w1, gf-w2, gf-br are in use (another demo is running)"
  exit 77
fi
work=$(mktemp -d /tmp/gf-netns-test.XXXXXX)
trap 'rm -rf "$work"' EXIT
GUIDEFLEET=$guidefleet WORK=$work DEMO_TIMEOUT_S=600 "$source_dir/scripts/netns-fleet.sh" demo
status=$?
# Nothing the demo started may outlive it: no process of it, no namespace.
if pgrep -f "$work/" >/dev/null; then
  echo "FAILED: processes of the demo still run: $(pgrep -af "$work/")"
  pkill -9 -f "$work/"
  status=1
fi
if ip netns list | grep -qE '^gf-(orch|w1|w2|br)\b'; then
  echo "FAILED: the demo's namespaces are still there"
  status=1
fi
exit $status
