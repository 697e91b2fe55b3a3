# frc.gp: a branch diagram from the files examples/frc.sh writes:
#   gnuplot -e "dir='out'; outfile='out/frc.png'" examples/frc.gp
# frc.dat is aj-sweep --continue (a block a branch; columns 1 freq, 2
# p2p_deg, 3 bias_deg, 21 branch, 22 stable, 23 event); sweep-up.dat and
# sweep-down.dat are aj-sweep --sweep up and down (1 freq, 2 p2p_deg,
# 3 bias_deg).  period2 (optional) lists the numbers of frc.dat's branches
# of period-2 orbits (their comments say "period 2T"), e.g. " 5 6 ": drawn
# in their own colour.
if (!exists("dir")) dir = '.'
if (!exists("period2")) period2 = ' '
if (exists("outfile")) {
  set terminal pngcairo size 1300,900 enhanced font ",10"
  set output outfile
}
frc = dir.'/frc.dat'
up = dir.'/sweep-up.dat'
down = dir.'/sweep-down.dat'
# an event's row belongs to both sides: the lines meet there
p2(y, want) = (strstrt(period2, ' '.strcol(21).' ') > 0) == want ? y : 1/0
stable(y) = column(22) == 1 || strcol(23) ne "-" ? y : 1/0
unstable(y) = column(22) == 0 || strcol(23) ne "-" ? y : 1/0
event(y) = strcol(23) ne "-" ? y : 1/0
is(e, y) = strcol(23) eq e ? y : 1/0
set multiplot layout 2,2 title "Branches of periodic orbits, default joint, a = 1: stable (solid), unstable (dashed), a slow sweep up and down (points); below, the band of hysteresis"
set grid xtics ytics mxtics
set key top left
set lmargin 10
# panel (column, label): the whole range in log f, then the band
do for [panel = 1:4] {
  y = panel % 2 == 1 ? 2 : 3
  if (panel <= 2) {
    set logscale x
    set xrange [1:40]
    set xtics auto
    unset xlabel
  } else {
    unset logscale x
    set xrange [12.5:17]
    set xtics 0.5
    set xlabel "f  [cycles per unit time]"
  }
  if (panel == 3) { set key bottom right } else { set key top left }
  if (y == 2) { set ylabel "peak-to-peak  [deg]"; set yrange [0:200] } else { set ylabel "bias (mean - theta_{rest})  [deg]"; set yrange [-50:50] }
  if (panel > 2 && y == 2) { set yrange [40:160] }
  if (panel > 2 && y == 3) { set yrange [-20:20] }
  plot frc u 1:(p2(stable(column(y)), 0)) w l lw 2 lc rgb "#1f77b4" t "stable", \
       frc u 1:(p2(unstable(column(y)), 0)) w l lw 1.5 dt 2 lc rgb "#1f77b4" t "unstable", \
       frc u 1:(p2(stable(column(y)), 1)) w l lw 2 lc rgb "#ff7f0e" t "period 2T, stable", \
       frc u 1:(p2(unstable(column(y)), 1)) w l lw 1.5 dt 2 lc rgb "#ff7f0e" t "period 2T, unstable", \
       up u 1:y w p pt 6 ps 0.7 lc rgb "#d62728" t "sweep up", \
       down u 1:y w p pt 2 ps 0.7 lc rgb "#2ca02c" t "sweep down", \
       frc u 1:(event(column(y))) w p pt 7 ps 1.3 lc rgb "black" notitle, \
       frc u 1:(is("LP", column(y))):23 w labels offset 2,0.8 notitle, \
       frc u 1:(is("BP", column(y))):23 w labels offset 2,0.8 notitle, \
       frc u 1:(is("PD", column(y))):23 w labels offset -2.5,-1 notitle, \
       frc u 1:(is("NS", column(y))):23 w labels offset 2,-1 notitle
}
unset multiplot
if (!exists("outfile")) pause -1 "press return"
