# reports/gnuplot/free_surface.gp: the detected free surface on the 2D shapes (jittered lattice).
load 'reports/gnuplot/style.gp'
set size ratio -1
set xlabel "x [mm]"
set ylabel "y [mm]"
set key outside right
do for [shape in "square circle tank"] {
  set output dir.'/'.shape.'.pdf'
  f = dir.'/shape_'.shape.'_eps0.1.dat'
  plot f u ($3==0 ? 1e3*$1 : 1/0):(1e3*$2) w p pt 7 ps 0.25 lc rgb '#b0b0b0' t 'interior', \
       f u ($3==3 ? 1e3*$1 : 1/0):(1e3*$2) w p pt 7 ps 0.25 lc rgb '#6baed6' t 'near surface (3h)', \
       f u ($3==1 ? 1e3*$1 : 1/0):(1e3*$2) w p pt 7 ps 0.4 lc rgb '#d62728' t 'free surface', \
       f u ($3==1 ? 1e3*$1 : 1/0):(1e3*$2):(1.5*$5):(1.5*$6) w vectors nohead lc rgb '#d62728' t 'normal (1.5 mm)', \
       f u ($3==2 ? 1e3*$1 : 1/0):(1e3*$2) w p pt 6 ps 0.8 lc rgb '#000000' t 'splash', \
       f u (($4==1 && $3!=1 && $3!=2) ? 1e3*$1 : 1/0):(1e3*$2) w p pt 4 ps 0.8 lc rgb '#ff7f0e' t 'missed'
}
