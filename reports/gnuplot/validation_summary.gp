# reports/gnuplot/validation_summary.gp: the validation summary, one figure per class of quantity: the measured
# against the reference value of every check with a reference and tolerance, log axes, each point's tolerance band
# as a bar about y = x. Data (slamsph checks-summary --summary-dir): comparisons.dat (class, reference, measured,
# relative tolerance, pass), classes.gp (the class names). Writes summary_<k>.pdf.
load 'reports/gnuplot/style.gp'
load dir.'/classes.gp'
set logscale xy
set xlabel "reference (experiment, paper or theory; the check's units)"
set ylabel "slamsph"
set key top left
do for [k = 0:n_classes - 1] {
  name = value(sprintf("class_%d", k))
  set output dir.sprintf('/summary_%d.pdf', k)
  set title name
  set xrange [*:*]
  set yrange [*:*]
  stats dir.'/comparisons.dat' u ($1 == k ? $2 : NaN):($1 == k ? $3 : NaN) nooutput
  lo = (STATS_min_x < STATS_min_y ? STATS_min_x : STATS_min_y) / 3.0
  hi = (STATS_max_x > STATS_max_y ? STATS_max_x : STATS_max_y) * 3.0
  set xrange [lo:hi]
  set yrange [lo:hi]
  plot x w l ls 9 t 'measured = reference', \
       dir.'/comparisons.dat' u ($1 == k ? $2 : NaN):2:($2 * (1 - $4)):($2 * (1 + $4)) w yerrorbars ls 1 pt -1 t 'tolerance band', \
       dir.'/comparisons.dat' u ($1 == k && $5 == 1 ? $2 : NaN):3 w p ls 3 pt 7 ps 0.8 t 'passes', \
       dir.'/comparisons.dat' u ($1 == k && $5 == 0 ? $2 : NaN):3 w p ls 2 pt 5 ps 0.8 t 'fails'
}
