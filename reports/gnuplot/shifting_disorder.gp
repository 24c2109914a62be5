# reports/gnuplot/shifting_disorder.gp: disorder of the dam break with and without shifting.
load 'reports/gnuplot/style.gp'
set output dir.'/disorder.pdf'
set multiplot layout 1,2
set xlabel "t [s]"
set ylabel "std(div r) over bulk water [-]"
set key top left
set yrange [0:*]
plot dir.'/disorder.dat' u 1:2 w lp ls 9 t 'no shifting', \
     dir.'/disorder.dat' u 1:3 w lp ls 1 t 'multiphase (mass-consistent {/Symbol r})', \
     dir.'/disorder.dat' u 1:4 w lp ls 2 t 'multiphase, density "none"'
set ylabel "RMS h|grad C| over bulk water [-]"
plot dir.'/disorder.dat' u 1:5 w lp ls 9 t 'no shifting', \
     dir.'/disorder.dat' u 1:6 w lp ls 1 t 'multiphase (mass-consistent {/Symbol r})', \
     dir.'/disorder.dat' u 1:7 w lp ls 2 t 'multiphase, density "none"'
unset multiplot
set output dir.'/particles.pdf'
set multiplot layout 3,1
set size ratio -1
set xrange [0.6:1.62]
set yrange [0:0.5]
set cbrange [1.6:2.1]
set palette rgbformulae 33,13,10
set xlabel "x [m]"
set ylabel "y [m]"
set cblabel "div r [-]"
do for [r in "none multiphase multiphase_density_none"] {
  set title "t = 0.8 s, run ".r noenhanced
  plot dir.'/particles_'.r.'_t0.80.dat' u 1:2:5 w p pt 7 ps 0.35 lc palette notitle
}
unset multiplot
