# cli-threads.sh: aj-map with any number of threads ends, and writes what
# one thread writes.  Each run is under a timeout (a deadlock in the row
# window used to hang 3 or more threads on 2 cores).
. "$top_srcdir/tests/lib.sh"

# 7 rows of one point: more threads than the window's 5 rows, so that
# threads wait on it; the low frequencies are the slow points.
GRID="--x mu_m:1:1:1 --y freq:0.002:50:7 --metric evals --quiet"
RUNS=20

"$BIN/aj-map" $GRID --threads 1 -o "$TMP/ref" 2> "$TMP/err"
ok $? "reference, one thread"
for t in 1 2 3 4 8; do
  hung=0 failed=0 differ=0
  i=0
  while [ $i -lt $RUNS ]; do
    i=$((i + 1))
    rm -f "$TMP/run" "$TMP/run.part"
    timeout -s KILL 30 "$BIN/aj-map" $GRID --threads $t -o "$TMP/run" 2> "$TMP/err"
    rc=$?
    if [ $rc -eq 137 ] || [ $rc -eq 124 ]; then hung=$((hung + 1)); continue; fi
    [ $rc -eq 0 ] || { failed=$((failed + 1)); continue; }
    cmp -s "$TMP/ref" "$TMP/run" || differ=$((differ + 1))
  done
  [ $hung -eq 0 ] && [ $failed -eq 0 ] && [ $differ -eq 0 ]
  ok $? "$t threads, $RUNS runs: none hung ($hung), failed ($failed) or differed ($differ)"
done

done_testing
