# sweep.gp: nonlinear frequency response (points, aj-sweep) over the linear
# prediction (lines, aj-bode), from the files examples/sweep.sh writes:
#   gnuplot -e "dir='out'; outfile='out/sweep.png'" examples/sweep.gp
# Magnitude is amp1 / a in degrees per unit activation; phase in degrees.
if (!exists("dir")) dir = '.'
if (exists("outfile")) {
  set terminal pngcairo size 1100,800 enhanced font ",10"
  set output outfile
}
deg = 180 / pi
set multiplot layout 2,2 title "Nonlinear steady state (points) against the linear prediction (lines), eta_{eff} = 1000"
set logscale x
set format x "10^{%L}"
set autoscale xfix
set grid xtics ytics mxtics
set key bottom left
set lmargin 10
do for [mu in "1 10"] {
  set title sprintf("mu_m = %s", mu)
  set ylabel "amp_1 / a  [deg per unit activation]"
  set logscale y
  set format y "10^{%L}"
  unset xlabel
  plot dir.'/bode-mu'.mu.'.dat' u 1:($2*deg) w l lw 2 lc rgb "#444444" t "linear", \
       dir.'/sweep-mu'.mu.'-a0.05.dat' u 1:($6/0.05) w p pt 7 ps 0.8 lc rgb "#1f77b4" t "a = 0.05", \
       dir.'/sweep-mu'.mu.'-a1.dat' u 1:($6/1) w p pt 6 ps 1.1 lc rgb "#d62728" t "a = 1"
}
do for [mu in "1 10"] {
  set title sprintf("mu_m = %s", mu)
  unset logscale y
  set format y "%g"
  set ylabel "phase_1  [deg]"
  set xlabel "f  [cycles per unit time]"
  plot dir.'/bode-mu'.mu.'.dat' u 1:4 w l lw 2 lc rgb "#444444" t "linear", \
       dir.'/sweep-mu'.mu.'-a0.05.dat' u 1:7 w p pt 7 ps 0.8 lc rgb "#1f77b4" t "a = 0.05", \
       dir.'/sweep-mu'.mu.'-a1.dat' u 1:7 w p pt 6 ps 1.1 lc rgb "#d62728" t "a = 1"
}
unset multiplot
if (!exists("outfile")) pause -1 "press return"
