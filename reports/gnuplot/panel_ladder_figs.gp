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
# The finest rung beside the start tier's run of the ladder's point (study.toml ladder.start_tier: the same spacing,
# numerics and lattice, another start), when the collect measured it (series_start_<tier>.dat)
unset logscale x
set xrange [*:*] noreverse
dummy = system("rm -f ".ld."/ladder_start.pdf")
ps = system("ls ".ld."/series_start_*.dat 2>/dev/null | head -n 1")
# (a start tier not run has nan peaks in ladder_start.dat; its series file, if any, is of an earlier collect)
st = system("[ -f ".ld."/ladder_start.dat ] && awk '!/^#/ && $4 != \"nan\" {printf \"%g %g\", $1, $2 * 1e3 - 1; exit}' ".ld."/ladder_start.dat")
if (ps ne "" && st ne "") {
  tname = system("basename ".ps." .dat | sed 's/^series_start_//'")
  lpt = system("awk 'NR == 1 {for (i = 1; i < NF; i++) if ($i == \"point\") {print $(i + 1); exit}}' ".ld."/ladder.dat")
  rs = ld.'/series_dx'.sprintf("%g", real(word(st, 1))*1e3).'mm.dat'
  if (system("[ -f ".rs." ] && echo 1 || echo 0") eq "1") {
    set output ld.'/ladder_start.pdf'
    set title sprintf("%s at dx = %g mm: the ladder's start against the %s tier's", lpt, real(word(st, 1))*1e3, tname) noenhanced
    set xlabel "t on the paper's clock [ms]"
    set ylabel "probe pressure [MPa]"
    if (word(st, 2) ne "nan") { set xrange [real(word(st, 2)):*] }
    np = system("awk 'NR == 2 {print NF - 1; exit}' ".rs)
    n1 = system("awk 'NR == 2 {s = $3; sub(/^p_/, \"\", s); sub(/\\[.*/, \"\", s); print s; exit}' ".rs)
    nl = system("awk 'NR == 2 {s = $NF; sub(/^p_/, \"\", s); sub(/\\[.*/, \"\", s); print s; exit}' ".rs)
    plot rs u ($1*1e3):($2/1e6) w l ls 1 t n1.', ladder start' noenhanced, \
         ps u ($1*1e3):($2/1e6) w l ls 2 t n1.', '.tname.' start' noenhanced, \
         rs u ($1*1e3):(column(int(np))/1e6) w l ls 3 dt 2 t nl.', ladder start' noenhanced, \
         ps u ($1*1e3):(column(int(np))/1e6) w l ls 5 dt 2 t nl.', '.tname.' start' noenhanced
  }
}
