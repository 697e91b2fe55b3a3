# cli-identity.sh: the header is the whole identity of a run.  Every
# setting a tool's --help lists changes its header (a rule over --help, so
# a new option cannot be left out), and --resume and --merge refuse runs
# that differ in a setting that is not a model parameter: aj-sweep's grid,
# aj-map's start, metrics, relaxation and integrator settings.
. "$top_srcdir/tests/lib.sh"

# The settings' header lines ("# key = value"), results left out.
settings () {
  awk '/^#/ && / = / && $2 !~ /^(theta_star_deg|p_rigid_deg|periods_to_steady|steps|rhs_evals)$/' "$1"
}

# OPTION VALUE: a value other than the default, for every setting.
# TOOL:OPTION overrides OPTION for one tool.
ALT='
--eta-a 900
--eta-fl 900
--eta-ext 900
--eta-eff 900
--eta-p 2
--mu-j 0.5
--mu-m 2
--gamma 0.5
--inertia 0.2
--lmin 0.4
--lmin-fl 0.4
--lmin-ext 0.4
--theta-rest 80
--geometry printed
--gating activation
--gravity printed
--muscle-force tension
--joint-range 10:170
--stop-stiffness 2e5
--stop-damping 0.3
--drive cocontract
--amplitude 0.5
--freq 2
--phase 10
--op-fl 0.1
--op-ext 0.1
--pass-db -4
--stop-db -30
--tau 2
--stepper rkf45
--rtol 1e-6
--atol 1e-9
--accuracy 1e-3
--max-periods 900
--steady-tol 1e-8
--harmonics 4
--method integrate
--spin-limit 90
--theta-dev 20
--criterion settle
--max-time 1000
--fmin 0.7
--fmax 1.3
--points 3
--continue
--over freq:0.5:0.9 --continue
--branch-switch no --continue
--max-step 0.1 --continue
--sweep up
--input fl
--export ss
--periods 2
--duration 0.5
--samples-per-period 5
--samples 50 --drive step
--theta0 80
--omega0 1
--steady
--x eta_p:1:3:2
--y freq:1:3:2
--metric bias
--start rest
--shard 1/2
--mass 3
--length 0.3
--gravity 9
--kappa-p 4
--beta-p 0.4
--kappa-max 500
--kappa-max-fl 500
--kappa-max-ext 500
--beta-max 0.5
--beta-max-fl 0.5
--beta-max-ext 0.5
--f-max 2000
--f-max-fl 2000
--f-max-ext 2000
--l0 0.06
--l0-fl 0.06
--l0-ext 0.06
--l-min 0.04
--l-min-fl 0.04
--l-min-ext 0.04
--moment 0.3
--mu-j-basis flexor
aj-dimless:--tau 2
'
# Options that are not settings: they change no number written.
NOT_SETTINGS=' --help --version --output --csv --json --header-row --quiet --strict --resume --merge --threads 
  --params --params-out --opts '

for tool in aj-linear aj-bode aj-sim aj-sweep aj-relax aj-map aj-dimless; do
  base=""
  case $tool in
    aj-sweep) base="--points 2 --fmin 0.5 --fmax 1 --accuracy 1e-2";;
    aj-sim) base="";;   # --duration and the step's --samples exclude --periods
    aj-map) base="--x eta_p:1:2:2 --y freq:1:2:2 --metric p2p,relax --accuracy 1e-2";;
    aj-bode) base="--points 4";;
  esac
  # shellcheck disable=SC2086
  "$BIN/$tool" $base --quiet > "$TMP/ref" 2> /dev/null || "$BIN/$tool" $base > "$TMP/ref"
  settings "$TMP/ref" > "$TMP/ref.h"
  "$BIN/$tool" --help | grep -o -- '--[a-z][a-z0-9-]*' | sort -u > "$TMP/opts"
  missing="" same=""
  while read -r opt; do
    case $NOT_SETTINGS in *" $opt "*) continue;; esac
    alt=$(printf '%s\n' "$ALT" | awk -v t="$tool:$opt" -v o="$opt" '
      { k = $1 } k == t { sub(/^[^ ]*:/, ""); print; f = 1; exit }
      k == o && own == "" { own = $0 } END { if (!f) print own }')
    if [ -z "$alt" ]; then missing="$missing $opt"; continue; fi
    # shellcheck disable=SC2086
    "$BIN/$tool" $base $alt > "$TMP/alt" 2> /dev/null
    settings "$TMP/alt" > "$TMP/alt.h"
    cmp -s "$TMP/ref.h" "$TMP/alt.h" && same="$same $opt"
  done < "$TMP/opts"
  [ -z "$missing" ]
  ok $? "$tool: every setting of --help has another value in the table${missing:+ (missing:$missing)}"
  [ -z "$same" ]
  ok $? "$tool: every setting changes the header${same:+ (not:$same)}"
done

# --resume onto a .part of another run: exit 2, nothing on stdout, the
# .part left alone.  FILE.part is made from a finished run's header and
# first row.
part () {   # part TOOL FILE ARGS...: FILE.part from a complete run
  tool=$1 file=$2; shift 2
  "$BIN/$tool" "$@" --quiet -o "$file" || return 1
  awk '!/^#/ && !done { print; done = 1; next } !done' "$file" > "$file.part"
  rm -f "$file"
}
refused () {   # refused TOOL FILE WHAT ARGS...
  tool=$1 file=$2 what=$3; shift 3
  cp "$file.part" "$TMP/keep"
  "$BIN/$tool" "$@" --quiet -o "$file" --resume > "$TMP/out" 2> "$TMP/err"
  st=$?
  [ $st = 2 ] && [ ! -s "$TMP/out" ] && [ "$(wc -l < "$TMP/err")" = 1 ] \
    && grep -q "different run" "$TMP/err" && cmp -s "$file.part" "$TMP/keep"
  ok $? "$tool: --resume with $what is refused (exit $st: $(head -c 200 "$TMP/err"))"
}
SWEEP="--points 6 --fmin 0.5 --fmax 2 --accuracy 1e-2"
part aj-sweep "$TMP/sw" $SWEEP
ok $? "aj-sweep: a 6-point FILE.part"
refused aj-sweep "$TMP/sw" "other --points" --points 12 --fmin 0.5 --fmax 2 --accuracy 1e-2
refused aj-sweep "$TMP/sw" "other --fmin" --points 6 --fmin 1 --fmax 2 --accuracy 1e-2
refused aj-sweep "$TMP/sw" "other --fmax" --points 6 --fmin 0.5 --fmax 3 --accuracy 1e-2
refused aj-sweep "$TMP/sw" "other --points, --fmin, --fmax" --points 12 --fmin 1 --fmax 2 \
  --accuracy 1e-2
refused aj-sweep "$TMP/sw" "other --accuracy" --points 6 --fmin 0.5 --fmax 2
"$BIN/aj-sweep" $SWEEP --quiet -o "$TMP/sw" --resume && [ ! -e "$TMP/sw.part" ]
ok $? "aj-sweep: the same run resumes"

MAP="--x eta_p:1:2:3 --y freq:1:2:2 --accuracy 1e-2"
part aj-map "$TMP/mp" $MAP
ok $? "aj-map: a FILE.part with one row"
refused aj-map "$TMP/mp" "--start rest" $MAP --start rest
refused aj-map "$TMP/mp" "another --metric" $MAP --metric bias
refused aj-map "$TMP/mp" "another --max-periods" $MAP --max-periods 999
refused aj-map "$TMP/mp" "another --spin-limit" $MAP --spin-limit 90
part aj-map "$TMP/mr" $MAP --metric relax
refused aj-map "$TMP/mr" "another --theta-dev" $MAP --metric relax --theta-dev 20
refused aj-map "$TMP/mr" "--mu-j given (relax_passive)" $MAP --metric relax --mu-j 1
"$BIN/aj-map" $MAP --quiet -o "$TMP/mp" --resume && [ ! -e "$TMP/mp.part" ]
ok $? "aj-map: the same run resumes"

# --merge of shards with and without --start rest.
MAP="--x eta_p:1:2:2 --y freq:1:2:2 --accuracy 1e-2"
"$BIN/aj-map" $MAP --shard 1/2 -o "$TMP/s1" && "$BIN/aj-map" $MAP --shard 2/2 --start rest -o "$TMP/s2"
ok $? "two shards, one with --start rest"
"$BIN/aj-map" --merge "$TMP/s1" "$TMP/s2" > "$TMP/out" 2> "$TMP/err"
st=$?
[ $st = 2 ] && [ ! -s "$TMP/out" ] && grep -q "different runs" "$TMP/err"
ok $? "--merge refuses shards with and without --start rest (exit $st: $(cat "$TMP/err"))"
"$BIN/aj-map" $MAP --shard 2/2 -o "$TMP/s2" && "$BIN/aj-map" --merge "$TMP/s1" "$TMP/s2" > /dev/null
ok $? "... and merges them with the same start"
done_testing
