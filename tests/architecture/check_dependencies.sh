#!/usr/bin/env bash
# The dependency rules of docs/layout.md, checked on the sources: which module may include
# which third-party headers and which other modules, in either include form (<...> or "...").
# Prints every violation; exits 1 if any.
set -u
root=${1:?usage: check_dependencies.sh SOURCE_DIR}
cd "$root" || exit 2
status=0

# forbid WHAT PATTERN DIRS...: no file under DIRS may include a header matching PATTERN, as
# #include <PATTERN...> or #include "PATTERN...". With ALLOW=REGEX set for the call, includes of
# headers matching ALLOW are exempt.
forbid() {
  local what=$1 pattern=$2
  shift 2
  local hits
  hits=$(grep -rnE --include='*.h' --include='*.cc' "^#include [<\"]${pattern}" "$@" 2>/dev/null)
  if [ -n "${ALLOW:-}" ] && [ -n "$hits" ]; then
    hits=$(echo "$hits" | grep -vE "^[^:]+:[0-9]+:#include [<\"]${ALLOW}")
  fi
  if [ -n "$hits" ]; then
    echo "violation: $what"
    echo "$hits" | sed 's/^/  /'
    status=1
  fi
}

modules="core sim worker hardware idl operator_queue orchestrator analytics reports capacity security terminal cli bench"
others() { for m in $modules; do [ "$m" != "$1" ] && [ -d "$m" ] && echo "$m"; done; }

forbid "only sim/ calls MuJoCo" 'mujoco/' $(others sim)
forbid "only idl/ includes dds/dds.h" 'dds/' $(others idl)
forbid "only worker/planning/ sees OMPL" 'ompl/' $(others worker) $(ls -d worker/* 2>/dev/null | grep -v '^worker/planning$')
forbid "only analytics/ touches SQLite" 'sqlite3' $(others analytics)
forbid "core depends on Eigen (and Boost.Math) only" '(sim|worker|hardware|idl|operator_queue|orchestrator|analytics|cli)/' core
forbid "core depends on Eigen (and Boost.Math) only" '(spdlog|fmt|nlohmann|CLI|mujoco|ompl|dds|toml)' core
ALLOW='boost/math/' forbid "core uses no Boost but Boost.Math" 'boost' core
forbid "sim depends on core only" '(worker|hardware|idl|operator_queue|orchestrator|analytics|cli)/' sim
forbid "operator_queue and orchestrator never include worker" 'worker/' operator_queue orchestrator
forbid "operator_queue is pure logic below orchestrator" '(orchestrator|worker|hardware|sim)/' operator_queue
forbid "idl depends on core only" '(sim|worker|hardware|operator_queue|orchestrator|analytics|cli)/' idl
forbid "analytics depends on core only" '(sim|worker|hardware|idl|operator_queue|orchestrator|cli)/' analytics
forbid "worker/geometry depends on core only" '(sim|hardware|idl|operator_queue|orchestrator|analytics|reports|terminal|cli|mujoco|ompl|dds)/' worker/geometry
# worker's other parts (planning, grtc, guidance, node, ...).
worker_parts=$(find worker -mindepth 1 -maxdepth 1 -type d ! -name geometry -printf '%f\n' 2>/dev/null | sort | paste -sd '|')
[ -n "$worker_parts" ] && forbid "worker/geometry depends on core only" "worker/(${worker_parts})/" worker/geometry
forbid "worker does not include the modules above it" '(hardware|operator_queue|orchestrator|analytics|cli)/' worker
forbid "nothing includes the CLI" 'cli/' $(others cli)
forbid "only the CLI (and benchmarks) plug in the hardware" 'hardware/' core sim worker idl operator_queue orchestrator analytics reports terminal
forbid "only terminal/ speaks HTTP and WebSocket (Boost.Beast, Asio)" 'boost/(beast|asio)' $(others terminal)
forbid "terminal sits on the orchestrator's interfaces only" '(sim|worker|hardware|idl|analytics)/' terminal
forbid "the modules below the terminal never include it" 'terminal/' core sim worker hardware idl operator_queue orchestrator analytics reports
forbid "reports read the database only" '(sim|worker|hardware|idl|operator_queue|orchestrator|terminal)/' reports
forbid "the modules below the reports never include them" 'reports/' core sim worker hardware idl operator_queue orchestrator analytics terminal
forbid "only security/ makes certificates (OpenSSL); terminal/ speaks TLS through Beast" 'openssl/' $(others security | grep -v '^terminal$')
forbid "security depends on core only" '(sim|worker|hardware|idl|operator_queue|orchestrator|analytics|reports|terminal|cli)/' security
forbid "the modules below the CLI never include security" 'security/' core sim worker hardware idl operator_queue orchestrator analytics reports terminal
forbid "capacity drives the operator queue over recorded runs only" '(sim|worker|hardware|idl|orchestrator|reports|security|terminal|mujoco|ompl|dds)/' capacity
forbid "only the CLI uses capacity planning" 'capacity/' core sim worker hardware idl operator_queue orchestrator analytics reports security terminal
# No source file includes another .cc file.
if grep -rnE --include='*.h' --include='*.cc' '^#include [<"].*\.cc[>"]' $modules tests 2>/dev/null; then
  echo "violation: a .cc file is included"
  status=1
fi
[ $status -eq 0 ] && echo "dependency rules hold"
exit $status
