# reports/gnuplot/long_run.gp: energy and bottom-pressure drift of the long hydrostatic-tank runs.
load 'reports/gnuplot/style.gp'
set output dir.'/history.pdf'
set multiplot layout 2,1
set xlabel "t [s]"
set ylabel "(E - E_0) / (M g H / 2) [-]"
set key top left
plot dir.'/history_paper.dat' u 2:3 w l ls 2 t 'paper scheme (stops at 7 s)', \
     dir.'/history_well_balanced.dat' u 2:3 w l ls 1 t 'u\_star\_dp = "hydrostatic" (default)', \
     dir.'/history_renormalised.dat' u 2:3 w l ls 3 t 'u\_star\_dp = "renormalised"'
set ylabel "p_{bottom} / p_{bottom}(0.3 s) [-]"
plot dir.'/history_paper.dat' u 2:4 w l ls 2 t 'paper scheme', \
     dir.'/history_well_balanced.dat' u 2:4 w l ls 1 t 'hydrostatic', \
     dir.'/history_renormalised.dat' u 2:4 w l ls 3 t 'renormalised'
unset multiplot
