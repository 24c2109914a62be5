# reports/gnuplot/long_run.gp: energy and bottom-pressure drift of the long hydrostatic-tank runs.
load 'reports/gnuplot/style.gp'
set output dir.'/history.pdf'
set multiplot layout 2,1
set xlabel "t [s]"
set ylabel "(E - E_0) / (M g H / 2) [-]"
set key top left
set title "the paper's Eq. 4 (reference) reaches +0.15 at 7 s, off this scale" noenhanced
set yrange [-0.003:0.014]
plot dir.'/history_well_balanced.dat' u 2:3 w l ls 1 t 'default: u\_star\_dp = "hydrostatic", u\_star\_dp\_limit = "dissipative"', \
     dir.'/history_renormalised.dat' u 2:3 w l ls 3 t 'u\_star\_dp = "renormalised" (dissipative)', \
     dir.'/history_well_balanced_unlimited.dat' u 2:3 w l ls 4 t 'reference: "hydrostatic", u\_star\_dp\_limit = "none"'
unset title
set ylabel "p_{bottom} / p_{bottom}(0.3 s) [-]"
set yrange [0.995:1.015]
plot dir.'/history_well_balanced.dat' u 2:4 w l ls 1 t 'default', \
     dir.'/history_renormalised.dat' u 2:4 w l ls 3 t 'renormalised', \
     dir.'/history_well_balanced_unlimited.dat' u 2:4 w l ls 4 t 'reference: limit "none"', \
     dir.'/history_paper.dat' u 2:4 w l ls 2 t "reference: the paper's Eq. 4"
unset multiplot
