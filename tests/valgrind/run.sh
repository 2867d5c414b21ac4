#!/usr/bin/env bash
# Leak check of every shipped FMU under valgrind memcheck: COUNT (default 1000) cycles of
# instantiate / initialize / 3 steps / get+serialize+deserialize+set+free state (also as a
# state from elsewhere, which the plants rebuild) / terminate / free, through the driver test
# `cycle_driver` of tests/tests/leak_valgrind.rs.
# Fails on any definite leak or memory error.
#
#   tests/valgrind/run.sh [COUNT] [FMU_ID...]     (default: every FMU in target/fmu)
#
# Needs valgrind and the FMUs (`cargo xtask fmus`). Logs: $LOG_DIR (default target/valgrind).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
count="${1:-1000}"
shift || true
fmu_dir="${GOS_FMU_DIR:-$root/target/fmu}"
log_dir="${LOG_DIR:-${CARGO_TARGET_DIR:-$root/target}/valgrind}"
mkdir -p "$log_dir"
command -v valgrind >/dev/null || { echo "valgrind not installed" >&2; exit 2; }

if [ "$#" -gt 0 ]; then
  ids=("$@")
else
  ids=()
  for f in "$fmu_dir"/*.fmu; do ids+=("$(basename "$f" .fmu)"); done
fi

# The driver: the leak_valgrind test binary of the system_tests crate.
bin="$(cd "$root" && cargo test -p system_tests --test leak_valgrind --no-run --message-format=json 2>/dev/null \
  | python3 -c 'import json,sys
for l in sys.stdin:
    try: m=json.loads(l)
    except Exception: continue
    if m.get("reason")=="compiler-artifact" and m.get("executable") and m["target"]["name"]=="leak_valgrind": print(m["executable"])' | tail -n1)"
[ -x "$bin" ] || { echo "could not build the driver" >&2; exit 2; }

fail=0
for id in "${ids[@]}"; do
  log="$log_dir/$id.log"
  start=$(date +%s)
  if GOS_CYCLE_FMU="$id" GOS_CYCLE_COUNT="$count" valgrind --tool=memcheck --leak-check=full \
      --errors-for-leak-kinds=definite --error-exitcode=99 \
      "$bin" --exact cycle_driver --ignored --test-threads=1 --nocapture >"$log" 2>&1 \
      && grep -q "$id: $count cycles" "$log"; then
    status=ok
  else
    status=FAIL; fail=1
  fi
  lost=$(grep -E 'definitely lost:' "$log" | tail -n1 | sed 's/.*definitely lost: *//')
  errs=$(grep -E 'ERROR SUMMARY' "$log" | tail -n1 | sed 's/.*ERROR SUMMARY: *//')
  echo "$id: $status, $count cycles in $(( $(date +%s) - start )) s; definitely lost: ${lost:-0 bytes}; errors: ${errs:-?} (log $log)"
done
exit $fail
