# reports/gnuplot/style.gp: the shared style of every slamsph figure.
# Callers pass -e "dir='...'; sha='...'" ; each script writes PDFs into dir.
# Usage inside a script:  load 'reports/gnuplot/style.gp'  then  set output dir.'/name.pdf'
if (!exists("sha")) sha = "unknown"
if (!exists("dir")) dir = "."
set terminal pdfcairo enhanced color font "Helvetica,9" size 4.5in,3.0in linewidth 1.5
set grid lc rgb "#dddddd"
set key box opaque samplen 2 spacing 1.1 font ",8"
set style line 1 lc rgb "#1f77b4" lw 1.5 pt 7 ps 0.5
set style line 2 lc rgb "#d62728" lw 1.5 pt 5 ps 0.5
set style line 3 lc rgb "#2ca02c" lw 1.5 pt 9 ps 0.5
set style line 4 lc rgb "#9467bd" lw 1.5 pt 11 ps 0.5
set style line 5 lc rgb "#ff7f0e" lw 1.5 pt 13 ps 0.5
set style line 6 lc rgb "#8c564b" lw 1.5 pt 3 ps 0.5
set style line 7 lc rgb "#e377c2" lw 1.5 pt 1 ps 0.5
set style line 8 lc rgb "#17becf" lw 1.5 pt 2 ps 0.5
set style line 9 lc rgb "black" lw 1 dt 2
set datafile commentschars "#"
# stamp: git sha in the lower-right corner of every figure
stamp_label = "slamsph ".sha
set label 99 stamp_label at screen 0.99, screen 0.015 right font ",6" tc rgb "#888888"
