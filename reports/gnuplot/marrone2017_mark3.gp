# reports/gnuplot/marrone2017_mark3.gp: Mark-III panel figures (panel_common.gp)
base = 'U6_d4'
load 'reports/gnuplot/panel_common.gp'
