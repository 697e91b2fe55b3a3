# cli-common.sh: the contract every tool shares: --help, --version,
# and bad input exits 2 with one line on stderr and nothing on stdout.
. "$top_srcdir/tests/lib.sh"

TOOLS="aj-linear aj-bode aj-sim aj-sweep aj-relax"

# Bad values for the shared options: non-numeric, nan, inf, trailing junk,
# out of the ranges of asymjoint(7) section 1, overflow, unknown names and options.
COMMON_BAD='
--inertia abc
--inertia nan
--inertia inf
--inertia 0
--inertia -1
--inertia 0.1x
--inertia 1e999
--inertia=
--lmin 1
--lmin-fl -0.1
--lmin-ext 1.5
--mu-m 0
--mu-m -2
--mu-j -1
--eta-a -5
--eta-fl nan
--eta-ext inf
--eta-p -1
--eta-eff -3
--gamma -0.1
--amplitude -1
--freq 0
--freq -inf
--theta-rest nan
--phase inf
--op-fl nan
--op-ext x
--pass-db nan
--stop-db 0
--geometry curved
--gating Activation
--gravity none
--drive none
--drive sine
--bogus
-x
--inertia
--eta-eff 100 --eta-a 10
--eta-fl 10 --eta-eff 100
stray
'

for tool in $TOOLS; do
  run "$tool" --help
  ok $(( status != 0 || ! $(grep -c '^Usage:' "$TMP/out") || $(wc -c < "$TMP/err") )) \
    "$tool --help: usage on stdout, exit 0"
  run "$tool" --version
  grep -q "^$tool (asymjoint) [0-9]" "$TMP/out"
  ok $(( $? || status )) "$tool --version"

  printf '%s\n' "$COMMON_BAD" | while IFS= read -r args; do
    [ -n "$args" ] || continue
    # shellcheck disable=SC2086  # the arguments are meant to split
    run "$tool" $args
    lines=$(wc -l < "$TMP/err")
    bytes=$(wc -c < "$TMP/out")
    named=$(grep -c "^$tool: " "$TMP/err")
    if [ "$status" -eq 2 ] && [ "$lines" -eq 1 ] && [ "$bytes" -eq 0 ] && [ "$named" -eq 1 ]; then
      echo "ok - $tool $args: exit 2, one line"
    else
      echo "not ok - $tool $args: status $status, $lines stderr lines, $bytes stdout bytes"
      sed 's/^/# /' "$TMP/err"
    fi
  done > "$TMP/bad"
  while IFS= read -r line; do
    case $line in
      "ok - "*) ok 0 "${line#ok - }" ;;
      "not ok - "*) ok 1 "${line#not ok - }" ;;
      *) echo "$line" ;;
    esac
  done < "$TMP/bad"
done

# The message names the option, the value and what was expected.
run aj-bode --inertia 0
grep -q "^aj-bode: --inertia: invalid value '0' (expected a finite number > 0)" "$TMP/err"
ok $? "the message names the option, the value and the range"
run aj-linear --eta-eff 100 --eta-a 10
grep -q "conflicts with --eta-a" "$TMP/err"
ok $? "--eta-eff with --eta-a is refused with a reason"

# aj-bode's own options.
for args in "--points 0" "--points 1.5" "--points -3" "--points 99999999999" "--fmin 0" \
            "--fmax -1" "--fmin abc" "--fmin 10 --fmax 1" "--input both" "--input"; do
  # shellcheck disable=SC2086
  run aj-bode $args
  ok $(( status != 2 || $(wc -l < "$TMP/err") != 1 || $(wc -c < "$TMP/out") )) \
    "aj-bode $args: exit 2, one line, no output"
done

# strtod and strtol skip leading white space: it is refused as a trailing
# space is, in every number parser; a leading '+' is accepted.
refused () {  # refused TOOL ARGS...: exit 2 with one line
  run "$@"
  ok $(( status != 2 || $(wc -l < "$TMP/err") != 1 )) "$*: refused (exit 2)"
}
refused aj-linear --inertia " 0.1"
refused aj-linear --inertia "0.1 "
refused aj-linear --inertia "	0.1"
refused aj-bode --points " 3"
refused aj-sim --rtol " 1e-3"
refused aj-dimless --mass " 1"
refused aj-map --shard " 1/2" --x eta_p:1:2:2 --y freq:1:2:2
refused aj-map --x "eta_p: 1:2:2" --y freq:1:2:2
refused aj-map --x "eta_p:1:2: 2" --y freq:1:2:2
run aj-linear --inertia +0.1
ok $status "a leading '+' is accepted"

# An underflow (strtod's ERANGE with a subnormal or zero) is a finite number
# for the range check to judge; only an overflow is not finite.
run aj-linear --eta-p 1e-320
ok $(( status || ! $(grep -c '^# eta_p = 9.99989e-321$' "$TMP/out") )) "--eta-p 1e-320: a subnormal, accepted"
run aj-dimless --mass 1e-320
ok $status "aj-dimless --mass 1e-320: accepted"
run aj-linear --inertia 1e-400
grep -q "invalid value '1e-400' (expected a finite number > 0)" "$TMP/err"
ok $(( $? || status != 2 )) "--inertia 1e-400 rounds to 0: refused by the range"

# getopt_long accepts a unique prefix of a long option; a prefix of several
# is called ambiguous, with the candidates.
for tool in $TOOLS aj-map; do
  run "$tool" --eta 5
  grep -q "^$tool: option '--eta' is ambiguous; possibilities: .*'--eta-a' '--eta-fl'" "$TMP/err"
  ok $(( $? || status != 2 )) "$tool --eta: ambiguous, with the candidates"
done
run aj-linear --iner 0.2
ok $(( status || ! $(grep -c '^# inertia = 0.2$' "$TMP/out") )) "a unique prefix (--iner) is accepted"
run aj-dimless --mas 2
ok $status "aj-dimless: a unique prefix (--mas) is accepted"

# -o replaces the file only on success, and a bad directory is an I/O error.
echo old > "$TMP/kept"
run aj-bode --inertia 0 -o "$TMP/kept"
ok $(( status != 2 || $(cat "$TMP/kept" | grep -c '^old$') != 1 )) "a failed run leaves -o's file alone"
ok $(ls "$TMP" | grep -c 'tmp') "no temporary left behind"
run aj-bode --fmin 1 --fmax 10 --points 3 -o "$TMP/new.dat"
ok $(( status || $(grep -vc '^#' "$TMP/new.dat") != 3 )) "-o writes the rows"
run aj-bode -o "$TMP/no/such/dir/x.dat"
ok $(( status != 1 )) "an unwritable -o is exit 1"
if [ -w /dev/full ]; then
  for cmd in "aj-bode" "aj-sweep --points 3" "aj-map --x eta_p:1:2:2 --y freq:1:2:2" "aj-linear" "aj-dimless"; do
    # shellcheck disable=SC2086
    "$BIN"/$cmd > /dev/full 2> "$TMP/err"
    st=$?
    [ $st = 1 ] && grep -q 'No space left on device' "$TMP/err"
    ok $? "$cmd: a write error (/dev/full) is exit 1, and says why"
  done
  # --help and --version too, as coreutils' close_stdout makes it.
  for tool in $TOOLS aj-map aj-dimless; do
    for opt in --help --version; do
      "$BIN/$tool" $opt > /dev/full 2> "$TMP/err"
      st=$?
      [ $st = 1 ] && grep -q "^$tool: write error" "$TMP/err"
      ok $? "$tool $opt > /dev/full: exit 1, and says so"
    done
  done
else
  skip "a write error (/dev/full) is exit 1" "no /dev/full"
fi
done_testing
