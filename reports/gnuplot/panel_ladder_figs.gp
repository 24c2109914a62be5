# reports/gnuplot/panel_ladder_figs.gp: figures of dir/ladder (ld), loaded by panel_ladder.gp when ladder.dat exists.
reset
load 'reports/gnuplot/style.gp'
# the rungs run (P1 peak not nan), named as their series files: dx<mm>mm
rungs = system("awk '!/^#/ && $4 != \"nan\" {printf \"dx%gmm \", $1*1e3}' ".ld."/ladder.dat")
set output ld.'/ladder_first_probe.pdf'
set title "resolution ladder: the first probe at every spacing run" noenhanced
set xlabel "t on the paper's clock [ms]"
set ylabel "probe pressure [MPa]"
plot for [k=1:words(rungs)] ld.'/series_'.word(rungs, k).'.dat' u ($1*1e3):($2/1e6) w l ls k t word(rungs, k) noenhanced
set output ld.'/ladder_peaks.pdf'
set title "resolution ladder: probe peaks against the spacing" noenhanced
set xlabel "dx [mm] (finer to the right)"
set ylabel "peak pressure [MPa]"
set logscale x
set xrange [*:*] reverse
names = system("awk '/^# dx/ {for (i = 4; i <= NF; i++) if ($i ~ /_peak\\[Pa\\]$/) {s = $i; sub(/_peak.*/, \"\", s); printf \"%s \", s}}' ".ld."/ladder.dat")
plot for [k=1:words(names)] ld.'/ladder.dat' u ($1*1e3):(column(3+k)/1e6) w lp ls k t word(names, k) noenhanced
