# What `seawall validate` needs to know of this validation beyond its case file.
title: Dam-break surge on a square column, force (Yeh & Petroff)
metric: "|peak force error| (peak_error)"
error_keys: [peak_error]
target_key: tolerance_peak
comparisons:
  # The streamwise force on the column (the case's force gauge `F`) against the digitized
  # record, up to the run's end.
  - gauge: F
    column: fx_n
    references:
      - file: yeh_petroff_3d_force.csv
        time: t [s]
        value: F [N]
        label: experiment (digitized, Raad & Bidoae 2005)
    figures:
      # Judged: the peak force's relative error, and the error of its time [s].
      - {figure: peak, key: peak_error, target_key: tolerance_peak, tolerance: 0.20}
      - {figure: peak_time, key: peak_time_error_s, target_key: tolerance_peak_time_s, tolerance: 0.05}
      # Reported: the mean force after the impact, before the record ends, and the time the
      # surge arrives (the force first reaches 5 N).
      - {figure: mean, window: [0.8, 1.2], key: mean_error}
      - {figure: arrival, threshold: 5.0, key: arrival_error_s}
    chart:
      file: force.svg
      title: "Yeh & Petroff column: streamwise force"
      x: t [s]
      y: F_x [N]
quick:
  # dp = 0.02 m (about 9 000 particles) up to t = 0.6 s, past the peak, with a dry bed (the
  # column alone: one layer of 2 cm would be twice the wet bed's depth).
  set: ["resolution.dp=0.02", "time.end=0.6", "fluid_regions[1]=null"]
  expect: runs
  checks: a fixed body's force gauge in 3D at dp = 0.02 m on a dry bed to t = 0.6 s; the force target is not judged at this resolution
results:
  metrics: metrics_dp01.json
