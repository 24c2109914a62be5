# reports/gnuplot/lng_panel.gp: LNG insulation-panel study figures (panel_common.gp), and those of the paper tier run so far
base = 'U5.5_d4'
load 'reports/gnuplot/panel_common.gp'
load 'reports/gnuplot/panel_paper_so_far.gp'
load 'reports/gnuplot/panel_ladder.gp'
