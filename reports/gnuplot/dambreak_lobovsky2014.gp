# reports/gnuplot/dambreak_lobovsky2014.gp: impact pressure at sensor 1, simulation vs Lobovsky et al. 2014.
# Data (slamsph validate-case): sim_sensor1.dat (T, P; nan = no data), sim_sensor1_average.dat (box average),
# exp_sensor1.dat (digitised experiment). Writes pressure.pdf (whole run) and pressure_impact.pdf (zoom).
load 'reports/gnuplot/style.gp'
set xlabel "T = t (g/H)^{1/2}"
set ylabel "P = p / ({/Symbol r} g H)"
set key top right
set output dir.'/pressure.pdf'
set xrange [0:*]
set yrange [-0.5:*]
plot dir.'/sim_sensor1.dat' u 1:2 w l ls 1 lw 0.6 t 'slamsph, 10 kHz samples', \
     dir.'/sim_sensor1_average.dat' u 1:2 w l ls 3 t 'slamsph, averaged over {/Symbol D}T = 0.05', \
     dir.'/exp_sensor1.dat' u 1:2 w lp ls 2 t 'Lobovsky et al. 2014, sensor 1'
set output dir.'/pressure_impact.pdf'
set xrange [2.0:4.0]
set yrange [-0.5:6]
set label 1 'raw samples above 6 clipped (see metrics table)' at graph 0.98, graph 0.6 right font ",7"
replot
# with and without shifting
if (system('test -f '.dir.'/sim_sensor1_noshift.dat && echo y') eq 'y') {
  set output dir.'/pressure_shifting.pdf'
  unset label 1
  set xrange [2.0:4.0]
  set yrange [-0.5:6]
  plot dir.'/sim_sensor1.dat' u 1:2 w l ls 1 lw 0.6 t 'multiphase shifting (the case)', \
       dir.'/sim_sensor1_noshift.dat' u 1:2 w l ls 5 lw 0.6 t 'no shifting', \
       dir.'/exp_sensor1.dat' u 1:2 w lp ls 2 t 'Lobovsky et al. 2014, sensor 1'
}
