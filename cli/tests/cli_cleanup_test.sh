#!/usr/bin/env bash
# Nothing left behind: a pitch killed by SIGTERM or SIGINT removes its temporary parts
# (`*.tents-tmp-*`) and dies of that signal; outputs that cannot be written stop the run
# before pitching, so no finished mesh is left without its report.
# Usage: cli_cleanup_test.sh TENTS_BINARY GENERATE_LATTICE_PY
set -u
tents=$1
lattice=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
passes=0
fail() {
  echo "FAIL $1"
  failures=$((failures + 1))
}

# A pitch that runs for minutes: 40 x 40 lattice points up to T = 1000.
python3 "$lattice" 40 40 "$work/big.sm" || { echo "cannot generate the lattice"; exit 1; }

# Job control: without it a background job starts with SIGINT ignored, and a program keeps
# signals that were ignored when it started (nohup).
set -m

# killed NAME SIGNAL EXPECTED_STATUS
killed() {
  local name=$1 signal=$2 expected=$3
  rm -f "$work"/out* "$work"/*.tents-tmp-*
  "$tents" pitch "$work/big.sm" --until 1000 --slope 1 -o "$work/out.stm" --quiet \
    --tents "$work/out.tents" --report "$work/out.json" &
  local pid=$!
  # Wait until the parts exist and are being written.
  local waited=0
  while [ "$waited" -lt 100 ] && ! compgen -G "$work/out.stm.tents-tmp-*" >/dev/null; do
    sleep 0.05
    waited=$((waited + 1))
  done
  sleep 0.5
  if ! compgen -G "$work/*.tents-tmp-*" >/dev/null; then
    fail "$name: no temporary part appeared while pitching"
  fi
  kill -s "$signal" "$pid"
  wait "$pid"
  local status=$?
  local left
  left=$(compgen -G "$work/*tents-tmp*" | tr '\n' ' ')
  if [ "$status" -ne "$expected" ]; then
    fail "$name: exit status $status, expected $expected (killed by $signal)"
  elif [ -n "$left" ]; then
    fail "$name: left behind: $left"
  elif [ -e "$work/out.stm" ] || [ -e "$work/out.json" ] || [ -e "$work/out.tents" ]; then
    fail "$name: an output file appeared"
  else
    passes=$((passes + 1))
  fi
}

killed sigterm TERM 143
killed sigint INT 130
set +m

printf '%s\n' "tents-space 1" "dimension 1" "vertices 3" "0" "0.5" "1" "simplices 2" "0 1" "1 2" \
  >"$work/segment.sm"

# An output that cannot be written: exit 2 before pitching, no mesh, no temporary part.
unwritable() {
  local name=$1 expected=$2
  shift 2
  rm -f "$work"/out* "$work"/*.tents-tmp-*
  "$tents" pitch "$work/segment.sm" --until 1 --slope 1 --quiet "$@" 2>"$work/stderr"
  local status=$?
  if [ "$status" -ne 2 ] || ! grep -qF -- "$expected" "$work/stderr"; then
    fail "$name: exit $status, expected 2 and '$expected':"
    sed 's/^/    /' "$work/stderr"
  elif [ -e "$work/out.stm" ] || compgen -G "$work/*tents-tmp*" >/dev/null; then
    fail "$name: the mesh or a temporary part was left"
  else
    passes=$((passes + 1))
  fi
}

mkdir "$work/a-directory"
unwritable report-in-missing-directory "cannot write the --report output: the directory" \
  --report "$work/missing/report.json" -o "$work/out.stm"
unwritable report-is-a-directory "the --report output is a directory" --report "$work/a-directory" -o "$work/out.stm"
unwritable tents-in-missing-directory "cannot write the --tents output" \
  --tents "$work/missing/tents.txt" -o "$work/out.stm"
unwritable output-in-missing-directory "cannot write the -o output" -o "$work/missing/out.stm" --report "$work/out.json"
unwritable report-is-the-mesh "--report and -o name the same file" --report "$work/out.stm" -o "$work/out.stm"

# And the run that can write everything leaves exactly its outputs.
rm -f "$work"/out*
if "$tents" pitch "$work/segment.sm" --until 1 --slope 1 -o "$work/out.stm" --quiet \
  --report "$work/out.json" --tents "$work/out.tents" && [ -s "$work/out.stm" ] &&
  [ -s "$work/out.json" ] && [ -s "$work/out.tents" ] && ! compgen -G "$work/*tents-tmp*" >/dev/null; then
  passes=$((passes + 1))
else
  fail "complete run: outputs missing or temporary parts left"
fi

echo "cli cleanup: $passes passed, $failures failed"
[ "$failures" -eq 0 ]
