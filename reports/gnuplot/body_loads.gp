# reports/gnuplot/body_loads.gp: buoyancy histories (2D block, 3D cube) and the 3D 6-DOF momentum test.
load 'reports/gnuplot/style.gp'
set output dir.'/buoyancy.pdf'
set xlabel "t [s]"
set ylabel "F / F_{Archimedes} [-]"
set key bottom right
F2 = 1000*9.81*0.2*0.1
F3 = 1000*9.81*0.16**3
plot dir.'/buoyancy.dat' u 1:($2/F2) w l ls 1 t '2D block: F_y / ({/Symbol r}_0 g A)', \
     dir.'/buoyancy_3d.dat' u 1:($2/F3) w l ls 2 t '3D cube: F_z / ({/Symbol r}_0 g V)', \
     1 w l ls 9 t 'Archimedes'
set output dir.'/momentum_3d.pdf'
set ylabel "drift [-]"
set logscale y
set format y "10^{%L}"
set key top left
pos(e) = e > 0 ? e : 1/0
plot dir.'/momentum_3d_dt.dat'  u 1:(pos($3)) w lp ls 1 t '|{/Symbol D}L| / |{/Symbol D}L_{body}|, {/Symbol D}t', \
     dir.'/momentum_3d_dt2.dat' u 1:(pos($3)) w lp ls 2 t '|{/Symbol D}L| / |{/Symbol D}L_{body}|, {/Symbol D}t/2', \
     dir.'/momentum_3d_dt.dat'  u 1:(pos($2)) w lp ls 3 t '|{/Symbol D}P| / (M|U_0|), {/Symbol D}t', \
     dir.'/momentum_3d_dt2.dat' u 1:(pos($2)) w lp ls 4 t '|{/Symbol D}P| / (M|U_0|), {/Symbol D}t/2'
