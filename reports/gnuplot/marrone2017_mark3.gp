# reports/gnuplot/marrone2017_mark3.gp: Mark-III panel figures (panel_common.gp), its open choices (panel_choices.gp), and those of the paper tier run so far
base = 'U6_d4'
load 'reports/gnuplot/panel_common.gp'
load 'reports/gnuplot/panel_choices.gp'
load 'reports/gnuplot/panel_paper_so_far.gp'
