# Learned reading of a contact after a stop: moving or still (engine/supervisor/contact.py).
# Trained on: cellsup campaign --runs 500 --mix examples/mixes/moving-and-still.yaml, --seed 7000 and --seed 8000
# Each rule: the features' intervals [lo, hi[ (null: unbounded) => the reading.
features: [operation, force, stop_force, change, trend, axis_cos, push_kept, turn_cos, lateral_share, onset_cos, peak_cos,
  rise, probe_first, probe_kept, probe_follow, probe_mid, probe_hold, probe_peak]
rules:
- if:
    onset_cos: [null, 0.6363636363636365]
    lateral_share: [null, 0.20487499999999992]
    trend: [null, -0.1982857142857143]
    stop_force: [null, 74.51833333333333]
  then: moving
  support: 16
  error: 0.0
- if:
    onset_cos: [null, 0.6363636363636365]
    lateral_share: [null, 0.20487499999999992]
    trend: [null, -0.1982857142857143]
    stop_force: [74.51833333333333, null]
  then: moving
  support: 8
  error: 0.5
- if:
    onset_cos: [null, 0.6363636363636365]
    lateral_share: [null, 0.20487499999999992]
    trend: [-0.1982857142857143, null]
    change: [null, 0.118]
    probe_follow: [null, 0.6532]
  then: still
  support: 9
  error: 0.0
- if:
    onset_cos: [null, 0.6363636363636365]
    lateral_share: [null, 0.20487499999999992]
    trend: [-0.1982857142857143, null]
    change: [null, 0.118]
    probe_follow: [0.6532, null]
    operation: [null, 0.5]
  then: still
  support: 3
  error: 0.0
- if:
    onset_cos: [null, 0.6363636363636365]
    lateral_share: [null, 0.20487499999999992]
    trend: [-0.1982857142857143, null]
    change: [null, 0.118]
    probe_follow: [0.6532, null]
    operation: [0.5, null]
  then: moving
  support: 3
  error: 0.0
- if:
    onset_cos: [null, 0.6363636363636365]
    lateral_share: [null, 0.20487499999999992]
    trend: [-0.1982857142857143, null]
    change: [0.118, null]
  then: moving
  support: 3
  error: 0.0
- if:
    onset_cos: [null, 0.6363636363636365]
    lateral_share: [0.20487499999999992, 0.3810999999999998]
    turn_cos: [null, -0.43166666666666664]
  then: still
  support: 4
  error: 0.25
- if:
    onset_cos: [null, 0.6363636363636365]
    lateral_share: [0.20487499999999992, 0.3810999999999998]
    turn_cos: [-0.43166666666666664, null]
  then: moving
  support: 28
  error: 0.0
- if:
    onset_cos: [null, -0.45599999999999996]
    lateral_share: [0.3810999999999998, null]
    axis_cos: [null, -0.40133333333333343]
    operation: [null, 0.5]
  then: still
  support: 1
  error: 0.0
- if:
    onset_cos: [null, -0.45599999999999996]
    lateral_share: [0.3810999999999998, null]
    axis_cos: [null, -0.40133333333333343]
    operation: [0.5, null]
  then: moving
  support: 20
  error: 0.0
- if:
    onset_cos: [null, -0.45599999999999996]
    lateral_share: [0.3810999999999998, null]
    axis_cos: [-0.40133333333333343, null]
  then: still
  support: 3
  error: 0.3333
- if:
    onset_cos: [-0.45599999999999996, 0.5146666666666666]
    lateral_share: [0.3810999999999998, null]
  then: moving
  support: 226
  error: 0.0
- if:
    onset_cos: [0.5146666666666666, 0.6363636363636365]
    lateral_share: [0.3810999999999998, null]
  then: moving
  support: 6
  error: 0.1667
- if:
    onset_cos: [0.6363636363636365, 0.9853333333333333]
    lateral_share: [null, 0.18920000000000003]
    stop_force: [null, 241.49666666666664]
    turn_cos: [null, 0.9796]
  then: moving
  support: 2
  error: 0.0
- if:
    onset_cos: [0.6363636363636365, 0.9853333333333333]
    lateral_share: [null, 0.18920000000000003]
    stop_force: [null, 241.49666666666664]
    turn_cos: [0.9796, null]
  then: still
  support: 7
  error: 0.1429
- if:
    onset_cos: [0.6363636363636365, 0.9853333333333333]
    lateral_share: [null, 0.18920000000000003]
    stop_force: [241.49666666666664, null]
  then: moving
  support: 9
  error: 0.0
- if:
    onset_cos: [0.9853333333333333, 0.9906666666666667]
    lateral_share: [null, 0.18920000000000003]
    probe_kept: [null, 0.23044444444444442]
    operation: [null, 0.5]
  then: moving
  support: 2
  error: 0.0
- if:
    onset_cos: [0.9853333333333333, 0.9906666666666667]
    lateral_share: [null, 0.18920000000000003]
    probe_kept: [null, 0.23044444444444442]
    operation: [0.5, null]
  then: still
  support: 5
  error: 0.0
- if:
    onset_cos: [0.9906666666666667, null]
    lateral_share: [null, 0.18920000000000003]
    probe_kept: [null, 0.23044444444444442]
  then: still
  support: 162
  error: 0.0
- if:
    onset_cos: [0.9853333333333333, null]
    lateral_share: [null, 0.18920000000000003]
    probe_kept: [0.23044444444444442, null]
    operation: [null, 0.5]
  then: still
  support: 4
  error: 0.0
- if:
    onset_cos: [0.9853333333333333, null]
    lateral_share: [null, 0.18920000000000003]
    probe_kept: [0.23044444444444442, null]
    operation: [0.5, null]
  then: moving
  support: 7
  error: 0.1429
- if:
    onset_cos: [0.6363636363636365, null]
    lateral_share: [0.18920000000000003, null]
    change: [null, 0.28744444444444445]
    probe_hold: [null, 0.5088888888888888]
    probe_mid: [null, 0.13]
    rise: [null, 34.02666666666667]
    trend: [null, 0.07300000000000001]
    probe_follow: [null, 0.21428571428571427]
  then: moving
  support: 4
  error: 0.0
- if:
    onset_cos: [0.6363636363636365, null]
    lateral_share: [0.18920000000000003, null]
    change: [null, 0.28744444444444445]
    probe_hold: [null, 0.5088888888888888]
    probe_mid: [null, 0.13]
    rise: [34.02666666666667, 187.4085714285714]
    trend: [null, -0.11800000000000002]
    probe_follow: [null, 0.21428571428571427]
  then: still
  support: 9
  error: 0.0
- if:
    onset_cos: [0.6363636363636365, null]
    lateral_share: [0.18920000000000003, null]
    change: [null, 0.28744444444444445]
    probe_hold: [null, 0.5088888888888888]
    probe_mid: [null, 0.13]
    rise: [34.02666666666667, 187.4085714285714]
    trend: [-0.11800000000000002, 0.07300000000000001]
    probe_follow: [null, 0.21428571428571427]
  then: still
  support: 4
  error: 0.5
- if:
    onset_cos: [0.6363636363636365, null]
    lateral_share: [0.18920000000000003, null]
    change: [null, 0.28744444444444445]
    probe_hold: [null, 0.5088888888888888]
    probe_mid: [null, 0.13]
    rise: [null, 187.4085714285714]
    trend: [null, 0.07300000000000001]
    probe_follow: [0.21428571428571427, null]
  then: still
  support: 16
  error: 0.0
- if:
    onset_cos: [0.6363636363636365, null]
    lateral_share: [0.18920000000000003, null]
    change: [null, 0.28744444444444445]
    probe_hold: [null, 0.5088888888888888]
    probe_mid: [null, 0.13]
    rise: [null, 187.4085714285714]
    trend: [0.07300000000000001, null]
    probe_kept: [null, 0.041]
  then: moving
  support: 5
  error: 0.0
- if:
    onset_cos: [0.6363636363636365, null]
    lateral_share: [0.18920000000000003, null]
    change: [null, 0.28744444444444445]
    probe_hold: [null, 0.5088888888888888]
    probe_mid: [null, 0.13]
    rise: [null, 187.4085714285714]
    trend: [0.07300000000000001, null]
    probe_kept: [0.041, null]
  then: still
  support: 1
  error: 0.0
- if:
    onset_cos: [0.6363636363636365, null]
    lateral_share: [0.18920000000000003, null]
    change: [null, 0.28744444444444445]
    probe_hold: [null, 0.5088888888888888]
    probe_mid: [null, 0.13]
    rise: [187.4085714285714, null]
  then: moving
  support: 5
  error: 0.0
- if:
    onset_cos: [0.6363636363636365, 0.823]
    lateral_share: [0.18920000000000003, null]
    change: [null, 0.28744444444444445]
    probe_hold: [null, 0.5088888888888888]
    probe_mid: [0.13, null]
  then: still
  support: 59
  error: 0.0
- if:
    onset_cos: [0.823, null]
    lateral_share: [0.18920000000000003, null]
    change: [null, 0.0804]
    probe_hold: [null, 0.5088888888888888]
    probe_mid: [0.13, null]
  then: still
  support: 8
  error: 0.0
- if:
    onset_cos: [0.823, null]
    lateral_share: [0.18920000000000003, null]
    change: [0.0804, 0.28744444444444445]
    probe_hold: [null, 0.5088888888888888]
    probe_mid: [0.13, null]
  then: moving
  support: 4
  error: 0.25
- if:
    onset_cos: [0.6363636363636365, 0.8045714285714286]
    lateral_share: [0.18920000000000003, null]
    change: [null, 0.28744444444444445]
    probe_hold: [0.5088888888888888, null]
    stop_force: [null, 355.8066666666666]
  then: moving
  support: 23
  error: 0.1739
- if:
    onset_cos: [0.6363636363636365, 0.8045714285714286]
    lateral_share: [0.18920000000000003, null]
    change: [null, 0.28744444444444445]
    probe_hold: [0.5088888888888888, null]
    stop_force: [355.8066666666666, null]
  then: still
  support: 3
  error: 0.0
- if:
    onset_cos: [0.8045714285714286, null]
    lateral_share: [0.18920000000000003, null]
    change: [null, 0.28744444444444445]
    probe_hold: [0.5088888888888888, null]
  then: moving
  support: 21
  error: 0.0
- if:
    onset_cos: [0.6363636363636365, null]
    lateral_share: [0.18920000000000003, null]
    change: [0.28744444444444445, null]
    axis_cos: [null, -0.4134285714285715]
  then: moving
  support: 4
  error: 0.25
- if:
    onset_cos: [0.6363636363636365, null]
    lateral_share: [0.18920000000000003, null]
    change: [0.28744444444444445, null]
    axis_cos: [-0.4134285714285715, null]
  then: moving
  support: 35
  error: 0.0
trained:
  examples: 729
  classes: {moving: 424, still: 305}
  accuracy: 0.9767
