# frc.gp: a branch diagram from the files examples/frc.sh writes:
#   gnuplot -e "dir='out'; outfile='out/frc.png'" examples/frc.gp
# frc.dat is aj-sweep --continue (a block a branch; columns 1 freq, 2
# p2p_deg, 3 bias_deg, 21 branch, 22 stable, 23 event); sweep-up.dat and
# sweep-down.dat are aj-sweep --sweep up and down (1 freq, 2 p2p_deg,
# 3 bias_deg).
if (!exists("dir")) dir = '.'
if (exists("outfile")) {
  set terminal pngcairo size 1100,850 enhanced font ",10"
  set output outfile
}
frc = dir.'/frc.dat'
up = dir.'/sweep-up.dat'
down = dir.'/sweep-down.dat'
stable(y) = column(22) == 1 ? y : 1/0
unstable(y) = column(22) == 0 ? y : 1/0
event(y) = strcol(23) ne "-" ? y : 1/0
is(e, y) = strcol(23) eq e ? y : 1/0
set multiplot layout 2,1 title "Branches of periodic orbits, default joint, a = 1: stable (solid), unstable (dashed), a slow sweep up and down (points)"
set logscale x
set xrange [1:40]
set grid xtics ytics mxtics
set key top left
set lmargin 10
set ylabel "peak-to-peak  [deg]"
unset xlabel
plot frc u 1:(stable($2)) w l lw 2 lc rgb "#1f77b4" t "stable", \
     frc u 1:(unstable($2)) w l lw 1.5 dt 2 lc rgb "#1f77b4" t "unstable", \
     up u 1:2 w p pt 6 ps 0.7 lc rgb "#d62728" t "sweep up", \
     down u 1:2 w p pt 2 ps 0.7 lc rgb "#2ca02c" t "sweep down", \
     frc u 1:(event($2)) w p pt 7 ps 1.3 lc rgb "black" notitle, \
     frc u 1:(is("LP", $2)):23 w labels offset 2,0.8 notitle, \
     frc u 1:(is("BP", $2)):23 w labels offset 2,0.8 notitle, \
     frc u 1:(is("PD", $2)):23 w labels offset -2.5,-1 notitle, \
     frc u 1:(is("NS", $2)):23 w labels offset 2,-1 notitle
set ylabel "bias (mean - theta_{rest})  [deg]"
set xlabel "f  [cycles per unit time]"
plot frc u 1:(stable($3)) w l lw 2 lc rgb "#1f77b4" t "stable", \
     frc u 1:(unstable($3)) w l lw 1.5 dt 2 lc rgb "#1f77b4" t "unstable", \
     up u 1:3 w p pt 6 ps 0.7 lc rgb "#d62728" t "sweep up", \
     down u 1:3 w p pt 2 ps 0.7 lc rgb "#2ca02c" t "sweep down", \
     frc u 1:(event($3)) w p pt 7 ps 1.3 lc rgb "black" notitle, \
     frc u 1:(is("LP", $3)):23 w labels offset 2,0.8 notitle, \
     frc u 1:(is("BP", $3)):23 w labels offset 2,0.8 notitle, \
     frc u 1:(is("PD", $3)):23 w labels offset -2.5,-1 notitle, \
     frc u 1:(is("NS", $3)):23 w labels offset 2,-1 notitle
unset multiplot
if (!exists("outfile")) pause -1 "press return"
