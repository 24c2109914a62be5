# reports/gnuplot/plate_impact.gp: centre pressure of the constant-velocity plate (from contact) vs the piston value.
load 'reports/gnuplot/style.gp'
set output dir.'/pressure.pdf'
set xlabel "t [ms] (the plate starts in contact and moves at U from t = 0)"
set ylabel "p_{centre} / p_{piston} [-]"
set arrow 1 from 0.34, graph 0 to 0.34, graph 1 nohead dt 3 lc rgb "#888888"
set label 1 "l/(2c)" at 0.35, graph 0.9 font ",7"
set yrange [0:1.3]
set key bottom left
plot dir.'/pressure_dx0.005.dat' u ($1*1e3):3 w l ls 1 t 'SPH, dx = 5 mm', \
     dir.'/pressure_dx0.0025.dat' u ($1*1e3):3 w l ls 2 t 'SPH, dx = 2.5 mm', \
     1 w l ls 9 t 'exact Tait piston value 1.030 {/Symbol r}_0c_0U'
