# What `seawall validate` needs to know of this validation beyond its case file.
title: Dam break, surge front (Martin & Moyce 1952, n² = 2)
# The primary error: what `seawall sweep` and the report show, the keys of metrics.json that
# hold it, and the key that holds its target.
metric: surge-front error after the best time shift (error_shifted)
error_keys: [error_shifted]
target_key: tolerance_shifted
# The run's resolution: the column's width a over dp (the fill's x extent: the column touches
# the back wall).
resolution: {key: a_over_dp, value: "(fill_x1 - fill_x0) / dp", label: a/dp}
comparisons:
  # The surge front Z = (x_front + dp/2 - x_wall) / a against T = t sqrt(2 g / a): x_front is
  # the `front` gauge (the furthest-downstream particle within 2h of the floor; a row without
  # one is left out), a and the back wall x_wall = fill_x0 come from the initial fill.
  - gauge: front
    column: x_front_m
    time: "t * sqrt(2 * g / (fill_x1 - fill_x0))"
    value: "(v + dp / 2 - fill_x0) / (fill_x1 - fill_x0)"
    references:
      - file: martin_moyce_1952_surge_n2_2_table.csv
        time: T
        value: Z
        label: Martin & Moyce 1952, n² = 2
      - file: koshizuka_oka_1996_surge_pysph.csv
        time: T
        value: Z
        label: Koshizuka & Oka 1996
    # The mean absolute relative error of Z over Martin & Moyce's points with T <= 3, without
    # a time shift and after the best shift in [0, 0.3] (the record delayed).
    figures:
      - {figure: mean_abs_relative, up_to: 3.0, key: error, target_key: tolerance, tolerance: 0.12}
      - figure: mean_abs_relative
        up_to: 3.0
        shift: [0.0, 0.3, 0.005]
        key: error_shifted
        shift_key: best_shift
        target_key: tolerance_shifted
        tolerance: 0.03
    chart:
      file: surge.svg
      title: Dam break surge front
      x: T = t sqrt(2g/a)
      y: Z = z/a
      markers: true
quick:
  set: ["resolution.dp=0.0028575"]   # a/dp = 20, the coarse resolution of the convergence table
  # pass: the quick run must meet its targets; runs: it must run to its end without error
  # (its targets are met only at finer resolutions).
  expect: pass
  checks: the surge front against Martin & Moyce at a/dp = 20
results:
  metrics: metrics_a40.json   # results/metrics_a40.json: the README's status table
