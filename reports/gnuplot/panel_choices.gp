# reports/gnuplot/panel_choices.gp: the sensitivity of a panel study to the open choices (slamsph panel-study
# --choices --collect, which scripts/validate runs into dir/choices). Loaded at the end of reports/gnuplot/<case>.gp;
# the figure is in panel_choices_figs.gp (a load inside braces cannot read style.gp's one-line ifs).
cd_ = dir.'/choices'
load (system("[ -f ".cd_."/choices.dat ] && echo 1 || echo 0") eq "1" ? 'reports/gnuplot/panel_choices_figs.gp' : '/dev/null')
