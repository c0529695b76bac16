# What `seawall validate` needs to know of this validation beyond its case file.
title: Dam break on a wall, pressure and water levels (Lobovsky et al. 2014)
metric: "|P1 plateau error| (plateau_error)"
error_keys: [plateau_error]
target_key: tolerance_plateau
resolution: {key: h_over_dp, value: depth / dp, label: H/dp}
# Every record nondimensional: T = t sqrt(g/H), the pressure over rho g H, the water depth over
# H (H the case's fluid.depth, the column's height); a dry sample is zero pressure or depth.
# The targets are P1's, against event 5 ("peak event 5" of the record): the quasi-static
# plateau, the time average of p/(rho g H) over T in [3, 5.5], within 10 %, and the impact
# time, the first T at which p/(rho g H) reaches 0.5, within 5 %. The same figures against
# PySPH's digitized curve, the peaks and the water levels' mean |h/H error| are reported.
comparisons:
  - gauge: P1
    column: p_pa
    dry: zero
    time: &T t * sqrt(g / depth)
    value: &pressure v / (rho0 * g * depth)
    references:
      - {file: lobovsky_2014_H300_pressure_event5_subset.csv, time: t_sqrt_g_over_H, value: P1_z3mm, label: "Lobovsky et al. 2014, event 5"}
      - {file: lobovsky_2014_H300_P1_pysph_digitized.csv, time: t_sqrt_g_over_H, value: p_over_rhogH, label: "Lobovsky et al. 2014, digitized (PySPH)"}
    figures:
      - {figure: mean, window: [3.0, 5.5], key: plateau_error, target_key: tolerance_plateau, tolerance: 0.10}
      - {figure: arrival, threshold: 0.5, relative: true, key: impact_time_error, target_key: tolerance_impact_time, tolerance: 0.05}
      - {figure: mean, window: [3.0, 5.5], against: 1, key: plateau_error_digitized}
      - {figure: arrival, threshold: 0.5, relative: true, against: 1, key: impact_time_error_digitized}
      - {figure: peak, key: P1_peak_error}
    chart: {file: pressure.svg, title: "Lobovsky dam break, downstream wall", x: T = t sqrt(g/H), y: "P1: p/(rho g H)"}
  - gauge: P3
    column: p_pa
    dry: zero
    time: *T
    value: *pressure
    references:
      - {file: lobovsky_2014_H300_pressure_event5_subset.csv, time: t_sqrt_g_over_H, value: P3_z30mm, label: "Lobovsky et al. 2014, event 5"}
      - {file: lobovsky_2014_H300_P3_pysph_digitized.csv, time: t_sqrt_g_over_H, value: p_over_rhogH, label: "Lobovsky et al. 2014, digitized (PySPH)"}
    figures:
      - {figure: mean, window: [3.0, 5.5], key: P3_plateau_error}
      - {figure: peak, key: P3_peak_error}
    chart: {file: pressure.svg, y: "P3: p/(rho g H)"}
  - gauge: P4
    column: p_pa
    dry: zero
    time: *T
    value: *pressure
    references:
      - {file: lobovsky_2014_H300_pressure_event5_subset.csv, time: t_sqrt_g_over_H, value: P4_z80mm, label: "Lobovsky et al. 2014, event 5"}
      - {file: lobovsky_2014_H300_P4_pysph_digitized.csv, time: t_sqrt_g_over_H, value: p_over_rhogH, label: "Lobovsky et al. 2014, digitized (PySPH)"}
    figures:
      - {figure: mean, window: [3.0, 5.5], key: P4_plateau_error}
      - {figure: peak, key: P4_peak_error}
    chart: {file: pressure.svg, y: "P4: p/(rho g H)"}
  # The impact on P1, closer.
  - gauge: P1
    column: p_pa
    dry: zero
    time: *T
    value: *pressure
    references:
      - {file: lobovsky_2014_H300_pressure_event5_subset.csv, time: t_sqrt_g_over_H, value: P1_z3mm, label: "Lobovsky et al. 2014, event 5"}
      - {file: lobovsky_2014_H300_P1_pysph_digitized.csv, time: t_sqrt_g_over_H, value: p_over_rhogH, label: "Lobovsky et al. 2014, digitized (PySPH)"}
    figures: []
    chart: {file: impact.svg, title: "Lobovsky dam break: the impact on P1", x: T = t sqrt(g/H), y: "P1: p/(rho g H)", window: [2.0, 3.5]}
  - gauge: H1
    column: eta_m
    dry: zero
    time: *T
    value: &level (v - tank_y0) / depth
    references:
      - {file: lobovsky_2014_H300_water_levels.csv, time: t_sqrt_g_over_H, value: H1_x300mm, label: Lobovsky et al. 2014}
    figures:
      - {figure: mean_abs, key: H1_mean_abs_error}
    chart: {file: water_levels.svg, title: "Lobovsky dam break: water levels", x: T = t sqrt(g/H), y: "H1: h/H"}
  - gauge: H2
    column: eta_m
    dry: zero
    time: *T
    value: *level
    references:
      - {file: lobovsky_2014_H300_water_levels.csv, time: t_sqrt_g_over_H, value: H2_x865mm, label: Lobovsky et al. 2014}
    figures:
      - {figure: mean_abs, key: H2_mean_abs_error}
    chart: {file: water_levels.svg, y: "H2: h/H"}
  - gauge: H3
    column: eta_m
    dry: zero
    time: *T
    value: *level
    references:
      - {file: lobovsky_2014_H300_water_levels.csv, time: t_sqrt_g_over_H, value: H3_x1114mm, label: Lobovsky et al. 2014}
    figures:
      - {figure: mean_abs, key: H3_mean_abs_error}
    chart: {file: water_levels.svg, y: "H3: h/H"}
  - gauge: H4
    column: eta_m
    dry: zero
    time: *T
    value: *level
    references:
      - {file: lobovsky_2014_H300_water_levels.csv, time: t_sqrt_g_over_H, value: H4_x1362mm, label: Lobovsky et al. 2014}
    figures:
      - {figure: mean_abs, key: H4_mean_abs_error}
    chart: {file: water_levels.svg, y: "H4: h/H"}
quick:
  set: ["resolution.dp=0.01"] # H/dp = 30
  expect: runs
  checks: wall pressure and water levels at H/dp = 30; the pressure targets are not met at this resolution
results:
  metrics: metrics_h60.json
