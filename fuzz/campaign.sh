#!/usr/bin/env bash
# A fuzzing campaign: runs each target (default: all) for --time seconds with --jobs
# workers (libFuzzer fork mode, so that a finding does not end the run), one target after
# the other; merges the inputs that add coverage into fuzz/corpus/<target>; minimises every
# crash, timeout or out-of-memory input into fuzz/regressions/<target>/; prints per target
# the CPU seconds it got, the executions per second, the final coverage (cov: edges, ft:
# features) and the findings.
#
#   fuzz/campaign.sh [--time SECONDS] [--jobs N] [TARGET...]
#
# Needs build/fuzz (built here with scripts/build.sh fuzz when missing). Scratch files and
# logs go to build/fuzz/campaign/<target>/.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
build="$top/build/fuzz"
time_budget=600
jobs=1
targets=()
while [ $# -gt 0 ]; do
  case "$1" in
    --time) time_budget=$2; shift 2 ;;
    --jobs) jobs=$2; shift 2 ;;
    -h|--help) sed -n 2,11p "$0"; exit 0 ;;
    -*) echo "unknown option $1" >&2; exit 2 ;;
    *) targets+=("$1"); shift ;;
  esac
done
all=(gmsh_space gmsh_spacetime vtk_legacy vtu native_space native_spacetime slope off obj
     number orientation causal_face acute pitcher certifier causality_formulations coverage)
[ ${#targets[@]} -gt 0 ] || targets=("${all[@]}")

# The dictionary of each text target (the same map as in fuzz/CMakeLists.txt).
dict_of() {
  case "$1" in
    gmsh_space|gmsh_spacetime) echo gmsh ;;
    vtk_legacy) echo vtk ;;
    vtu) echo vtu ;;
    native_space|native_spacetime) echo native ;;
    off) echo off ;;
    obj) echo obj ;;
    slope|number) echo number ;;
  esac
}

for t in "${targets[@]}"; do
  if [ ! -x "$build/fuzz/fuzz_$t" ]; then
    JOBS=${JOBS:-1} "$top/scripts/build.sh" fuzz
    break
  fi
done

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
summary=()
for t in "${targets[@]}"; do
  fuzzer="$build/fuzz/fuzz_$t"
  work="$build/campaign/$t"
  corpus="$top/fuzz/corpus/$t"
  regressions="$top/fuzz/regressions/$t"
  rm -rf "$work" && mkdir -p "$work/new" "$work/artifacts" "$corpus" "$regressions"
  flags=(-timeout=10 -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$work/artifacts/")
  dict=$(dict_of "$t")
  [ -z "$dict" ] || flags+=(-dict="$top/fuzz/dict/$dict.dict")
  echo "== $t: ${time_budget}s, $jobs job(s)"
  # New units land in the first corpus directory ($work/new); the source corpus is read only.
  # CPU seconds (user + system, the fork-mode workers included) go to $work/cpu: on a
  # shared machine the wall-clock budget is not the CPU time the target got.
  /usr/bin/time -f '%U %S' -o "$work/cpu" \
    "$fuzzer" "$work/new" "$corpus" "${flags[@]}" -fork="$jobs" -ignore_crashes=1 \
    -ignore_timeouts=1 -ignore_ooms=1 -max_total_time="$time_budget" >"$work/log" 2>&1 || true
  cpu=$(awk 'END { printf "%d", $1 + $2 }' "$work/cpu" 2>/dev/null || echo "?")
  "$fuzzer" -merge=1 "$corpus" "$work/new" >"$work/merge.log" 2>&1 || true

  # One regression per distinct failure (the first report line of a replay): a bug found
  # forty times is minimised and stored once.
  findings=0
  seen=""
  for artifact in "$work"/artifacts/*; do
    [ -f "$artifact" ] || continue
    findings=$((findings + 1))
    name=$(basename "$artifact")
    why=$("$fuzzer" -timeout=10 "$artifact" 2>&1 | grep -a -m1 -E \
      'FUZZ FINDING|SUMMARY:|terminate called|runtime error|ERROR: libFuzzer' | cut -c1-160 || true)
    case "$seen" in *"[$why]"*) continue ;; esac
    seen="$seen[$why]"
    # Minimise with the same flags; keep the original when it does not reproduce.
    if ! "$fuzzer" -minimize_crash=1 -max_total_time=30 -timeout=10 \
      -exact_artifact_path="$regressions/$name" "$artifact" >"$work/minimize-$name.log" 2>&1 ||
      [ ! -s "$regressions/$name" ]; then
      cp "$artifact" "$regressions/$name"
    fi
    echo "   finding: fuzz/regressions/$t/$name: $why"
  done
  # Fork mode reports "#N: cov: C ft: F corp: ... exec/s: E ..." lines; keep the last one.
  last=$(grep -E '^#[0-9]+: cov: ' "$work/log" | tail -1 || true)
  cov=$(sed -nE 's/.* cov: ([0-9]+).*/\1/p' <<<"$last")
  ft=$(sed -nE 's/.* ft: ([0-9]+).*/\1/p' <<<"$last")
  execs=$(sed -nE 's/^#([0-9]+):.*/\1/p' <<<"$last")
  secs=$(sed -nE 's/.* time: ([0-9]+)s.*/\1/p' <<<"$last")
  eps="?"  # the average over the run: the per-line figure is for the last job only
  [ -z "$execs" ] || [ -z "$secs" ] || [ "$secs" -eq 0 ] || eps=$((execs / secs))
  line=$(printf '%-17s %6ss %6ss %9s %9s %6s %7s %8s' "$t" "$time_budget" "${cpu:-?}" \
    "${execs:-?}" "${eps:-?}" "${cov:-?}" "${ft:-?}" "$findings")
  echo "$line"
  summary+=("$line")
done
echo
printf '%-17s %7s %7s %9s %9s %6s %7s %8s\n' target wall cpu execs exec/s cov ft findings
printf '%s\n' "${summary[@]}"
