# cli-params.sh: --params FILE reads a header back.  Every tool replays its
# own output byte for byte (angles, exact tolerances and all); options after
# --params override it and options before it are overridden; what is
# skipped and what is refused, with the file, line and key named;
# aj-dimless --params-out as the safe form of $(aj-dimless --opts).
. "$top_srcdir/tests/lib.sh"

# TOOL ARGS: odd values everywhere, angles that 180/pi does not round-trip
# (5.5, 6.3, 8.1, 8.9, 6.7, 5.1 deg do not), non-default integrator settings.
cases='aj-linear|--freq 3.3 --theta-rest 5.5 --mu-m 1.7 --op-fl 0.05 --pass-db -2.5
aj-linear|--eta-eff 777 --mu-m 3 --tau 0.37
aj-linear|--export ss --freq 2.5 --theta-rest 5.5
aj-linear|--export python --op-ext 0.1
aj-bode|--points 7 --theta-rest 5.5 --input ext --amplitude 0.3
aj-bode|--points 5 --fmin 0.3 --drive flexor --eta-eff 600
aj-sim|--periods 1.5 --samples-per-period 7 --theta0 8.1 --omega0 8.9 --phase 6.3 --accuracy 1e-3
aj-sim|--periods 1 --samples-per-period 5 --steady --freq 2.2 --stepper rkf45 --rtol 3.3e-7
aj-sweep|--points 3 --fmin 0.3 --fmax 3 --phase 6.3 --theta-rest 5.5 --accuracy 1e-3 --quiet
aj-relax|--theta-dev 6.7 --theta-rest 5.5 --criterion settle
aj-relax|--mu-j 0.3 --op-ext 0.2 --accuracy 1e-3
aj-map|--x eta_p:1:3:2 --y freq:1:2:2:lin --metric p2p,relax,regime --start rest --accuracy 1e-2 --quiet
aj-map|--x mu_j:0.5:1:2 --y eta_p:1:2:2 --metric relax --theta-dev 5.1 --accuracy 1e-2 --quiet
aj-dimless|--mass 0.37 --length 0.21 --moment 0.01
aj-dimless|--mass 0.37 --mu-j-basis flexor'
printf '%s\n' "$cases" > "$TMP/cases"
while IFS='|' read -r tool args; do
  # shellcheck disable=SC2086
  "$BIN/$tool" $args -o "$TMP/a" && "$BIN/$tool" --params "$TMP/a" -o "$TMP/b" 2> "$TMP/err"
  st=$?
  cmp -s "$TMP/a" "$TMP/b"
  ok $(( st || $? )) "$tool $args: --params of its output replays it byte for byte$(head -c 200 "$TMP/err")"
done < "$TMP/cases"

# Overrides: after --params the option wins, before it the file does.
"$BIN/aj-sweep" --points 4 --fmin 0.5 --fmax 2 --accuracy 1e-2 -o "$TMP/a" 2> /dev/null
"$BIN/aj-sweep" --points 3 --fmin 0.5 --fmax 2 --accuracy 1e-2 -o "$TMP/three" 2> /dev/null
"$BIN/aj-sweep" --params "$TMP/a" --points 3 -o "$TMP/b" 2> /dev/null
cmp -s "$TMP/b" "$TMP/three"
ok $? "--params a.dat --points 3: the option after the file wins"
"$BIN/aj-sweep" --points 3 --params "$TMP/a" -o "$TMP/b" 2> /dev/null
cmp -s "$TMP/b" "$TMP/a"
ok $? "--points 3 --params a.dat: the file wins over the option before it"
# eta_eff in a file, an eta option after it: the option replaces eta_eff
"$BIN/aj-linear" --eta-eff 700 -o "$TMP/a"
"$BIN/aj-linear" --params "$TMP/a" --eta-a 300 -o "$TMP/b" && "$BIN/aj-linear" --eta-a 300 -o "$TMP/c"
cmp -s "$TMP/b" "$TMP/c"
ok $? "a file's eta_eff gives way to --eta-a after it"
"$BIN/aj-linear" --eta-a 300 -o "$TMP/a"
"$BIN/aj-linear" --params "$TMP/a" --eta-eff 700 -o "$TMP/b" && "$BIN/aj-linear" --eta-eff 700 -o "$TMP/c"
cmp -s "$TMP/b" "$TMP/c"
ok $? "--eta-eff after a file sets both ratios (the file's eta_fl, eta_ext are not a conflict)"

# A file by hand: '#' optional, blank and comment lines skipped.
printf '# my joint\n\neta_p = 3.5\n#   mu_m   =   2\n  theta_rest_deg = 80  \n' > "$TMP/hand"
"$BIN/aj-linear" --params "$TMP/hand" > "$TMP/b" && "$BIN/aj-linear" --eta-p 3.5 --mu-m 2 --theta-rest 80 > "$TMP/c"
cmp -s "$TMP/b" "$TMP/c"
ok $? "a hand-written file: with and without '#', spaces, comments and blank lines"
printf 'eta_p=3.5\n# units: k=torque/rad\n' > "$TMP/hand"
"$BIN/aj-linear" --params "$TMP/hand" > "$TMP/b" && "$BIN/aj-linear" --eta-p 3.5 > "$TMP/c"
cmp -s "$TMP/b" "$TMP/c"
ok $? "key=value without spaces; a '#' line without ' = ' is a comment"
# aj-linear's output: its 'key value' data rows end the header
"$BIN/aj-linear" --freq 2 > "$TMP/a" && "$BIN/aj-linear" --params "$TMP/a" > "$TMP/b"
cmp -s "$TMP/a" "$TMP/b"
ok $? "a tool's data rows end its header"

# Refusals: exit 2, one line naming the file and line, nothing on stdout.
refuse () {   # refuse WHAT PATTERN TOOL ARGS...
  what=$1 pat=$2 tool=$3; shift 3
  "$BIN/$tool" "$@" > "$TMP/out" 2> "$TMP/err"
  st=$?
  [ $st = 2 ] && [ ! -s "$TMP/out" ] && [ "$(wc -l < "$TMP/err")" = 1 ] && grep -q -e "$pat" "$TMP/err"
  ok $? "$tool: $what is refused (exit $st: $(cat "$TMP/err"))"
}
"$BIN/aj-sweep" --points 2 --accuracy 1e-2 --quiet > "$TMP/sweep"
printf 'eta_p = 2\nfreq = 7\n' > "$TMP/f"
refuse "a key it does not use" "f:2: .*'freq'" aj-bode --params "$TMP/f"
refuse "a key it does not know" "stdin:1: .*'bogus'" aj-linear --params /dev/stdin <<EOT
bogus = 1
EOT
refuse "another tool's header (aj-sweep's into aj-linear)" "sweep:[0-9]*: .*'phase_deg'" \
  aj-linear --params "$TMP/sweep"
printf 'eta_p = -1\n' > "$TMP/f"
refuse "a bad value, named as its option" "f:1: --eta-p: invalid value '-1'" aj-linear --params "$TMP/f"
printf 'eta_p = 2\neta_p 3\n' > "$TMP/f"
refuse "a line that is not key = value" "f:2: .*expected 'key = value'" aj-linear --params "$TMP/f"
printf 'output = x\n' > "$TMP/f"
refuse "-o in a file" "f:1: .*'output'" aj-linear --params "$TMP/f"
printf 'params = %s\n' "$TMP/f" > "$TMP/f"
refuse "--params in a file" "f:1: .*'params'" aj-linear --params "$TMP/f"
printf 'steady = 2\n' > "$TMP/f"
refuse "a flag other than 0 or 1" "f:1: .*expected 0 or 1" aj-sim --params "$TMP/f"
refuse "a missing file" "nonexistent" aj-linear --params "$TMP/nonexistent"
[ ! -e "$TMP/x" ]
ok $? "... and nothing was written"

# aj-dimless --params-out: the safe form of $(aj-dimless --opts).
"$BIN/aj-dimless" --mass 0.3 --params-out "$TMP/j.par" && "$BIN/aj-bode" --params "$TMP/j.par" --points 5 > "$TMP/a"
# shellcheck disable=SC2046
"$BIN/aj-bode" $("$BIN/aj-dimless" --mass 0.3 --opts) --points 5 > "$TMP/b"
cmp -s "$TMP/a" "$TMP/b"
ok $? "aj-bode --params \$(aj-dimless --params-out) equals aj-bode \$(aj-dimless --opts)"
grep -q '^tau_s = 1$' "$TMP/j.par" && ! grep -q '^#.* = ' "$TMP/j.par"
ok $? "the parameter file holds the groups and tau_s, the SI inputs not as keys"
cp "$TMP/j.par" "$TMP/keep"
"$BIN/aj-dimless" --mass -1 --params-out "$TMP/j.par" 2> "$TMP/err" && "$BIN/aj-bode" --params "$TMP/j.par" > "$TMP/out"
st=$?
[ $st = 2 ] && [ ! -s "$TMP/out" ] && cmp -s "$TMP/j.par" "$TMP/keep"
ok $? "a bad input: aj-dimless exits 2, the file is left as it was, '&&' stops (exit $st)"
"$BIN/aj-dimless" --params-out "$TMP/j.par" --opts > "$TMP/out" 2> "$TMP/err"
ok $(( $? != 2 )) "--params-out with --opts exits 2"

# aj-dimless states each input's real range.
for c in "mass:-1:> 0" "mass:0:> 0" "gravity:-1:>= 0" "kappa-p:-1:>= 0" "beta-p:0:> 0" \
         "l-min-fl:-1:>= 0" "f-max:-2:> 0"; do
  opt=${c%%:*} rest=${c#*:}
  value=${rest%%:*} want=${rest#*:}
  "$BIN/aj-dimless" "--$opt=$value" > /dev/null 2> "$TMP/err"
  st=$?
  [ $st = 2 ] && grep -q "expected a finite number $want)" "$TMP/err"
  ok $? "aj-dimless --$opt $value says $want (exit $st: $(cat "$TMP/err"))"
done
done_testing
