# cli-cluster.sh: aj-map split across processes.  --shard K/N slices merged
# with --merge equal the serial run byte for byte; --merge refuses shards of
# different runs, a missing, duplicated or incomplete shard; under mpirun
# (-np 2 and 3) rank 0 writes exactly what a serial run writes.
. "$top_srcdir/tests/lib.sh"

MAP="--x eta_p:0.01:1000:9 --y freq:0.01:100:7 --metric p2p,bias,floquet,periods"
run aj-map $MAP
ok $status "serial run"
cp "$TMP/out" "$TMP/serial"

for n in 1 2 3 7 8; do
  files=""
  bad=0
  for k in $(seq 1 $n); do
    "$BIN/aj-map" $MAP --shard $k/$n -o "$TMP/s$k" || bad=1
    files="$TMP/s$k $files"     # in reverse: merge takes them in any order
  done
  "$BIN/aj-map" --merge $files > "$TMP/merged" && [ $bad = 0 ]
  ok $? "$n shards computed and merged"
  cmp -s "$TMP/merged" "$TMP/serial"
  ok $? "$n shards merged equal the serial run byte for byte"
done
grep -q '^# shard = 2/8$' "$TMP/s2"
ok $? "a shard names itself in its header"
[ "$(grep -c '^$' "$TMP/s8")" = 0 ] && [ "$(grep -c '^$' "$TMP/s1")" = 1 ]
ok $? "shard K/N holds rows K, K+N, ... (8 shards of 7 rows: the 8th is empty)"
"$BIN/aj-map" --merge -o "$TMP/merged2" $files && cmp -s "$TMP/merged2" "$TMP/serial"
ok $? "--merge -o FILE"

# Refusals: exit 2, one line naming the problem, nothing written.
for k in 1 2 3; do "$BIN/aj-map" $MAP --shard $k/3 -o "$TMP/t$k"; done
"$BIN/aj-map" $MAP --eta-p 5 --shard 2/3 -o "$TMP/other2"
"$BIN/aj-map" $MAP --shard 2/4 -o "$TMP/four2"
head -n -4 "$TMP/t2" > "$TMP/short2"
refuse () {   # refuse WHAT PATTERN FILES...
  what=$1 pat=$2; shift 2
  "$BIN/aj-map" --merge "$@" > "$TMP/out" 2> "$TMP/err"
  st=$?
  [ $st = 2 ] && [ ! -s "$TMP/out" ] && [ "$(wc -l < "$TMP/err")" = 1 ] && grep -q -e "$pat" "$TMP/err"
  ok $? "--merge refuses $what (exit $st: $(cat "$TMP/err"))"
}
refuse "a missing shard" "shard 2/3 is missing" "$TMP/t1" "$TMP/t3"
refuse "shards of different runs" "different runs" "$TMP/t1" "$TMP/other2" "$TMP/t3"
refuse "shards that split differently" "differently" "$TMP/t1" "$TMP/four2" "$TMP/t3"
refuse "a shard given twice" "both shard 1/3" "$TMP/t1" "$TMP/t1" "$TMP/t2" "$TMP/t3"
refuse "an incomplete shard" "--resume" "$TMP/t1" "$TMP/short2" "$TMP/t3"
refuse "a file that is not a shard" "not a shard" "$TMP/serial"
refuse "no files" "name the shard files"
"$BIN/aj-map" --merge --eta-p 2 "$TMP/t1" "$TMP/t2" "$TMP/t3" > "$TMP/out" 2> "$TMP/err"
ok $(( $? != 2 )) "--merge with a model option exits 2"
for bad in 0/3 4/3 3 1/0 a/3 1/3x; do
  "$BIN/aj-map" $MAP --shard "$bad" > "$TMP/out" 2> "$TMP/err"
  [ $? = 2 ] && [ ! -s "$TMP/out" ] && grep -q -- "--shard" "$TMP/err"
  ok $? "--shard $bad is refused"
done
"$BIN/aj-map" $MAP --shard 1/2 --csv > "$TMP/out" 2> "$TMP/err"
ok $(( $? != 2 )) "--shard with --csv exits 2 (merge needs the header)"

# The Slurm example, its 16 array tasks run one after another on a 6 x 6 grid.
bin=$(cd "$BIN" && pwd) src=$(cd "$top_srcdir" && pwd)
(cd "$TMP" && for k in $(seq 1 16); do
   SLURM_ARRAY_TASK_ID=$k AJ_GRID=6 AJ_BIN="$bin" sh "$src/examples/slurm-map.sh" || exit 1
 done && "$bin/aj-map" --merge -o fig3d.dat fig3d-*.dat)
ok $? "examples/slurm-map.sh: 16 tasks and the merge run"
"$BIN/aj-map" --x eta_p:1e-2:1e3:6 --y freq:1e-2:1e2:6 --metric p2p,regime,floquet \
  --accuracy 1e-3 --quiet > "$TMP/slurm-serial"
cmp -s "$TMP/fig3d.dat" "$TMP/slurm-serial"
ok $? "examples/slurm-map.sh: the merged array equals one run byte for byte"

# MPI: when aj-map was built with it and mpirun is here.
if ! grep -q '^#define HAVE_MPI 1' "$top_builddir/config.h" 2> /dev/null; then
  skip "mpirun -np 2 equals the serial run" "aj-map built without MPI"
  skip "mpirun -np 3 equals the serial run" "aj-map built without MPI"
elif ! command -v mpirun > /dev/null; then
  skip "mpirun -np 2 equals the serial run" "no mpirun"
  skip "mpirun -np 3 equals the serial run" "no mpirun"
else
  # Loopback only; as root in CI containers; Open MPI's own allocations are
  # not ours to leak-check under the sanitizer build.
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
  export OMPI_MCA_btl=self,vader OMPI_MCA_btl_vader_single_copy_mechanism=none
  export OMPI_MCA_rmaps_base_oversubscribe=1 OMPI_MCA_plm_rsh_agent=false
  export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0"
  for np in 2 3; do
    mpirun --oversubscribe -np $np "$BIN/aj-map" $MAP --threads 1 > "$TMP/mpi" 2> "$TMP/err"
    st=$?
    cmp -s "$TMP/mpi" "$TMP/serial"
    ok $(( st != 0 || $? != 0 )) "mpirun -np $np equals the serial run byte for byte"
    [ $st = 0 ] || diag "$(head -n 5 "$TMP/err")"
  done
  mpirun --oversubscribe -np 3 "$BIN/aj-map" $MAP --shard 2/3 > "$TMP/mpi" 2> "$TMP/err"
  "$BIN/aj-map" $MAP --shard 2/3 > "$TMP/s"
  cmp -s "$TMP/mpi" "$TMP/s"
  ok $? "mpirun -np 3 of a shard equals the serial shard"
  rm -f "$TMP/mo"
  mpirun --oversubscribe -np 2 "$BIN/aj-map" $MAP -o "$TMP/mo" 2> "$TMP/err" && cmp -s "$TMP/mo" "$TMP/serial"
  ok $? "mpirun -np 2 with -o FILE: rank 0 writes FILE"
  # a resumed run: rank 0 continues FILE.part, the workers compute the rest
  rm -f "$TMP/mo" "$TMP/mo.part"
  H=$(grep -c '^#' "$TMP/serial")
  head -n $((H + 3 * 10)) "$TMP/serial" > "$TMP/mo.part"
  mpirun --oversubscribe -np 3 "$BIN/aj-map" $MAP -o "$TMP/mo" --resume --quiet 2> "$TMP/err" \
    && cmp -s "$TMP/mo" "$TMP/serial"
  ok $? "mpirun -np 3 --resume of a run cut after 3 rows equals the serial run"
  mpirun --oversubscribe -np 2 "$BIN/aj-map" $MAP --metric nope > "$TMP/out" 2> "$TMP/err"
  st=$?
  [ $st != 0 ] && [ "$(grep -c 'unknown metric' "$TMP/err")" = 1 ]
  ok $? "mpirun: a usage error is printed once (exit $st)"
fi

done_testing
