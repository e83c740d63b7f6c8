# Learned reading of a contact after a stop: moving or still (engine/supervisor/contact.py).
# Trained on: cellsup campaign --mix examples/mixes/moving-and-still.yaml: --runs 500 --seed 7000, --runs 500 --seed 8000, --runs 400 --seed 9000
# Each rule: the features' intervals [lo, hi[ (null: unbounded) => the reading.
features: [operation, force, stop_force, change, trend, axis_cos, push_kept, turn_cos, lateral_share, onset_cos, peak_cos,
  rise, probe_first, probe_kept, probe_follow, probe_mid, probe_hold, probe_peak]
rules:
- if:
    onset_cos: [null, 0.6363636363636365]
    lateral_share: [null, 0.5784]
    peak_cos: [null, 0.5555555555555556]
    operation: [null, 0.5]
    axis_cos: [null, -0.6148]
  then: still
  support: 10
  error: 0.1
- if:
    onset_cos: [null, 0.6363636363636365]
    lateral_share: [null, 0.5784]
    peak_cos: [null, 0.5555555555555556]
    operation: [null, 0.5]
    axis_cos: [-0.6148, null]
  then: moving
  support: 4
  error: 0.0
- if:
    onset_cos: [null, 0.6363636363636365]
    lateral_share: [null, 0.5784]
    peak_cos: [null, 0.5555555555555556]
    operation: [0.5, null]
    change: [null, -0.66825]
    stop_force: [null, 138.14499999999998]
  then: moving
  support: 23
  error: 0.0
- if:
    onset_cos: [null, 0.6363636363636365]
    lateral_share: [null, 0.5784]
    peak_cos: [null, 0.5555555555555556]
    operation: [0.5, null]
    change: [null, -0.66825]
    stop_force: [138.14499999999998, null]
  then: moving
  support: 5
  error: 0.4
- if:
    onset_cos: [null, 0.6363636363636365]
    lateral_share: [null, 0.5784]
    peak_cos: [null, 0.5555555555555556]
    operation: [0.5, null]
    change: [-0.66825, null]
  then: moving
  support: 90
  error: 0.0
- if:
    onset_cos: [null, 0.6363636363636365]
    lateral_share: [null, 0.5784]
    peak_cos: [0.5555555555555556, null]
    probe_kept: [null, 0.16857142857142857]
    rise: [null, 70.67571428571428]
    turn_cos: [null, 0.08250000000000002]
  then: still
  support: 7
  error: 0.0
- if:
    onset_cos: [null, 0.6363636363636365]
    lateral_share: [null, 0.5784]
    peak_cos: [0.5555555555555556, null]
    probe_kept: [null, 0.16857142857142857]
    rise: [null, 37.269999999999996]
    turn_cos: [0.08250000000000002, null]
    probe_first: [null, 77.696]
  then: moving
  support: 9
  error: 0.2222
- if:
    onset_cos: [null, 0.6363636363636365]
    lateral_share: [null, 0.5784]
    peak_cos: [0.5555555555555556, null]
    probe_kept: [null, 0.16857142857142857]
    rise: [null, 37.269999999999996]
    turn_cos: [0.08250000000000002, null]
    probe_first: [77.696, null]
  then: still
  support: 2
  error: 0.0
- if:
    onset_cos: [null, 0.6363636363636365]
    lateral_share: [null, 0.5784]
    peak_cos: [0.5555555555555556, null]
    probe_kept: [null, 0.16857142857142857]
    rise: [37.269999999999996, 70.67571428571428]
    turn_cos: [0.08250000000000002, null]
  then: still
  support: 7
  error: 0.0
- if:
    onset_cos: [null, 0.6363636363636365]
    lateral_share: [null, 0.13899999999999998]
    peak_cos: [0.5555555555555556, null]
    probe_kept: [null, 0.16857142857142857]
    rise: [70.67571428571428, null]
  then: still
  support: 2
  error: 0.0
- if:
    onset_cos: [null, 0.6363636363636365]
    lateral_share: [0.13899999999999998, 0.5784]
    peak_cos: [0.5555555555555556, null]
    probe_kept: [null, 0.16857142857142857]
    rise: [70.67571428571428, null]
    axis_cos: [null, 0.8278]
  then: moving
  support: 2
  error: 0.5
- if:
    onset_cos: [null, 0.6363636363636365]
    lateral_share: [0.13899999999999998, 0.5784]
    peak_cos: [0.5555555555555556, null]
    probe_kept: [null, 0.16857142857142857]
    rise: [70.67571428571428, null]
    axis_cos: [0.8278, null]
  then: moving
  support: 11
  error: 0.0
- if:
    onset_cos: [null, 0.6363636363636365]
    lateral_share: [null, 0.5784]
    peak_cos: [0.5555555555555556, null]
    probe_kept: [0.16857142857142857, null]
  then: moving
  support: 18
  error: 0.0
- if:
    onset_cos: [null, 0.6363636363636365]
    lateral_share: [0.5784, null]
    axis_cos: [null, 0.013499999999999956]
  then: moving
  support: 214
  error: 0.0
- if:
    onset_cos: [null, 0.6363636363636365]
    lateral_share: [0.5784, null]
    axis_cos: [0.013499999999999956, 0.24025000000000002]
    change: [null, 0.1845]
    probe_kept: [null, 0.20683333333333334]
  then: still
  support: 2
  error: 0.0
- if:
    onset_cos: [null, 0.6363636363636365]
    lateral_share: [0.5784, null]
    axis_cos: [0.24025000000000002, null]
    change: [null, 0.1845]
    probe_kept: [null, 0.20683333333333334]
  then: moving
  support: 3
  error: 0.0
- if:
    onset_cos: [null, 0.6363636363636365]
    lateral_share: [0.5784, null]
    axis_cos: [0.013499999999999956, null]
    change: [null, 0.1845]
    probe_kept: [0.20683333333333334, null]
  then: moving
  support: 20
  error: 0.0
- if:
    onset_cos: [null, 0.6363636363636365]
    lateral_share: [0.5784, null]
    axis_cos: [0.013499999999999956, null]
    change: [0.1845, null]
  then: moving
  support: 47
  error: 0.0
- if:
    onset_cos: [0.6363636363636365, 0.9853333333333333]
    lateral_share: [null, 0.17245454545454547]
    probe_follow: [null, 0.8]
  then: still
  support: 20
  error: 0.35
- if:
    onset_cos: [0.9853333333333333, 0.9906666666666667]
    lateral_share: [null, 0.12766666666666668]
    probe_follow: [null, 0.8]
    operation: [null, 0.5]
  then: still
  support: 1
  error: 0.0
- if:
    onset_cos: [0.9853333333333333, 0.9906666666666667]
    lateral_share: [0.12766666666666668, 0.17245454545454547]
    probe_follow: [null, 0.8]
    operation: [null, 0.5]
  then: moving
  support: 2
  error: 0.0
- if:
    onset_cos: [0.9853333333333333, 0.9906666666666667]
    lateral_share: [null, 0.17245454545454547]
    probe_follow: [null, 0.8]
    operation: [0.5, null]
  then: still
  support: 5
  error: 0.0
- if:
    onset_cos: [0.9906666666666667, null]
    lateral_share: [null, 0.17245454545454547]
    probe_follow: [null, 0.8]
  then: still
  support: 216
  error: 0.0
- if:
    onset_cos: [0.6363636363636365, null]
    lateral_share: [null, 0.17245454545454547]
    probe_follow: [0.8, null]
    operation: [null, 0.5]
  then: still
  support: 5
  error: 0.0
- if:
    onset_cos: [0.6363636363636365, null]
    lateral_share: [null, 0.17245454545454547]
    probe_follow: [0.8, null]
    operation: [0.5, null]
  then: moving
  support: 15
  error: 0.1333
- if:
    onset_cos: [0.6363636363636365, null]
    lateral_share: [0.17245454545454547, null]
    change: [null, 0.25910000000000005]
    probe_hold: [null, 0.47433333333333333]
    probe_mid: [null, 0.11555555555555555]
    rise: [null, 161.50875]
    turn_cos: [null, 0.7202857142857142]
  then: moving
  support: 5
  error: 0.0
- if:
    onset_cos: [0.6363636363636365, null]
    lateral_share: [0.17245454545454547, null]
    change: [null, 0.25910000000000005]
    probe_hold: [null, 0.47433333333333333]
    probe_mid: [null, 0.11555555555555555]
    rise: [null, 161.50875]
    turn_cos: [0.7202857142857142, null]
    probe_follow: [null, 0.21428571428571427]
    operation: [null, 1.5]
    axis_cos: [null, 0.10620000000000003]
  then: still
  support: 1
  error: 0.0
- if:
    onset_cos: [0.6363636363636365, null]
    lateral_share: [0.17245454545454547, null]
    change: [null, 0.25910000000000005]
    probe_hold: [null, 0.47433333333333333]
    probe_mid: [null, 0.11555555555555555]
    rise: [null, 161.50875]
    turn_cos: [0.7202857142857142, null]
    probe_follow: [null, 0.21428571428571427]
    operation: [null, 1.5]
    axis_cos: [0.10620000000000003, null]
  then: moving
  support: 10
  error: 0.0
- if:
    onset_cos: [0.6363636363636365, null]
    lateral_share: [0.17245454545454547, null]
    change: [null, 0.25910000000000005]
    probe_hold: [null, 0.47433333333333333]
    probe_mid: [null, 0.11555555555555555]
    rise: [null, 161.50875]
    turn_cos: [0.7202857142857142, null]
    probe_follow: [null, 0.21428571428571427]
    operation: [1.5, null]
    axis_cos: [null, 0.9444]
  then: moving
  support: 2
  error: 0.0
- if:
    onset_cos: [0.6363636363636365, null]
    lateral_share: [0.17245454545454547, null]
    change: [null, 0.25910000000000005]
    probe_hold: [null, 0.47433333333333333]
    probe_mid: [null, 0.11555555555555555]
    rise: [null, 161.50875]
    turn_cos: [0.7202857142857142, null]
    probe_follow: [null, 0.21428571428571427]
    operation: [1.5, null]
    axis_cos: [0.9444, null]
  then: still
  support: 14
  error: 0.0
- if:
    onset_cos: [0.6363636363636365, null]
    lateral_share: [0.17245454545454547, null]
    change: [null, 0.25910000000000005]
    probe_hold: [null, 0.47433333333333333]
    probe_mid: [null, 0.11555555555555555]
    rise: [null, 161.50875]
    turn_cos: [0.7202857142857142, null]
    probe_follow: [0.21428571428571427, null]
    trend: [null, 0.3030000000000001]
    probe_peak: [null, 1.1626666666666667]
  then: still
  support: 21
  error: 0.0
- if:
    onset_cos: [0.6363636363636365, null]
    lateral_share: [0.17245454545454547, null]
    change: [null, 0.25910000000000005]
    probe_hold: [null, 0.47433333333333333]
    probe_mid: [null, 0.11555555555555555]
    rise: [null, 161.50875]
    turn_cos: [0.7202857142857142, null]
    probe_follow: [0.21428571428571427, null]
    trend: [null, 0.3030000000000001]
    probe_peak: [1.1626666666666667, null]
    force: [null, 128.37333333333333]
  then: moving
  support: 1
  error: 0.0
- if:
    onset_cos: [0.6363636363636365, null]
    lateral_share: [0.17245454545454547, null]
    change: [null, 0.25910000000000005]
    probe_hold: [null, 0.47433333333333333]
    probe_mid: [null, 0.11555555555555555]
    rise: [null, 161.50875]
    turn_cos: [0.7202857142857142, null]
    probe_follow: [0.21428571428571427, null]
    trend: [null, 0.3030000000000001]
    probe_peak: [1.1626666666666667, null]
    force: [128.37333333333333, null]
  then: still
  support: 2
  error: 0.0
- if:
    onset_cos: [0.6363636363636365, null]
    lateral_share: [0.17245454545454547, null]
    change: [null, 0.25910000000000005]
    probe_hold: [null, 0.47433333333333333]
    probe_mid: [null, 0.11555555555555555]
    rise: [null, 161.50875]
    turn_cos: [0.7202857142857142, null]
    probe_follow: [0.21428571428571427, null]
    trend: [0.3030000000000001, null]
  then: moving
  support: 1
  error: 0.0
- if:
    onset_cos: [0.6363636363636365, null]
    lateral_share: [0.17245454545454547, null]
    change: [null, 0.25910000000000005]
    probe_hold: [null, 0.47433333333333333]
    probe_mid: [null, 0.11555555555555555]
    rise: [161.50875, null]
    trend: [null, -0.0696]
  then: moving
  support: 4
  error: 0.25
- if:
    onset_cos: [0.6363636363636365, null]
    lateral_share: [0.17245454545454547, null]
    change: [null, 0.25910000000000005]
    probe_hold: [null, 0.47433333333333333]
    probe_mid: [null, 0.11555555555555555]
    rise: [161.50875, null]
    trend: [-0.0696, null]
  then: moving
  support: 11
  error: 0.0
- if:
    onset_cos: [0.6363636363636365, 0.823]
    lateral_share: [0.17245454545454547, null]
    change: [null, 0.25910000000000005]
    probe_hold: [null, 0.47433333333333333]
    probe_mid: [0.11555555555555555, null]
  then: still
  support: 73
  error: 0.0
- if:
    onset_cos: [0.823, null]
    lateral_share: [0.17245454545454547, null]
    change: [null, 0.25910000000000005]
    probe_hold: [null, 0.47433333333333333]
    probe_mid: [0.11555555555555555, null]
    trend: [null, 0.03933333333333333]
    turn_cos: [null, 0.9125]
  then: moving
  support: 1
  error: 0.0
- if:
    onset_cos: [0.823, null]
    lateral_share: [0.17245454545454547, null]
    change: [null, 0.25910000000000005]
    probe_hold: [null, 0.47433333333333333]
    probe_mid: [0.11555555555555555, null]
    trend: [null, 0.03933333333333333]
    turn_cos: [0.9125, null]
  then: still
  support: 17
  error: 0.0
- if:
    onset_cos: [0.823, null]
    lateral_share: [0.17245454545454547, null]
    change: [null, 0.25910000000000005]
    probe_hold: [null, 0.47433333333333333]
    probe_mid: [0.11555555555555555, null]
    trend: [0.03933333333333333, null]
  then: moving
  support: 3
  error: 0.0
- if:
    onset_cos: [0.6363636363636365, null]
    lateral_share: [0.17245454545454547, null]
    change: [null, 0.25910000000000005]
    probe_hold: [0.47433333333333333, null]
    stop_force: [null, 148.36375]
  then: moving
  support: 39
  error: 0.0
- if:
    onset_cos: [0.6363636363636365, null]
    lateral_share: [0.17245454545454547, null]
    change: [null, 0.25910000000000005]
    probe_hold: [0.47433333333333333, null]
    stop_force: [148.36375, null]
    rise: [null, 31.637499999999992]
  then: still
  support: 5
  error: 0.0
- if:
    onset_cos: [0.6363636363636365, null]
    lateral_share: [0.17245454545454547, null]
    change: [null, 0.25910000000000005]
    probe_hold: [0.47433333333333333, null]
    stop_force: [148.36375, null]
    rise: [31.637499999999992, 49.383333333333326]
  then: moving
  support: 1
  error: 0.0
- if:
    onset_cos: [0.6363636363636365, null]
    lateral_share: [0.17245454545454547, 0.8076666666666668]
    change: [null, 0.25910000000000005]
    probe_hold: [0.47433333333333333, null]
    stop_force: [148.36375, null]
    rise: [49.383333333333326, null]
    push_kept: [null, 1.0605]
  then: moving
  support: 13
  error: 0.0
- if:
    onset_cos: [0.6363636363636365, null]
    lateral_share: [0.17245454545454547, 0.8076666666666668]
    change: [null, 0.25910000000000005]
    probe_hold: [0.47433333333333333, null]
    stop_force: [148.36375, null]
    rise: [49.383333333333326, null]
    push_kept: [1.0605, null]
    axis_cos: [null, 0.78]
  then: still
  support: 2
  error: 0.0
- if:
    onset_cos: [0.6363636363636365, null]
    lateral_share: [0.17245454545454547, 0.8076666666666668]
    change: [null, 0.25910000000000005]
    probe_hold: [0.47433333333333333, null]
    stop_force: [148.36375, null]
    rise: [49.383333333333326, null]
    push_kept: [1.0605, null]
    axis_cos: [0.78, null]
  then: moving
  support: 5
  error: 0.0
- if:
    onset_cos: [0.6363636363636365, null]
    lateral_share: [0.8076666666666668, null]
    change: [null, 0.25910000000000005]
    probe_hold: [0.47433333333333333, null]
    stop_force: [148.36375, null]
    rise: [49.383333333333326, null]
  then: still
  support: 2
  error: 0.0
- if:
    onset_cos: [0.6363636363636365, null]
    lateral_share: [0.17245454545454547, null]
    change: [0.25910000000000005, null]
    axis_cos: [null, -0.42700000000000005]
    trend: [null, -0.44899999999999995]
  then: moving
  support: 4
  error: 0.0
- if:
    onset_cos: [0.6363636363636365, null]
    lateral_share: [0.17245454545454547, null]
    change: [0.25910000000000005, null]
    axis_cos: [null, -0.42700000000000005]
    trend: [-0.44899999999999995, null]
  then: still
  support: 1
  error: 0.0
- if:
    onset_cos: [0.6363636363636365, null]
    lateral_share: [0.17245454545454547, null]
    change: [0.25910000000000005, null]
    axis_cos: [-0.42700000000000005, null]
  then: moving
  support: 43
  error: 0.0
trained:
  examples: 1021
  classes: {moving: 606, still: 415}
  accuracy: 0.9843
