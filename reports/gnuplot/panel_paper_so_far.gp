# reports/gnuplot/panel_paper_so_far.gp: the figures of panel_common.gp again for the paper tier's points run so
# far, which scripts/validate collects into dir/paper_so_far beside a default-tier run. Loaded at the end of
# reports/gnuplot/<case>.gp (base set); the probe figure shows the base point, or the first point run without it.
so = dir.'/paper_so_far'
so_run = system("[ -f ".so."/events.dat ] && awk '!/^#/ {print $1}' ".so."/events.dat")
if (so_run ne "") {
  reset
  dir = so
  if (system("[ -f ".dir."/series_".base.".dat ] && echo 1 || echo 0") eq "0") { base = word(so_run, 1) }
}
# (a load inside braces cannot read style.gp's one-line ifs)
load (so_run ne "" ? 'reports/gnuplot/panel_common.gp' : '/dev/null')
