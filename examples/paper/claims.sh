#!/bin/sh
# claims.sh: measure each qualitative claim of the paper's Results and
# Discussion in this model, under the default conventions and under the
# printed ones (--geometry printed --gravity printed), and say whether it
# holds.  A claim that does not hold is a finding about the model, not an
# error: the script exits 0 whenever it could measure.
#   examples/paper/claims.sh            (AJ_BIN: the tools' directory)
set -u
bin=${AJ_BIN:+$AJ_BIN/}
tmp=$(mktemp -d "${TMPDIR:-/tmp}/aj-claims.XXXXXX")
trap 'rm -rf "$tmp"' EXIT

key () { awk -v k="$1" '$1 == k { print $2; exit }'; }
verdict () { if [ "$1" = 1 ]; then echo "holds"; else echo "DOES NOT HOLD"; fi; }
# column N of a 1-D aj-map (x then the metrics), one "x value" pair a line
col () { awk -v c="$1" '!/^#/ && NF { print $1, $c }' "$2"; }
# log-interpolated x where the value (column 2) first falls through LEVEL
crossing () { awk -v lv="$1" 'NR > 1 && pv > lv && $2 <= lv && $2 == $2 {
    printf "%.3g", exp(log(px) + (log($1) - log(px)) * (pv - lv) / (pv - $2)); found = 1; exit }
    { px = $1; pv = $2 } END { if (!found) print "none" }'; }
argmax () { awk '$2 == $2 && (n++ == 0 || $2 > m) { m = $2; x = $1 } END { printf "%.3g %.4g", x, m }'; }

report () {
  conv=$1
  shift
  echo "== conventions: $conv"

  # C1: Fig. 2B corners.
  bl=$("${bin}aj-relax" "$@" --eta-p 0.01 --inertia 0.001 2>/dev/null | key damping)
  tr=$("${bin}aj-relax" "$@" --eta-p 1000 --inertia 100 2>/dev/null | key damping)
  ok=0; [ "$bl" = over ] && [ "$tr" = under ] && ok=1
  echo "C1 Fig. 2B: low eta_p, J overdamped; high eta_p, J oscillatory: (0.01, 0.001) $bl, (1000, 100) $tr: $(verdict $ok)"

  # C2, C3: faster relaxation with eta_p and with gamma.
  t=""; for ep in 0.1 1 10 100; do t="$t $("${bin}aj-relax" "$@" --eta-p $ep 2>/dev/null | key tau_relax | awk '{ printf "%.4g", $1 }')"; done
  ok=$(echo $t | awk '{ for (i = 2; i <= NF; i++) if (!($i < $(i-1))) exit 1 }' && echo 1 || echo 0)
  echo "C2 higher eta_p relaxes faster: tau_relax at eta_p 0.1, 1, 10, 100 (J 0.1):$t: $(verdict $ok)"
  t=""; for g in 0.1 1 100; do t="$t $("${bin}aj-relax" "$@" --gamma $g 2>/dev/null | key tau_relax | awk '{ printf "%.4g", $1 }')"; done
  ok=$(echo $t | awk '{ for (i = 2; i <= NF; i++) if (!($i < $(i-1))) exit 1 }' && echo 1 || echo 0)
  echo "C3 higher load gamma relaxes faster: tau_relax at gamma 0.1, 1, 100:$t: $(verdict $ok)"

  # C4: small J, inertia negligible: tau no longer depends on J.
  t3=$("${bin}aj-relax" "$@" --inertia 0.001 2>/dev/null | key tau_relax)
  t4=$("${bin}aj-relax" "$@" --inertia 0.0001 2>/dev/null | key tau_relax)
  ok=$(awk -v a="$t3" -v b="$t4" 'BEGIN { r = a / b; exit !(r > 0.98 && r < 1.02) }' && echo 1 || echo 0)
  echo "C4 small J: inertia negligible, tau_relax set by the passive elements: J 1e-3 $(printf %.4g "$t3"), J 1e-4 $(printf %.4g "$t4"): $(verdict $ok)"

  # C5: the three regimes of Fig. 3B and where their boundaries lie.
  "${bin}aj-map" --quiet "$@" --x eta_a:1:1e4:20 --y eta_p:1e-2:1e3:20 --metric regime -o "$tmp/3b" 2>/dev/null
  counts=$(awk '!/^#/ && NF { n[$3]++ } END { printf "I %d, II %d, III %d", n[1], n[2], n[3] }' "$tmp/3b")
  ok=$(awk '!/^#/ && NF { n[$3]++ } END { exit !(n[1] && n[2] && n[3]) }' "$tmp/3b" && echo 1 || echo 0)
  echo "C5 Fig. 3B shows regimes I, II, III (20 x 20 points: $counts): $(verdict $ok)"
  for ea in 100 1000; do
    "${bin}aj-map" --quiet "$@" --x eta_p:1e-2:1e6:161 --y eta_a:$ea:$ea:1 --metric rho -o "$tmp/b$ea" 2>/dev/null
  done
  b3=$(col 3 "$tmp/b1000" | crossing -3) b20=$(col 3 "$tmp/b1000" | crossing -20)
  b3l=$(col 3 "$tmp/b100" | crossing -3)
  echo "   boundaries at eta_a 1000, f 1: I/II at eta_p = $b3 (-3 dB), II/III at eta_p = $b20 (-20 dB)"
  slope=$(awk -v a="$b3" -v b="$b3l" 'BEGIN { if (a + 0 > 0 && b + 0 > 0) printf "%.2f", log(a / b) / log(10); else print "n/a" }')
  ok=$(awk -v s="$slope" 'BEGIN { exit !(s + 0 > 0.7 && s + 0 < 1.3) }' && echo 1 || echo 0)
  echo "C6 regime II tilts diagonally: the I/II boundary moves one decade in eta_p per decade of eta_a (slope $slope): $(verdict $ok)"

  # C7: Fig. 3C, the same regimes along f.
  "${bin}aj-map" --quiet "$@" --x freq:1e-2:1e3:121 --y eta_a:1000:1000:1 --metric rho,regime -o "$tmp/c" 2>/dev/null
  f3=$(col 3 "$tmp/c" | crossing -3) f20=$(col 3 "$tmp/c" | crossing -20)
  seen=$(awk '!/^#/ && NF { n[$4]++ } END { exit !(n[1] && n[2] && n[3]) }' "$tmp/c" && echo 1 || echo 0)
  echo "C7 Fig. 3C: low f passes, high f stops (eta_a 1000): I/II at f = $f3, II/III at f = $f20: $(verdict $seen)"

  # C8: Fig. 3D, weak dependence for eta_p, f < 1.
  "${bin}aj-map" --quiet "$@" --x eta_p:1e-2:1:9 --y freq:1e-2:1:9 --metric p2p -o "$tmp/d" 2>/dev/null
  var=$(awk '!/^#/ && NF && $3 == $3 { if (n++ == 0 || $3 > mx) mx = $3; if (n == 1 || $3 < mn) mn = $3 }
             END { printf "%.3g", (mx - mn) / mx }' "$tmp/d")
  ok=$(awk -v v="$var" 'BEGIN { exit !(v < 0.1) }' && echo 1 || echo 0)
  echo "C8 Fig. 3D: for eta_p, f < 1 p2p hardly changes (relative spread $var): $(verdict $ok)"

  # C9-C11: asymmetry at fixed capacity.
  "${bin}aj-map" --quiet "$@" --x mu_m:0.1:10:3 --y freq:1:1:1 --eta-eff 1000 --metric p2p,bias,ext,fl -o "$tmp/a" 2>/dev/null
  line=$(awk '!/^#/ && NF { printf "mu_m %g: p2p %.3g bias %+.3g; ", $1, $3, $4 }' "$tmp/a")
  ok=$(awk '!/^#/ && NF { b[$1] = $4 } END { exit !(b[10] > 0 && b[0.1] < 0) }' "$tmp/a" && echo 1 || echo 0)
  echo "C9 mu_m > 1 shifts the range toward extension, mu_m < 1 toward flexion: $line$(verdict $ok)"
  "${bin}aj-map" --quiet "$@" --x mu_m:1:10:3 --y freq:1e-2:10:4 --eta-eff 1000 --metric p2p -o "$tmp/m" 2>/dev/null
  ok=$(awk '!/^#/ && NF && $2 == 1 { p[$1] = $3 } END { exit !(p[1] > p[3.16227766017] && p[3.16227766017] > p[10]) }' "$tmp/m" && echo 1 || echo 0)
  line=$(awk '!/^#/ && NF && $2 == 1 { printf "%.4g ", $3 }' "$tmp/m")
  echo "C10 more asymmetry, less range: p2p at f 1 for mu_m 1, 3.16, 10: $line: $(verdict $ok)"
  ok=$(awk '!/^#/ && NF { if ($1 == 1) s[$2] = $3; if ($1 == 10) a[$2] = $3 }
            END { for (f in s) if (!(s[f] > a[f])) exit 1 }' "$tmp/m" && echo 1 || echo 0)
  line=$(awk '!/^#/ && NF { if ($1 == 1) s[$2] = $3; if ($1 == 10) a[$2] = $3 }
              END { for (f in s) printf "f %g: %.4g vs %.4g; ", f, s[f], a[f] }' "$tmp/m")
  echo "C11 symmetric outperforms mu_m 10 at every frequency: $line$(verdict $ok)"

  # C12, C13: an optimal eta_p for asymmetric joints.
  for g in 1 100; do
    for mu in 1 10; do
      "${bin}aj-map" --quiet "$@" --x eta_p:1e-2:1e3:61 --y mu_m:$mu:$mu:1 --gamma $g --eta-eff 1000 --metric p2p -o "$tmp/o$g-$mu" 2>/dev/null
    done
  done
  set -- $(col 3 "$tmp/o1-10" | argmax)
  ok=$(awk -v x="$1" 'BEGIN { exit !(x >= 1 && x <= 10) }' && echo 1 || echo 0)
  s1=$(col 3 "$tmp/o1-1" | argmax)
  echo "C12 gamma 1: p2p of mu_m 10 peaks at eta_p in [1, 10]: peak at eta_p $1 ($2 deg); mu_m 1 peaks at eta_p ${s1%% *}: $(verdict $ok)"
  set -- $(col 3 "$tmp/o100-10" | argmax)
  low=$(col 3 "$tmp/o100-10" | awk 'NR == 1 { printf "%.4g", $2 }')
  ok=$(awk -v x="$1" -v m="$2" -v l="$low" 'BEGIN { exit !(x >= 1 && x <= 10 && m > 1.05 * l) }' && echo 1 || echo 0)
  echo "C13 gamma 100: the optimum matters more: peak at eta_p $1 ($2 deg) against $low deg at eta_p 0.01: $(verdict $ok)"
  echo
}

report "default (excursion geometry, hanging load)"
report "printed (--geometry printed --gravity printed)" --geometry printed --gravity printed

