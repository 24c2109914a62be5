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
# The finest rung beside the paper tier's run of the ladder's point (when one is in this build, with the same spacing):
# the same numerics and lattice, the start alone differs (ladder.start_gap against the paper's). Its series is in
# dir/paper_so_far (beside a default-tier report) or in dir itself (a paper-tier report).
unset logscale x
set xrange [*:*] noreverse
dummy = system("rm -f ".ld."/ladder_start.pdf")
lpt = system("awk 'NR == 1 {for (i = 1; i < NF; i++) if ($i == \"point\") {print $(i + 1); exit}}' ".ld."/ladder.dat")
fine = system("awk '!/^#/ && $4 != \"nan\" {d = $1; tc = $2} END {printf \"%g %g\", d, tc}' ".ld."/ladder.dat")
ps_so = dir.'/paper_so_far/series_'.lpt.'.dat'
ps_dir = dir.'/series_'.lpt.'.dat'
ps = system("if [ -f ".ps_so." ]; then echo ".ps_so."; elif grep -qs 'Tier .texttt{paper}' ".dir."/tier.tex && [ -f ".ps_dir." ]; then echo ".ps_dir."; fi")
pdx = (ps ne "") ? system("awk -F'= *' '$1 ~ /^dx *$/ {print $2 + 0; exit}' $(dirname ".ps.")/".lpt."_paper/config.resolved.toml 2>/dev/null") : ""
if (ps ne "" && pdx ne "" && abs(real(pdx) - real(word(fine, 1))) < 1e-9) {
  set output ld.'/ladder_start.pdf'
  set title sprintf("%s at dx = %g mm: the ladder's start against the paper tier's", lpt, real(pdx)*1e3) noenhanced
  set xlabel "t on the paper's clock [ms]"
  set ylabel "probe pressure [MPa]"
  set xrange [real(word(fine, 2))*1e3 - 1:*]
  rs = ld.'/series_dx'.sprintf("%g", real(pdx)*1e3).'mm.dat'
  np = system("awk 'NR == 2 {print NF - 1; exit}' ".rs)
  n1 = system("awk 'NR == 2 {s = $3; sub(/^p_/, \"\", s); sub(/\\[.*/, \"\", s); print s; exit}' ".rs)
  nl = system("awk 'NR == 2 {s = $NF; sub(/^p_/, \"\", s); sub(/\\[.*/, \"\", s); print s; exit}' ".rs)
  plot rs u ($1*1e3):($2/1e6) w l ls 1 t n1.', ladder start' noenhanced, \
       ps u ($1*1e3):($2/1e6) w l ls 2 t n1.', paper start' noenhanced, \
       rs u ($1*1e3):(column(int(np))/1e6) w l ls 3 dt 2 t nl.', ladder start' noenhanced, \
       ps u ($1*1e3):(column(int(np))/1e6) w l ls 5 dt 2 t nl.', paper start' noenhanced
}
