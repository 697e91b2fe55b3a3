# cli-export.sh: aj-linear's exported state-space model and its new keys.
# The matrices are checked against aj-linear's own k, c, b keys; the Bode
# data of the exported model, evaluated here as C (jwI - A)^-1 B (awk), and
# in Octave's control package when it is installed, against aj-bode's, which
# computes them another way (the DFT of the sampled drive); the step keys
# against the textbook forms of a second-order system; the linear metrics
# of aj-map against aj-linear at the same point.
. "$top_srcdir/tests/lib.sh"

# matrix FILE NAME: a matrix's numbers, one a line
matrix () {
  sed -n "s/^$2 = \[\(.*\)\]\$/\1/p" "$1" | tr ';' ' ' | tr -s ' ' '\n' | sed '/^$/d'
}

# ss_bode FILE INPUT FREQ: magnitude and phase (deg, in (-180, 180]) of
# input INPUT (1 2 3) of the exported model at FREQ
ss_bode () {
  { matrix "$1" A; matrix "$1" B; } | tr '\n' ' ' | awk -v inp="$2" -v f="$3" '{
    a21 = $3; a22 = $4; b = $(4 + 3 + inp); w = 2 * 3.14159265358979 * f
    # theta = b / (a21 ... ): (jw)^2 x = a21 x + a22 jw x + b  =>  x = b / (-w^2 - a21 - j a22 w)
    re = -w * w - a21; im = -a22 * w; d = re * re + im * im
    xr = b * re / d; xi = -b * im / d
    printf "%.15g %.15g\n", sqrt (xr * xr + xi * xi), atan2 (xi, xr) * 45 / atan2 (1, 1) }'
}

SETS='
--mu-m 1
--mu-m 3 --op-fl 0.2 --eta-p 5
--drive cocontract --mu-m 0.5 --op-ext 0.3
--drive flexor --amplitude 0.3 --inertia 0.02
'
while read -r set; do
  [ -n "$set" ] || continue
  run aj-linear $set --export ss
  ok $status "--export ss $set"
  cp "$TMP/out" "$TMP/ss"
  run aj-linear $set
  cp "$TMP/out" "$TMP/lin"
  J=$(sed -n 's/^# inertia = //p' "$TMP/lin")
  A=$(matrix "$TMP/ss" A | tr '\n' ' ')
  B=$(matrix "$TMP/ss" B | tr '\n' ' ')
  C=$(matrix "$TMP/ss" C | tr '\n' ' ')
  D=$(matrix "$TMP/ss" D | tr '\n' ' ')
  k=$(key "$TMP/lin" k) c=$(key "$TMP/lin" c)
  ok $(echo "$A|$B|$C|$D" | awk -F'|' -v k="$k" -v c="$c" -v J="$J" -v bf="$(key "$TMP/lin" b_fl)" \
       -v be="$(key "$TMP/lin" b_ext)" -v bd="$(key "$TMP/lin" b_drive)" '
       function near(x, y) { d = x - y; if (d < 0) d = -d; m = y < 0 ? -y : y; return d <= 1e-10 * (m > 1 ? m : 1) }
       { split ($1, A, " "); split ($2, B, " "); split ($3, C, " "); split ($4, D, " ")
         exit !(A[1] == 0 && A[2] == 1 && near(A[3], -k / J) && near(A[4], -c / J) &&
                B[1] == 0 && B[2] == 0 && B[3] == 0 && near(B[4], bf / J) && near(B[5], be / J) &&
                near(B[6], bd / J) && C[1] == 1 && C[2] == 0 && D[1] == 0 && D[2] == 0 && D[3] == 0) }'; echo $?) \
    "$set: A = [0 1; -k/J -c/J], B = [0 0 0; b_fl/J b_ext/J b_drive/J], C = [1 0], D = 0"
  bad=0
  for input in fl ext drive; do   # B's columns in that order
    case $input in fl) n=1 ;; ext) n=2 ;; drive) n=3 ;; esac
    "$BIN/aj-bode" $set --input $input --fmin 0.1 --fmax 100 --points 7 > "$TMP/bode" 2> /dev/null
    grep -v '^#' "$TMP/bode" > "$TMP/bode.data"
    while read -r f mag db ph rest; do
      got=$(ss_bode "$TMP/ss" $n "$f")
      echo "$got $mag $ph" | awk '{ dm = $1 - $3; if (dm < 0) dm = -dm
        dp = ($2 - $4) % 360; if (dp > 180) dp -= 360; if (dp < -180) dp += 360; if (dp < 0) dp = -dp
        exit !(dm <= 1e-6 * $3 && dp <= 1e-4) }' || { bad=1; diag "$set $input f=$f: ss $got, aj-bode $mag $ph"; }
    done < "$TMP/bode.data"
  done
  # aj-bode's DFT of the sampled drive aliases by ~5e-7 relative (2048 samples)
  ok $bad "$set: the exported model's Bode data equal aj-bode's (drive, fl, ext; 1e-6)"
done <<EOF2
$SETS
EOF2

# Octave: the script itself, in the control package.
if command -v octave-cli > /dev/null && octave-cli --eval 'pkg load control' > /dev/null 2>&1; then
  for set in "--mu-m 1" "--mu-m 3 --op-fl 0.2 --eta-p 5"; do
    "$BIN/aj-linear" $set --export octave > "$TMP/model.m"
    "$BIN/aj-bode" $set --fmin 0.1 --fmax 100 --points 5 | grep -v '^#' > "$TMP/bode"
    freqs=$(awk '{ printf "%s ", $1 }' "$TMP/bode")
    (cd "$TMP" && octave-cli --no-gui --eval "model; f = [$freqs]; [m, p] = bode (sys(1, 3), 2 * pi * f); printf ('%.15g %.15g\n', [squeeze(m)(:)'; squeeze(p)(:)'])") \
      > "$TMP/oct" 2> "$TMP/err"
    paste "$TMP/oct" "$TMP/bode" | awk '{ dm = $1 - $4; if (dm < 0) dm = -dm
        dp = ($2 - $6) % 360; if (dp > 180) dp -= 360; if (dp < -180) dp += 360; if (dp < 0) dp = -dp
        if (!(dm <= 1e-6 * $4 && dp <= 1e-4)) bad = 1; n++ } END { exit bad || n != 5 }'
    ok $? "octave: the exported script's bode (sys(1,3)) equals aj-bode's ($set)"
  done
else
  skip "octave: the exported script's Bode data" "octave-cli with the control package is not installed"
  skip "octave: the exported script's Bode data (asymmetric)" "octave-cli with the control package is not installed"
fi

# Python: the script parses; with python-control installed, it runs.
"$BIN/aj-linear" --export python > "$TMP/model.py"
if command -v python3 > /dev/null; then
  python3 -c "import ast, sys; ast.parse(open(sys.argv[1]).read())" "$TMP/model.py"
  ok $? "python: the exported script is valid Python"
  if python3 -c "import control" 2> /dev/null; then
    python3 -c "exec(open('$TMP/model.py').read()); import numpy as np; print(abs(sys.dcgain()[0][2]) if np.ndim(sys.dcgain()) else sys.dcgain())" > "$TMP/py"
    close "$(cat "$TMP/py")" "$("$BIN/aj-linear" | key /dev/stdin dc_gain)" 1e-9
    ok $? "python-control: the drive's DC gain equals dc_gain"
  else
    skip "python-control: the exported script runs" "python3-control is not installed"
  fi
else
  skip "python: the exported script parses" "no python3"
fi

# New keys: the same quantities in the other units.
run aj-linear --mu-m 2 --eta-p 3
cp "$TMP/out" "$TMP/lin"
for pair in "fn wn 0.159154943091895" "mag_deg mag 57.2957795130823" \
            "dc_gain_deg dc_gain 57.2957795130823" "resonance_peak_deg resonance_peak 57.2957795130823"; do
  set -- $pair
  close "$(key "$TMP/lin" $1)" "$(awk -v v="$(key "$TMP/lin" $2)" -v s=$3 'BEGIN { printf "%.15g", v * s }')" 1e-11
  ok $? "$1 = $2 x $3"
done
grep '^# units: ' "$TMP/lin" | tr ' ' '\n' | sed -n 's/=.*//p' | sort > "$TMP/unit-keys"
grep -v '^#' "$TMP/lin" | awk '{ print $1 }' | sort > "$TMP/keys"
cmp -s "$TMP/unit-keys" "$TMP/keys"
ok $? "the '# units:' line names every key's unit"
# Step keys against the textbook forms.
z=$(key "$TMP/lin" zeta) wn=$(key "$TMP/lin" wn)
close "$(key "$TMP/lin" overshoot)" "$(awk -v z=$z 'BEGIN { printf "%.15g", 100 * exp (-3.14159265358979 * z / sqrt (1 - z * z)) }')" 1e-9
ok $? "overshoot = 100 exp (-pi zeta / sqrt (1 - zeta^2))"
close "$(key "$TMP/lin" peak_time)" "$(awk -v z=$z -v w=$wn 'BEGIN { printf "%.15g", 3.14159265358979 / (w * sqrt (1 - z * z)) }')" 1e-9
ok $? "peak_time = pi / (wn sqrt (1 - zeta^2))"
run aj-linear --inertia 1e-6
ok $([ "$(key "$TMP/out" peak_time)" = nan ] && [ "$(key "$TMP/out" overshoot)" = 0 ]; echo $?) \
  "overdamped (J = 1e-6, zeta $(key "$TMP/out" zeta)): no peak, no overshoot"
# A critically damped joint's rise and settling times are 3.357908/wn and 5.833922/wn
# (roots of 1 - (1 + x) e^-x = 0.1, 0.9, 0.98): find J with zeta = 1 from k and c.
k=$(key "$TMP/lin" k) c=$(key "$TMP/lin" c)
J=$(awk -v k=$k -v c=$c 'BEGIN { printf "%.17g", c * c / (4 * k) }')
run aj-linear --mu-m 2 --eta-p 3 --inertia "$J"
wn=$(key "$TMP/out" wn)
close "$(key "$TMP/out" rise_time)" "$(awk -v w=$wn 'BEGIN { printf "%.15g", 3.357908 / w }')" 1e-6 \
  && close "$(key "$TMP/out" settling_time)" "$(awk -v w=$wn 'BEGIN { printf "%.15g", 5.833922 / w }')" 1e-6
ok $? "critically damped: rise 3.357908/wn, settling 5.833922/wn"

# aj-map's linear metrics are aj-linear's keys.
run aj-map --x eta_p:3:3:1 --y mu_m:2:2:1 --metric wn,zeta,dc_gain,bandwidth,resonance_freq,resonance_peak,overshoot,settling_time
grep -v '^#' "$TMP/out" | sed '/^$/d' > "$TMP/row"
bad=0 col=3
for name in wn zeta dc_gain_deg bandwidth resonance_freq resonance_peak_deg overshoot settling_time; do
  close "$(awk -v c=$col '{ print $c }' "$TMP/row")" "$(key "$TMP/lin" $name)" 1e-10 || { bad=1; diag "$name"; }
  col=$((col + 1))
done
ok $bad "aj-map's wn ... settling_time equal aj-linear's keys at the same point"
grep -q '^# eta_p mu_m wn zeta dc_gain_deg bandwidth resonance_freq resonance_peak_deg overshoot settling_time$' "$TMP/out"
ok $? "aj-map names the columns with their units"

run aj-linear --export matlab
ok $(( status != 2 )) "--export with an unknown form exits 2"
run aj-linear --export ss --csv
ok $(( status != 2 )) "--export with --csv exits 2"

done_testing
