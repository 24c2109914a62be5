# reports/gnuplot/lng_panel.gp: LNG insulation-panel study figures (panel_common.gp), its resolution ladder's
# (panel_ladder.gp), its open choices (panel_choices.gp), and those of the paper tier run so far (last: panel_paper_so_far.gp points dir elsewhere)
base = 'U5.5_d4'
load 'reports/gnuplot/panel_common.gp'
load 'reports/gnuplot/panel_ladder.gp'
load 'reports/gnuplot/panel_choices.gp'
load 'reports/gnuplot/panel_paper_so_far.gp'
