# reports/gnuplot/panel_common.gp: figures of an insulation-panel study (slamsph panel-study --collect).
# Loaded by reports/gnuplot/<case>.gp after setting: base (the base point), dir, sha.
load 'reports/gnuplot/style.gp'
pts = system("awk '!/^#/ {print $1}' ".dir."/events.dat")
probes = system("awk '/^# t/ {for (i = 3; i <= NF; i++) {s = $i; sub(/^p_/, \"\", s); sub(/.Pa.$/, \"\", s); printf \"%s \", s}}' ".dir."/series_".base.".dat")
np = words(probes)
set xlabel "t on the paper's clock [ms]"
set ylabel "probe pressure [MPa]"
# the time plots start 2 ms before the earliest first contact (a paper-tier run starts well before it: 104 mm of fall
# for the LNG panel, 0.56 m for Mark-III); every time when no point has reached the water
t_from = system("awk '!/^#/ && $4 != \"nan\" && (m == \"\" || $4 < m) {m = $4} END {if (m != \"\") printf \"%g\", m * 1e3 - 2}' ".dir."/events.dat")
if (t_from ne "") { set xrange [real(t_from):*] }
# (a collect measures only the points run with the current configuration: the base point's series may be missing)
if (np > 0) {
  set output dir.'/probes_base.pdf'
  set title "point ".base.": every probe" noenhanced
  plot for [k=1:np] dir.'/series_'.base.'.dat' u ($1*1e3):(column(k+1)/1e6) w l ls k t word(probes, k)
}
set output dir.'/first_probe_points.pdf'
set title "probe ".word(probes, 1)." at every study point" noenhanced
plot for [k=1:words(pts)] dir.'/series_'.word(pts, k).'.dat' u ($1*1e3):($2/1e6) w l ls k t word(pts, k) noenhanced
set output dir.'/bubble_area.pdf'
set title "air between the dents (moves with the panel)"
set ylabel "air area [cm^2 per m of span]"
plot for [k=1:words(pts)] dir.'/bubble_'.word(pts, k).'.dat' u ($1*1e3):($2*1e4) w lp ls k t word(pts, k) noenhanced
set output dir.'/bubble_pressure.pdf'
set ylabel "mean air pressure between the dents [kPa]"
plot for [k=1:words(pts)] dir.'/bubble_'.word(pts, k).'.dat' u ($1*1e3):($3/1e3) w lp ls k t word(pts, k) noenhanced
# field pictures of the base point (particles coloured by pressure; dummies grey)
unset key
unset title
set xrange [*:*]
set terminal pdfcairo enhanced color font "Helvetica,9" size 6.5in,2.6in linewidth 1.5
set palette defined (0 "#313695", 0.25 "#74add1", 0.5 "#ffffbf", 0.75 "#f46d43", 1 "#a50026")
set size ratio -1
set xlabel "x [m]"
set ylabel "y [m]"
set cblabel "p [MPa]"
# the window the collect wrote (header line 2: "# window [m]: x X0 X1 y Y0 Y1", slamsph panel_fields.cpp)
do for [k=0:9] {
  f = dir.'/field_'.k.'.dat'
  if (system("[ -f ".f." ] && echo 1 || echo 0") eq "1") {
    tt = system("awk 'NR==1 {for (i = 1; i <= NF; i++) if ($i == \"t_paper\") print $(i+2)}' ".f)
    win = system("awk 'NR==2 && $2 == \"window\" {print $5, $6, $8, $9}' ".f)
    if (words(win) == 4) { set xrange [real(word(win, 1)) : real(word(win, 2))]; set yrange [real(word(win, 3)) : real(word(win, 4))] } else { set autoscale xy }
    set output dir.'/field_'.k.'.pdf'
    set title base." at t = ".tt." s (paper clock)" noenhanced
    plot f u ($4 == 2 ? $1 : NaN):2 w p pt 5 ps 0.25 lc rgb "#999999" notitle, \
         f u ($4 == 1 ? $1 : NaN):2:($3/1e6) w p pt 7 ps 0.25 lc palette notitle, \
         f u ($4 == 0 ? $1 : NaN):2:($3/1e6) w p pt 5 ps 0.25 lc palette notitle
  }
}
