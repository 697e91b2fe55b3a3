# cli-threads.sh: aj-map with any number of threads ends, and writes what
# one thread writes.  Each run is under a timeout (a deadlock in the row
# window used to hang 3 or more threads on 2 cores).  Threads are capped
# at 4096 however they are asked for.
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

# One cap for --threads and for OMP_NUM_THREADS (100000 used to crash the
# OpenMP runtime with SIGSEGV).
for arg in "" "--threads 0"; do
  OMP_NUM_THREADS=100000 timeout -s KILL 60 "$BIN/aj-map" $GRID $arg -o "$TMP/omp" 2> "$TMP/err"
  rc=$?
  [ $rc -eq 0 ] && cmp -s "$TMP/ref" "$TMP/omp"
  ok $? "OMP_NUM_THREADS=100000 ${arg:-(no --threads)}: capped, runs, one thread's output ($rc)"
  rm -f "$TMP/omp"
done
timeout -s KILL 60 "$BIN/aj-map" $GRID --threads 4096 -o "$TMP/max" 2> "$TMP/err" \
  && cmp -s "$TMP/ref" "$TMP/max"
ok $? "--threads 4096, the cap: runs, one thread's output"
run aj-map $GRID --threads 4097
[ $status -eq 2 ] && grep -q threads "$TMP/err"
ok $? "--threads 4097: a usage error"

done_testing
