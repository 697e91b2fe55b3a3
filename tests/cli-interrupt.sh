# cli-interrupt.sh: SIGTERM ends aj-map and aj-sweep within a bounded time
# even inside one slow point (the integrator polls the signal's flag), with
# the exit status of the signal; FILE.part keeps only whole rows, and
# --resume completes it to the uninterrupted run's file byte for byte.
. "$top_srcdir/tests/lib.sh"

# eta_a = 1e12 with the explicit rk8pd: one point integrates ~4e7
# right-hand sides, a few seconds (row 0, eta_a = 1, is instant); aj-sweep
# (Floquet multipliers too) takes as long at eta_a = 1e11.  --method
# integrate: the default auto balances such a point in microseconds.
MAP="--x mu_m:1:1:1 --y eta_a:1:1e12:2 --freq 1 --stepper rk8pd --metric p2p,evals --threads 1 --method integrate"
SWEEP="--points 1 --fmin 1 --fmax 1 --eta-a 1e11 --stepper rk8pd --method integrate"
BOUND=2         # seconds from the signal to the exit

now () { date +%s.%N; }

# slow_term TOOL FILE ROWS ARGS...: start, wait for ROWS data lines in
# FILE.part and one second more (inside the slow point), send SIGTERM;
# sets $status and $took (seconds from the signal to the exit).
slow_term () {
  tool=$1 file=$2 rows=$3; shift 3
  "$BIN/$tool" "$@" -o "$file" 2> "$TMP/err" &
  pid=$!
  n=0
  until [ -f "$file.part" ] && [ "$(grep -vc '^#' "$file.part")" -ge "$rows" ]; do
    sleep 0.05; n=$((n + 1)); [ $n -lt 400 ] || break
  done
  sleep 1
  t0=$(now)
  kill -TERM $pid
  wait $pid
  status=$?
  took=$(awk -v a="$t0" -v b="$(now)" 'BEGIN { printf "%.2f", b - a }')
}

t0=$(now)
"$BIN/aj-map" $MAP -o "$TMP/map-ref" 2> /dev/null
ok $? "aj-map reference"
slow=$(awk -v a="$t0" -v b="$(now)" 'BEGIN { printf "%.1f", b - a }')
diag "the uninterrupted map takes $slow s"

# row 0 is 1 point and its blank line
slow_term aj-map "$TMP/map" 2 $MAP
[ $status -eq 143 ]
ok $? "aj-map: SIGTERM in the slow point: exit 128 + 15 ($status)"
awk -v t="$took" -v b=$BOUND 'BEGIN { exit !(t <= b) }'
ok $? "aj-map: ended $took s after the signal (at most $BOUND)"
grep -q 'interrupted' "$TMP/err"
ok $? "aj-map: says it was interrupted"
[ "$(grep -vc '^#' "$TMP/map.part")" -eq 2 ] && [ ! -e "$TMP/map" ] \
  && ! grep -q nan "$TMP/map.part"
ok $? "aj-map: FILE.part holds row 0 whole, nothing of the interrupted point"
"$BIN/aj-map" $MAP -o "$TMP/map" --resume 2> /dev/null && cmp -s "$TMP/map" "$TMP/map-ref"
ok $? "aj-map: --resume gives the uninterrupted file byte for byte"

"$BIN/aj-sweep" $SWEEP -o "$TMP/sweep-ref" 2> /dev/null
ok $? "aj-sweep reference"
# inside the first (and only) point: FILE.part is the header alone
slow_term aj-sweep "$TMP/sweep" 0 $SWEEP
[ $status -eq 143 ]
ok $? "aj-sweep: SIGTERM in the slow point: exit 128 + 15 ($status)"
awk -v t="$took" -v b=$BOUND 'BEGIN { exit !(t <= b) }'
ok $? "aj-sweep: ended $took s after the signal (at most $BOUND)"
[ "$(grep -vc '^#' "$TMP/sweep.part")" -eq 0 ]
ok $? "aj-sweep: FILE.part holds the header, nothing of the interrupted point"
"$BIN/aj-sweep" $SWEEP -o "$TMP/sweep" --resume 2> /dev/null && cmp -s "$TMP/sweep" "$TMP/sweep-ref"
ok $? "aj-sweep: --resume gives the uninterrupted file byte for byte"

done_testing
