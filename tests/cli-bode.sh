# cli-bode.sh: aj-bode against |H(jw)| and arg H(jw) evaluated here with awk
# from k, c, b (asymjoint(7) section 4), phase continuity, grids and columns.
. "$top_srcdir/tests/lib.sh"

# An asymmetric, lightly damped point so every column has something to say.
ARGS="--mu-m 1.7 --eta-p 2.3 --inertia 0.21 --lmin 0.35"
run aj-linear $ARGS
lin="$TMP/lin"; cp "$TMP/out" "$lin"
k=$(key "$lin" k) c=$(key "$lin" c) bfl=$(key "$lin" b_fl) bext=$(key "$lin" b_ext)

for input in fl ext; do
  run aj-bode $ARGS --input $input --fmin 0.01 --fmax 1000 --points 61
  ok $status "--input $input over 0.01..1000"
  b=$bfl; [ $input = ext ] && b=$bext
  awk -v k="$k" -v c="$c" -v b="$b" -v J=0.21 '
    BEGIN { pi = atan2(0, -1); bad = 0; n = 0 }
    /^#/ { next }
    { w = 2 * pi * $1; re = k - J * w * w; im = c * w;
      mag = (b < 0 ? -b : b) / sqrt(re * re + im * im);
      ph = atan2(-b * im, b * re) * 180 / pi;        # arg (b / (re + j im))
      d = ($4 - ph) / 360; d = d - int(d + (d < 0 ? -0.5 : 0.5));
      if (($2 - mag) / mag > 1e-10 || ($2 - mag) / mag < -1e-10) bad++;
      if (d * 360 > 1e-8 || d * 360 < -1e-8) bad++;
      if (n > 0 && ($4 - prev > 90 || prev - $4 > 90)) bad++;   # continuous
      prev = $4; n++ }
    END { exit !(bad == 0 && n == 61) }' "$TMP/out"
  ok $? "--input $input: mag = |H|, phase = arg H (mod 360), continuous"
done
first=$(awk '!/^#/ { print $4; exit }' "$TMP/out")
run aj-bode $ARGS --input fl --fmin 0.01 --fmax 1000 --points 61
firstfl=$(awk '!/^#/ { print $4; exit }' "$TMP/out")
lastfl=$(awk '!/^#/ { p = $4 } END { print p }' "$TMP/out")
close "$firstfl" 180 1e-3; ok $? "flexor phase starts at 180 deg, in (-180, 180] ($firstfl)"
close "$lastfl" 0 0.5; ok $? "and unwinds continuously to 0 deg ($lastfl)"
close "$first" 0 0.01; ok $? "extensor phase starts at 0 deg ($first)"

# --input drive: |theta_1|/a = |b_ext U_ext + b_fl U_fl| / |D| with U from a
# half-wave rectified sine: (b_ext - b_fl) / 2 for the fundamental.
run aj-bode $ARGS --fmin 0.01 --fmax 1000 --points 41
awk -v k="$k" -v c="$c" -v bf="$bfl" -v be="$bext" -v J=0.21 '
  BEGIN { pi = atan2(0, -1); bad = 0 }
  /^#/ { next }
  { w = 2 * pi * $1; re = k - J * w * w; im = c * w;
    mag = (be - bf) / 2 / sqrt(re * re + im * im);
    if (($2 - mag) / mag > 1e-6 || ($2 - mag) / mag < -1e-6) bad++;
    db = 20 * log($2) / log(10); if ($3 - db > 1e-9 || db - $3 > 1e-9) bad++ }
  END { exit bad != 0 }' "$TMP/out"
ok $? "--input drive: mag = (b_ext - b_fl) / 2|D|, mag_db = 20 log10 mag"

# Columns and header: the last comment line names the columns.
run aj-bode --points 5
cols=$(grep '^#' "$TMP/out" | tail -n 1)
[ "$cols" = "# freq mag mag_db phase_deg rho_db regime lin_p2p_deg" ]
ok $? "columns named on the last comment line"
ok $(( $(grep -vc '^#' "$TMP/out") != 5 )) "--points 5: exactly 5 rows (no resonance points added)"
run aj-bode --points 1
ok $(( $(grep -vc '^#' "$TMP/out") != 1 )) "--points 1 without --fmin: one row"

# Automatic range: a decade beyond the poles; the resonance is resolved.
run aj-bode
fmin=$(awk '!/^#/ { print $1; exit }' "$TMP/out")
fmax=$(awk '!/^#/ { p = $1 } END { print p }' "$TMP/out")
# fmin: the magnitude there is within 0.1 % of the DC gain, and only just
# (the range starts on the plateau: a decade below the pole, 2.25, was 1 % off)
dc=$("$BIN/aj-linear" | awk '$1 == "dc_gain" { print $2 }')
mag0=$(awk '!/^#/ { print $2; exit }' "$TMP/out")
awk -v m="$mag0" -v d="$dc" 'BEGIN { r = m / d - 1; if (r < 0) r = -r; exit !(r <= 1.0000001e-3 && r >= 0.999e-3) }'
ok $? "fmin where the magnitude leaves DC by 0.1 % ($fmin, mag $mag0, DC $dc)"
close "$fmin" "$(awk 'BEGIN { k = 2002; c = 3; J = 0.1; a = (c*c - 2*k*J) / (k*k); b = J*J / (k*k)
  g = 1 / (1.001 * 1.001); q = 1 - g; W = (-a - sqrt (a*a - 4*b*q)) / (2*b); printf "%.12g", sqrt (W) / (2 * atan2 (0, -1)) }')" 1e-9
ok $? "fmin from |D(0)|/|D(jw)| = 1.001 solved in closed form"
close "$fmax" "$(awk 'BEGIN { print 141.4920 / (2 * atan2(0, -1)) * 10 }')" 1e-5
ok $? "fmax a decade above"
peak=$(awk '!/^#/ && $2 > m { m = $2 } END { print m }' "$TMP/out")
close "$peak" 1.1846 5e-5; ok $? "the peak 1.1846 is on the grid ($peak)"

# --points 1 is the single frequency --fmin; rho and regime at f = 1.
run aj-bode --points 1 --fmin 1
rows=$(grep -vc '^#' "$TMP/out")
row=$(grep -v '^#' "$TMP/out")
set -- $row
[ "$rows" = 1 ] && [ "$1" = 1 ] && [ "$6" = 1 ]
ok $? "--points 1 --fmin 1: one row, regime I"
close "$5" 0.008 0.07; ok $? "rho at f = 1 is +0.008 dB ($5)"
run aj-bode --points 1 --fmin 1 --eta-p 1e5
set -- $(grep -v '^#' "$TMP/out")
[ "$6" = 3 ]; ok $? "eta_p = 1e5: regime III"

# CSV: same columns, names first.
run aj-bode --points 3 --csv
head -n 1 "$TMP/out" | grep -q '^freq,mag,mag_db,phase_deg,rho_db,regime,lin_p2p_deg$' \
  && [ "$(wc -l < "$TMP/out")" -ge 4 ] && ! grep -q '^#' "$TMP/out"
ok $? "--csv"
done_testing
