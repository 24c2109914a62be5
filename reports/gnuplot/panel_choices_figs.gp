# reports/gnuplot/panel_choices_figs.gp: figure of dir/choices (cd_), loaded by panel_choices.gp when choices.dat exists.
reset
load 'reports/gnuplot/style.gp'
# the runs measured (first probe's peak, column 4, not nan), named as their series files
runs = system("awk '!/^#/ && $4 != \"nan\" {printf \"%s \", $1}' ".cd_."/choices.dat")
# from 1 ms before the case file's first contact (column 2, paper clock [s])
t0 = system("awk '!/^#/ && $1 == \"case\" && $2 != \"nan\" {printf \"%g\", $2 * 1e3 - 1}' ".cd_."/choices.dat")
set output cd_.'/choices_first_probe.pdf'
set title "open choices: the first probe with each variant" noenhanced
set xlabel "t on the paper's clock [ms]"
set ylabel "probe pressure [MPa]"
if (t0 ne "") { set xrange [real(t0):*] }
plot for [k=1:words(runs)] cd_.'/series_'.word(runs, k).'.dat' u ($1*1e3):($2/1e6) w l ls k lw (k == 1 ? 2 : 1) t word(runs, k) noenhanced
