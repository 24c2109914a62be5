# reports/gnuplot/lng_panel.gp: LNG insulation-panel study figures (panel_common.gp)
base = 'U5.5_d4'
load 'reports/gnuplot/panel_common.gp'
