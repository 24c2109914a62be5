# reports/gnuplot/panel_ladder.gp: the resolution ladder of a panel study (slamsph panel-study --ladder --collect,
# which scripts/validate runs into dir/ladder when a rung has run). Loaded at the end of reports/gnuplot/<case>.gp;
# the figures are in panel_ladder_figs.gp (a load inside braces cannot read style.gp's one-line ifs).
ld = dir.'/ladder'
load (system("[ -f ".ld."/ladder.dat ] && echo 1 || echo 0") eq "1" ? 'reports/gnuplot/panel_ladder_figs.gp' : '/dev/null')
