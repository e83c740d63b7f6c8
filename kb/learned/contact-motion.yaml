# Learned reading of a contact after a stop: moving or still (engine/supervisor/contact.py).
# Trained on: cellsup campaign --mix examples/mixes/moving-and-still.yaml: --runs 500 --seed 7000, --runs 500 --seed 8000, --runs 400 --seed 9000, --runs 500 --seed 11000, --runs 500 --seed 12000
# A vote: the rules that hold (one of each tree) add their votes; the most votes is the reading.
# Each rule: the features' intervals [lo, hi[ (null: unbounded) => the reading.
features: [operation, force, stop_force, change, trend, axis_cos, push_kept, turn_cos, lateral_share, onset_cos, peak_cos,
  rise, probe_first, probe_kept, probe_follow, probe_mid, probe_hold, probe_peak]
vote: true
rules:
- if:
    probe_kept: [null, 0.3055]
    turn_cos: [null, 0.9555]
    axis_cos: [null, -0.6125]
    peak_cos: [null, 0.6445000000000001]
    trend: [null, -0.97]
    probe_follow: [null, 0.011]
  votes: {moving: 816, still: 184}
  support: 49
- if:
    probe_kept: [null, 0.3055]
    turn_cos: [null, 0.9555]
    axis_cos: [null, -0.6125]
    peak_cos: [null, 0.6445000000000001]
    trend: [null, -0.97]
    probe_follow: [0.011, null]
  votes: {still: 1000}
  support: 2
- if:
    probe_kept: [null, 0.3055]
    turn_cos: [null, 0.9555]
    axis_cos: [null, -0.6125]
    peak_cos: [null, 0.6445000000000001]
    trend: [-0.97, null]
  votes: {moving: 1000}
  support: 57
- if:
    probe_kept: [null, 0.3055]
    turn_cos: [null, 0.9555]
    axis_cos: [null, -0.6125]
    peak_cos: [0.6445000000000001, null]
    force: [null, 301.67999999999995]
  votes: {still: 1000}
  support: 14
- if:
    probe_kept: [null, 0.3055]
    turn_cos: [null, 0.9555]
    axis_cos: [null, -0.6125]
    peak_cos: [0.6445000000000001, null]
    force: [301.67999999999995, null]
  votes: {moving: 1000}
  support: 1
- if:
    probe_kept: [null, 0.3055]
    turn_cos: [null, 0.9555]
    axis_cos: [-0.6125, 0.9855]
    onset_cos: [null, 0.6255]
  votes: {moving: 1000}
  support: 199
- if:
    probe_kept: [null, 0.3055]
    turn_cos: [null, 0.9555]
    axis_cos: [-0.6125, 0.9855]
    onset_cos: [0.6255, null]
    stop_force: [null, 16.43]
  votes: {still: 1000}
  support: 3
- if:
    probe_kept: [null, 0.3055]
    turn_cos: [null, 0.9555]
    axis_cos: [-0.6125, 0.9855]
    onset_cos: [0.6255, 0.631]
    stop_force: [16.43, null]
  votes: {still: 1000}
  support: 4
- if:
    probe_kept: [null, 0.177]
    turn_cos: [null, 0.9555]
    axis_cos: [-0.6125, 0.9784999999999999]
    onset_cos: [0.631, null]
    stop_force: [16.43, null]
  votes: {moving: 1000}
  support: 66
- if:
    probe_kept: [0.177, 0.3055]
    turn_cos: [null, 0.9555]
    axis_cos: [-0.6125, 0.9784999999999999]
    onset_cos: [0.631, null]
    stop_force: [16.43, null]
  votes: {moving: 750, still: 250}
  support: 4
- if:
    probe_kept: [null, 0.3055]
    turn_cos: [null, 0.9555]
    axis_cos: [0.9784999999999999, 0.9855]
    onset_cos: [0.631, null]
    stop_force: [16.43, null]
    trend: [null, -0.03899999999999999]
  votes: {still: 1000}
  support: 3
- if:
    probe_kept: [null, 0.3055]
    turn_cos: [null, 0.9555]
    axis_cos: [0.9784999999999999, 0.9855]
    onset_cos: [0.631, null]
    stop_force: [16.43, null]
    trend: [-0.03899999999999999, null]
  votes: {moving: 1000}
  support: 4
- if:
    probe_kept: [0.3055, 0.5265]
    turn_cos: [null, 0.9555]
    axis_cos: [null, 0.9855]
    onset_cos: [null, 0.28600000000000003]
  votes: {moving: 1000}
  support: 10
- if:
    probe_kept: [0.3055, 0.5265]
    turn_cos: [null, 0.9555]
    axis_cos: [null, 0.9855]
    onset_cos: [0.28600000000000003, null]
  votes: {still: 1000}
  support: 23
- if:
    probe_kept: [null, 0.5265]
    turn_cos: [null, 0.9555]
    axis_cos: [0.9855, null]
    onset_cos: [null, 0.7165]
  votes: {moving: 1000}
  support: 4
- if:
    probe_kept: [null, 0.5265]
    turn_cos: [null, 0.9555]
    axis_cos: [0.9855, null]
    onset_cos: [0.7165, null]
    push_kept: [null, 0.8745]
  votes: {still: 1000}
  support: 31
- if:
    probe_kept: [null, 0.5265]
    turn_cos: [null, 0.9555]
    axis_cos: [0.9855, null]
    onset_cos: [0.7165, null]
    push_kept: [0.8745, null]
  votes: {moving: 500, still: 500}
  support: 2
- if:
    probe_kept: [null, 0.5265]
    turn_cos: [0.9555, null]
    onset_cos: [null, 0.6685000000000001]
    probe_peak: [null, 1.172]
    probe_mid: [null, 0.018000000000000002]
    force: [null, 113.985]
  votes: {moving: 500, still: 500}
  support: 2
- if:
    probe_kept: [null, 0.5265]
    turn_cos: [0.9555, null]
    onset_cos: [null, 0.6685000000000001]
    probe_peak: [null, 1.172]
    probe_mid: [null, 0.018000000000000002]
    force: [113.985, null]
  votes: {moving: 1000}
  support: 18
- if:
    probe_kept: [null, 0.5265]
    turn_cos: [0.9555, null]
    onset_cos: [null, 0.6685000000000001]
    probe_peak: [null, 1.172]
    probe_mid: [0.018000000000000002, null]
    probe_first: [null, 73.56]
    axis_cos: [null, -0.3755]
  votes: {still: 1000}
  support: 1
- if:
    probe_kept: [null, 0.5265]
    turn_cos: [0.9555, null]
    onset_cos: [null, 0.6685000000000001]
    probe_peak: [null, 1.172]
    probe_mid: [0.018000000000000002, null]
    probe_first: [null, 73.56]
    axis_cos: [-0.3755, null]
    stop_force: [null, 35.46]
  votes: {still: 1000}
  support: 1
- if:
    probe_kept: [null, 0.5265]
    turn_cos: [0.9555, null]
    onset_cos: [null, 0.6685000000000001]
    probe_peak: [null, 1.172]
    probe_mid: [0.018000000000000002, null]
    probe_first: [null, 73.56]
    axis_cos: [-0.3755, null]
    stop_force: [35.46, null]
  votes: {moving: 1000}
  support: 13
- if:
    probe_kept: [null, 0.5265]
    turn_cos: [0.9555, null]
    onset_cos: [null, 0.6685000000000001]
    probe_peak: [null, 1.172]
    probe_mid: [0.018000000000000002, 0.898]
    probe_first: [73.56, null]
    change: [null, 0.108]
  votes: {moving: 143, still: 857}
  support: 14
- if:
    probe_kept: [null, 0.5265]
    turn_cos: [0.9555, null]
    onset_cos: [null, 0.6685000000000001]
    probe_peak: [null, 1.172]
    probe_mid: [0.898, null]
    probe_first: [73.56, null]
    change: [null, 0.108]
  votes: {moving: 1000}
  support: 2
- if:
    probe_kept: [null, 0.5265]
    turn_cos: [0.9555, null]
    onset_cos: [null, 0.6685000000000001]
    probe_peak: [null, 1.172]
    probe_mid: [0.018000000000000002, null]
    probe_first: [73.56, null]
    change: [0.108, null]
  votes: {moving: 1000}
  support: 4
- if:
    probe_kept: [null, 0.5265]
    turn_cos: [0.9555, null]
    onset_cos: [null, 0.6685000000000001]
    probe_peak: [1.172, null]
  votes: {moving: 1000}
  support: 54
- if:
    probe_kept: [null, 0.5265]
    turn_cos: [0.9555, null]
    onset_cos: [0.6685000000000001, null]
    push_kept: [null, 0.8775]
    rise: [null, 146.81]
    trend: [null, -0.45199999999999996]
    stop_force: [null, 158.78]
  votes: {moving: 1000}
  support: 5
- if:
    probe_kept: [null, 0.5265]
    turn_cos: [0.9555, null]
    onset_cos: [0.6685000000000001, null]
    push_kept: [null, 0.8775]
    rise: [null, 146.81]
    trend: [null, -0.45199999999999996]
    stop_force: [158.78, null]
  votes: {still: 1000}
  support: 6
- if:
    probe_kept: [null, 0.5265]
    turn_cos: [0.9555, null]
    onset_cos: [0.6685000000000001, null]
    push_kept: [null, 0.663]
    rise: [null, 146.81]
    trend: [-0.45199999999999996, null]
    peak_cos: [null, 0.969]
  votes: {moving: 1000}
  support: 4
- if:
    probe_kept: [null, 0.5265]
    turn_cos: [0.9555, null]
    onset_cos: [0.6685000000000001, null]
    push_kept: [0.663, 0.8775]
    rise: [null, 146.81]
    trend: [-0.45199999999999996, null]
    peak_cos: [null, 0.9339999999999999]
    probe_mid: [null, 0.11099999999999999]
  votes: {moving: 1000}
  support: 5
- if:
    probe_kept: [null, 0.5265]
    turn_cos: [0.9555, null]
    onset_cos: [0.6685000000000001, null]
    push_kept: [0.663, 0.8775]
    rise: [null, 146.81]
    trend: [-0.45199999999999996, null]
    peak_cos: [0.9339999999999999, 0.969]
    probe_mid: [null, 0.11099999999999999]
  votes: {still: 1000}
  support: 2
- if:
    probe_kept: [null, 0.5265]
    turn_cos: [0.9555, null]
    onset_cos: [0.6685000000000001, null]
    push_kept: [0.663, 0.8775]
    rise: [null, 146.81]
    trend: [-0.45199999999999996, null]
    peak_cos: [null, 0.969]
    probe_mid: [0.11099999999999999, null]
  votes: {still: 1000}
  support: 15
- if:
    probe_kept: [null, 0.5265]
    turn_cos: [0.9555, null]
    onset_cos: [0.6685000000000001, 0.9764999999999999]
    push_kept: [null, 0.8775]
    rise: [null, 146.81]
    trend: [-0.45199999999999996, null]
    peak_cos: [0.969, null]
  votes: {still: 1000}
  support: 6
- if:
    probe_kept: [null, 0.5265]
    turn_cos: [0.9555, null]
    onset_cos: [0.9764999999999999, 0.985]
    push_kept: [null, 0.8775]
    rise: [null, 146.81]
    trend: [-0.45199999999999996, null]
    peak_cos: [0.969, null]
  votes: {moving: 1000}
  support: 3
- if:
    probe_kept: [null, 0.5265]
    turn_cos: [0.9555, null]
    onset_cos: [0.985, null]
    push_kept: [null, 0.8775]
    rise: [null, 146.81]
    trend: [-0.45199999999999996, null]
    peak_cos: [0.969, null]
  votes: {still: 1000}
  support: 107
- if:
    probe_kept: [null, 0.5265]
    turn_cos: [0.9555, null]
    onset_cos: [0.6685000000000001, 0.9995]
    push_kept: [null, 0.8775]
    rise: [146.81, null]
    peak_cos: [null, 0.9944999999999999]
    lateral_share: [null, 0.385]
  votes: {moving: 1000}
  support: 19
- if:
    probe_kept: [null, 0.5265]
    turn_cos: [0.9555, null]
    onset_cos: [0.6685000000000001, 0.9995]
    push_kept: [null, 0.8775]
    rise: [146.81, null]
    peak_cos: [null, 0.9944999999999999]
    lateral_share: [0.385, null]
  votes: {still: 1000}
  support: 2
- if:
    probe_kept: [null, 0.5265]
    turn_cos: [0.9555, null]
    onset_cos: [0.6685000000000001, 0.9995]
    push_kept: [null, 0.8775]
    rise: [146.81, null]
    peak_cos: [0.9944999999999999, null]
  votes: {still: 1000}
  support: 5
- if:
    probe_kept: [null, 0.5265]
    turn_cos: [0.9555, null]
    onset_cos: [0.9995, null]
    push_kept: [null, 0.8775]
    rise: [146.81, null]
  votes: {still: 1000}
  support: 7
- if:
    probe_kept: [null, 0.5265]
    turn_cos: [0.9555, null]
    onset_cos: [0.6685000000000001, null]
    push_kept: [0.8775, null]
    probe_hold: [null, 0.2395]
    lateral_share: [null, 0.1385]
    rise: [null, 176.37]
  votes: {still: 1000}
  support: 271
- if:
    probe_kept: [null, 0.5265]
    turn_cos: [0.9555, null]
    onset_cos: [0.6685000000000001, null]
    push_kept: [0.8775, null]
    probe_hold: [null, 0.2395]
    lateral_share: [null, 0.1385]
    rise: [176.37, null]
    operation: [null, 1.0]
  votes: {still: 1000}
  support: 20
- if:
    probe_kept: [null, 0.5265]
    turn_cos: [0.9555, null]
    onset_cos: [0.6685000000000001, null]
    push_kept: [0.8775, null]
    probe_hold: [null, 0.2395]
    lateral_share: [null, 0.1385]
    rise: [176.37, null]
    operation: [1.0, null]
    change: [null, 0.0195]
  votes: {still: 1000}
  support: 4
- if:
    probe_kept: [null, 0.5265]
    turn_cos: [0.9555, null]
    onset_cos: [0.6685000000000001, null]
    push_kept: [0.8775, null]
    probe_hold: [null, 0.2395]
    lateral_share: [null, 0.1385]
    rise: [176.37, null]
    operation: [1.0, null]
    change: [0.0195, null]
  votes: {moving: 1000}
  support: 2
- if:
    probe_kept: [null, 0.5265]
    turn_cos: [0.9555, null]
    onset_cos: [0.6685000000000001, null]
    push_kept: [0.8775, null]
    probe_hold: [null, 0.2395]
    lateral_share: [0.1385, null]
    probe_follow: [null, 0.2195]
    trend: [null, -0.07350000000000001]
  votes: {still: 1000}
  support: 4
- if:
    probe_kept: [null, 0.5265]
    turn_cos: [0.9555, null]
    onset_cos: [0.6685000000000001, null]
    push_kept: [0.8775, null]
    probe_hold: [null, 0.2395]
    lateral_share: [0.1385, null]
    probe_follow: [null, 0.2195]
    trend: [-0.07350000000000001, null]
  votes: {moving: 1000}
  support: 11
- if:
    probe_kept: [null, 0.5265]
    turn_cos: [0.9555, null]
    onset_cos: [0.6685000000000001, null]
    push_kept: [0.8775, null]
    probe_hold: [null, 0.2395]
    lateral_share: [0.1385, null]
    probe_follow: [0.2195, null]
    probe_mid: [null, 0.006999999999999999]
  votes: {moving: 600, still: 400}
  support: 5
- if:
    probe_kept: [null, 0.5265]
    turn_cos: [0.9555, null]
    onset_cos: [0.6685000000000001, null]
    push_kept: [0.8775, null]
    probe_hold: [null, 0.2395]
    lateral_share: [0.1385, null]
    probe_follow: [0.2195, null]
    probe_mid: [0.006999999999999999, null]
    stop_force: [null, 795.45]
  votes: {still: 1000}
  support: 138
- if:
    probe_kept: [null, 0.5265]
    turn_cos: [0.9555, null]
    onset_cos: [0.6685000000000001, null]
    push_kept: [0.8775, null]
    probe_hold: [null, 0.2395]
    lateral_share: [0.1385, null]
    probe_follow: [0.2195, null]
    probe_mid: [0.006999999999999999, null]
    stop_force: [795.45, null]
    operation: [null, 1.5]
  votes: {still: 1000}
  support: 7
- if:
    probe_kept: [null, 0.5265]
    turn_cos: [0.9555, null]
    onset_cos: [0.6685000000000001, null]
    push_kept: [0.8775, null]
    probe_hold: [null, 0.2395]
    lateral_share: [0.1385, null]
    probe_follow: [0.2195, null]
    probe_mid: [0.006999999999999999, null]
    stop_force: [795.45, null]
    operation: [1.5, null]
  votes: {moving: 1000}
  support: 1
- if:
    probe_kept: [null, 0.5265]
    turn_cos: [0.9555, null]
    onset_cos: [0.6685000000000001, null]
    push_kept: [0.8775, null]
    probe_hold: [0.2395, null]
    peak_cos: [null, 0.896]
  votes: {still: 1000}
  support: 23
- if:
    probe_kept: [null, 0.5265]
    turn_cos: [0.9555, null]
    onset_cos: [0.6685000000000001, null]
    push_kept: [0.8775, null]
    probe_hold: [0.2395, null]
    peak_cos: [0.896, null]
  votes: {moving: 1000}
  support: 10
- if:
    probe_kept: [0.5265, null]
    lateral_share: [null, 0.1155]
    probe_hold: [null, 0.8315]
  votes: {moving: 1000}
  support: 1
- if:
    probe_kept: [0.5265, null]
    lateral_share: [null, 0.1155]
    probe_hold: [0.8315, null]
  votes: {still: 1000}
  support: 15
- if:
    probe_kept: [0.5265, null]
    lateral_share: [0.1155, null]
    peak_cos: [null, -0.948]
    axis_cos: [null, -0.9584999999999999]
  votes: {still: 1000}
  support: 3
- if:
    probe_kept: [0.5265, null]
    lateral_share: [0.1155, null]
    peak_cos: [-0.948, 0.5215000000000001]
    axis_cos: [null, -0.9584999999999999]
  votes: {moving: 1000}
  support: 4
- if:
    probe_kept: [0.5265, null]
    lateral_share: [0.1155, null]
    peak_cos: [null, 0.5215000000000001]
    axis_cos: [-0.9584999999999999, null]
    push_kept: [null, 0.0495]
  votes: {moving: 500, still: 500}
  support: 2
- if:
    probe_kept: [0.5265, null]
    lateral_share: [0.1155, 0.9245]
    peak_cos: [null, 0.5215000000000001]
    axis_cos: [-0.9584999999999999, null]
    push_kept: [0.0495, null]
    probe_mid: [null, 6.893000000000001]
    probe_hold: [null, 0.6825]
  votes: {moving: 1000}
  support: 13
- if:
    probe_kept: [0.5265, null]
    lateral_share: [0.9245, null]
    peak_cos: [null, 0.5215000000000001]
    axis_cos: [-0.9584999999999999, null]
    push_kept: [0.0495, null]
    probe_mid: [null, 6.893000000000001]
    probe_hold: [null, 0.6825]
  votes: {still: 1000}
  support: 1
- if:
    probe_kept: [0.5265, null]
    lateral_share: [0.1155, null]
    peak_cos: [null, 0.5215000000000001]
    axis_cos: [-0.9584999999999999, null]
    push_kept: [0.0495, null]
    probe_mid: [null, 6.893000000000001]
    probe_hold: [0.6825, null]
  votes: {moving: 1000}
  support: 290
- if:
    probe_kept: [0.5265, null]
    lateral_share: [0.1155, null]
    peak_cos: [null, 0.5215000000000001]
    axis_cos: [-0.9584999999999999, null]
    push_kept: [0.0495, null]
    probe_mid: [6.893000000000001, null]
  votes: {still: 1000}
  support: 1
- if:
    probe_kept: [0.5265, null]
    lateral_share: [0.1155, 0.7245]
    peak_cos: [0.5215000000000001, 0.9924999999999999]
    operation: [null, 1.5]
    turn_cos: [null, 0.9955]
    force: [null, 21.36]
  votes: {still: 1000}
  support: 2
- if:
    probe_kept: [0.5265, null]
    lateral_share: [0.1155, 0.7245]
    peak_cos: [0.5215000000000001, 0.9924999999999999]
    operation: [null, 1.5]
    turn_cos: [null, 0.9955]
    force: [21.36, null]
  votes: {moving: 1000}
  support: 62
- if:
    probe_kept: [0.5265, null]
    lateral_share: [0.1155, 0.7245]
    peak_cos: [0.9924999999999999, null]
    operation: [null, 1.5]
    turn_cos: [null, 0.9955]
  votes: {still: 1000}
  support: 2
- if:
    probe_kept: [0.5265, null]
    lateral_share: [0.1155, 0.7245]
    peak_cos: [0.5215000000000001, null]
    operation: [null, 1.5]
    turn_cos: [0.9955, null]
    force: [null, 113.64500000000001]
  votes: {moving: 1000}
  support: 14
- if:
    probe_kept: [0.5265, null]
    lateral_share: [0.1155, 0.7245]
    peak_cos: [0.5215000000000001, null]
    operation: [null, 1.5]
    turn_cos: [0.9955, null]
    force: [113.64500000000001, null]
    probe_mid: [null, 0.9944999999999999]
  votes: {moving: 1000}
  support: 6
- if:
    probe_kept: [0.5265, null]
    lateral_share: [0.1155, 0.7245]
    peak_cos: [0.5215000000000001, null]
    operation: [null, 1.5]
    turn_cos: [0.9955, null]
    force: [113.64500000000001, null]
    probe_mid: [0.9944999999999999, 1.0385]
  votes: {still: 1000}
  support: 14
- if:
    probe_kept: [0.5265, null]
    lateral_share: [0.1155, 0.7245]
    peak_cos: [0.5215000000000001, null]
    operation: [null, 1.5]
    turn_cos: [0.9955, null]
    force: [113.64500000000001, null]
    probe_mid: [1.0385, null]
  votes: {moving: 500, still: 500}
  support: 2
- if:
    probe_kept: [0.5265, null]
    lateral_share: [0.7245, null]
    peak_cos: [0.5215000000000001, null]
    operation: [null, 1.5]
  votes: {still: 1000}
  support: 9
- if:
    probe_kept: [0.5265, null]
    lateral_share: [0.1155, null]
    peak_cos: [0.5215000000000001, null]
    operation: [1.5, null]
  votes: {moving: 1000}
  support: 63
- if:
    onset_cos: [null, 0.986]
    lateral_share: [null, 0.3375]
    probe_hold: [null, 0.47150000000000003]
    probe_mid: [null, 0.025500000000000002]
    force: [null, 480.225]
    trend: [null, -0.8414999999999999]
    axis_cos: [null, -0.9984999999999999]
  votes: {moving: 711, still: 289}
  support: 38
- if:
    onset_cos: [null, 0.986]
    lateral_share: [null, 0.3375]
    probe_hold: [null, 0.47150000000000003]
    probe_mid: [null, 0.025500000000000002]
    force: [null, 480.225]
    trend: [null, -0.8414999999999999]
    axis_cos: [-0.9984999999999999, null]
  votes: {moving: 1000}
  support: 17
- if:
    onset_cos: [null, 0.986]
    lateral_share: [null, 0.3375]
    probe_hold: [null, 0.47150000000000003]
    probe_mid: [null, 0.025500000000000002]
    force: [null, 480.225]
    trend: [-0.8414999999999999, null]
    peak_cos: [null, 0.9964999999999999]
    axis_cos: [null, -0.14849999999999997]
    push_kept: [null, 0.0815]
  votes: {moving: 1000}
  support: 1
- if:
    onset_cos: [null, 0.986]
    lateral_share: [null, 0.3375]
    probe_hold: [null, 0.47150000000000003]
    probe_mid: [null, 0.025500000000000002]
    force: [null, 480.225]
    trend: [-0.8414999999999999, null]
    peak_cos: [null, 0.9964999999999999]
    axis_cos: [null, -0.14849999999999997]
    push_kept: [0.0815, null]
  votes: {still: 1000}
  support: 12
- if:
    onset_cos: [null, 0.986]
    lateral_share: [null, 0.3375]
    probe_hold: [null, 0.47150000000000003]
    probe_mid: [null, 0.025500000000000002]
    force: [null, 480.225]
    trend: [-0.8414999999999999, null]
    peak_cos: [null, 0.9964999999999999]
    axis_cos: [-0.14849999999999997, null]
  votes: {moving: 920, still: 80}
  support: 25
- if:
    onset_cos: [null, 0.9684999999999999]
    lateral_share: [null, 0.3375]
    probe_hold: [null, 0.47150000000000003]
    probe_mid: [null, 0.025500000000000002]
    force: [null, 480.225]
    trend: [-0.8414999999999999, null]
    peak_cos: [0.9964999999999999, null]
  votes: {moving: 500, still: 500}
  support: 2
- if:
    onset_cos: [0.9684999999999999, 0.986]
    lateral_share: [null, 0.3375]
    probe_hold: [null, 0.47150000000000003]
    probe_mid: [null, 0.025500000000000002]
    force: [null, 480.225]
    trend: [-0.8414999999999999, null]
    peak_cos: [0.9964999999999999, null]
  votes: {still: 1000}
  support: 10
- if:
    onset_cos: [null, 0.986]
    lateral_share: [null, 0.3375]
    probe_hold: [null, 0.47150000000000003]
    probe_mid: [null, 0.025500000000000002]
    force: [480.225, null]
  votes: {moving: 1000}
  support: 25
- if:
    onset_cos: [null, 0.986]
    lateral_share: [0.3375, 0.5405]
    probe_hold: [null, 0.47150000000000003]
    probe_mid: [null, 0.025500000000000002]
    peak_cos: [null, 0.5920000000000001]
  votes: {moving: 1000}
  support: 49
- if:
    onset_cos: [null, 0.8425]
    lateral_share: [0.3375, 0.5405]
    probe_hold: [null, 0.47150000000000003]
    probe_mid: [null, 0.025500000000000002]
    peak_cos: [0.5920000000000001, null]
  votes: {still: 1000}
  support: 4
- if:
    onset_cos: [0.8425, 0.986]
    lateral_share: [0.3375, 0.5405]
    probe_hold: [null, 0.47150000000000003]
    probe_mid: [null, 0.025500000000000002]
    peak_cos: [0.5920000000000001, null]
  votes: {moving: 1000}
  support: 10
- if:
    onset_cos: [null, 0.986]
    lateral_share: [null, 0.5405]
    probe_hold: [null, 0.47150000000000003]
    probe_mid: [0.025500000000000002, null]
    axis_cos: [null, 0.5005000000000001]
  votes: {moving: 1000}
  support: 29
- if:
    onset_cos: [null, 0.986]
    lateral_share: [null, 0.5405]
    probe_hold: [null, 0.47150000000000003]
    probe_mid: [0.025500000000000002, null]
    axis_cos: [0.5005000000000001, null]
    operation: [null, 1.5]
    turn_cos: [null, 0.8215]
  votes: {moving: 1000}
  support: 5
- if:
    onset_cos: [null, 0.986]
    lateral_share: [null, 0.5405]
    probe_hold: [null, 0.47150000000000003]
    probe_mid: [0.025500000000000002, 0.061]
    axis_cos: [0.5005000000000001, null]
    operation: [null, 1.5]
    turn_cos: [0.8215, null]
    trend: [null, 0.032]
  votes: {still: 1000}
  support: 4
- if:
    onset_cos: [null, 0.986]
    lateral_share: [null, 0.5405]
    probe_hold: [null, 0.47150000000000003]
    probe_mid: [0.025500000000000002, 0.061]
    axis_cos: [0.5005000000000001, null]
    operation: [null, 1.5]
    turn_cos: [0.8215, null]
    trend: [0.032, null]
  votes: {moving: 1000}
  support: 2
- if:
    onset_cos: [null, 0.986]
    lateral_share: [null, 0.5405]
    probe_hold: [null, 0.47150000000000003]
    probe_mid: [0.061, null]
    axis_cos: [0.5005000000000001, null]
    operation: [null, 1.5]
    turn_cos: [0.8215, null]
    probe_peak: [null, 1.3664999999999998]
  votes: {still: 1000}
  support: 155
- if:
    onset_cos: [null, 0.986]
    lateral_share: [null, 0.5405]
    probe_hold: [null, 0.47150000000000003]
    probe_mid: [0.061, null]
    axis_cos: [0.5005000000000001, null]
    operation: [null, 1.5]
    turn_cos: [0.8215, null]
    probe_peak: [1.3664999999999998, null]
    peak_cos: [null, 0.852]
  votes: {still: 1000}
  support: 5
- if:
    onset_cos: [null, 0.986]
    lateral_share: [null, 0.5405]
    probe_hold: [null, 0.47150000000000003]
    probe_mid: [0.061, null]
    axis_cos: [0.5005000000000001, null]
    operation: [null, 1.5]
    turn_cos: [0.8215, null]
    probe_peak: [1.3664999999999998, null]
    peak_cos: [0.852, null]
  votes: {moving: 1000}
  support: 2
- if:
    onset_cos: [null, 0.986]
    lateral_share: [null, 0.5405]
    probe_hold: [null, 0.47150000000000003]
    probe_mid: [0.025500000000000002, null]
    axis_cos: [0.5005000000000001, null]
    operation: [1.5, null]
    peak_cos: [null, 0.9964999999999999]
    probe_kept: [null, 0.02]
  votes: {moving: 200, still: 800}
  support: 5
- if:
    onset_cos: [null, 0.986]
    lateral_share: [null, 0.5405]
    probe_hold: [null, 0.47150000000000003]
    probe_mid: [0.025500000000000002, null]
    axis_cos: [0.5005000000000001, null]
    operation: [1.5, null]
    peak_cos: [null, 0.9964999999999999]
    probe_kept: [0.02, null]
    probe_follow: [null, 0.1805]
  votes: {moving: 333, still: 667}
  support: 3
- if:
    onset_cos: [null, 0.986]
    lateral_share: [null, 0.5405]
    probe_hold: [null, 0.47150000000000003]
    probe_mid: [0.025500000000000002, null]
    axis_cos: [0.5005000000000001, null]
    operation: [1.5, null]
    peak_cos: [null, 0.9964999999999999]
    probe_kept: [0.02, null]
    probe_follow: [0.1805, null]
  votes: {moving: 1000}
  support: 21
- if:
    onset_cos: [null, 0.986]
    lateral_share: [null, 0.5405]
    probe_hold: [null, 0.47150000000000003]
    probe_mid: [0.025500000000000002, null]
    axis_cos: [0.5005000000000001, null]
    operation: [1.5, null]
    peak_cos: [0.9964999999999999, null]
    stop_force: [null, 156.635]
  votes: {still: 1000}
  support: 9
- if:
    onset_cos: [null, 0.986]
    lateral_share: [null, 0.5405]
    probe_hold: [null, 0.47150000000000003]
    probe_mid: [0.025500000000000002, null]
    axis_cos: [0.5005000000000001, null]
    operation: [1.5, null]
    peak_cos: [0.9964999999999999, null]
    stop_force: [156.635, null]
  votes: {moving: 667, still: 333}
  support: 3
- if:
    onset_cos: [null, 0.986]
    lateral_share: [null, 0.5405]
    probe_hold: [0.47150000000000003, null]
    probe_peak: [null, 3.447]
    stop_force: [null, 230.39999999999998]
    force: [null, 147.91]
  votes: {moving: 1000}
  support: 125
- if:
    onset_cos: [null, 0.986]
    lateral_share: [null, 0.5405]
    probe_hold: [0.47150000000000003, null]
    probe_peak: [null, 3.447]
    stop_force: [null, 230.39999999999998]
    force: [147.91, 151.105]
  votes: {still: 1000}
  support: 1
- if:
    onset_cos: [null, 0.986]
    lateral_share: [null, 0.5405]
    probe_hold: [0.47150000000000003, null]
    probe_peak: [null, 3.447]
    stop_force: [null, 230.39999999999998]
    force: [151.105, null]
  votes: {moving: 1000}
  support: 12
- if:
    onset_cos: [null, 0.986]
    lateral_share: [null, 0.5405]
    probe_hold: [0.47150000000000003, null]
    probe_peak: [null, 3.447]
    stop_force: [230.39999999999998, 720.2650000000001]
    peak_cos: [null, 0.8560000000000001]
    change: [null, 0.0325]
  votes: {moving: 1000}
  support: 9
- if:
    onset_cos: [null, 0.986]
    lateral_share: [null, 0.5405]
    probe_hold: [0.47150000000000003, null]
    probe_peak: [null, 3.447]
    stop_force: [230.39999999999998, 720.2650000000001]
    peak_cos: [null, 0.8560000000000001]
    change: [0.0325, 0.109]
  votes: {still: 1000}
  support: 6
- if:
    onset_cos: [null, 0.986]
    lateral_share: [null, 0.5405]
    probe_hold: [0.47150000000000003, null]
    probe_peak: [null, 3.447]
    stop_force: [230.39999999999998, 720.2650000000001]
    peak_cos: [null, 0.8560000000000001]
    change: [0.109, null]
    probe_kept: [null, 0.9079999999999999]
  votes: {still: 1000}
  support: 1
- if:
    onset_cos: [null, 0.986]
    lateral_share: [null, 0.5405]
    probe_hold: [0.47150000000000003, null]
    probe_peak: [null, 3.447]
    stop_force: [230.39999999999998, 720.2650000000001]
    peak_cos: [null, 0.8560000000000001]
    change: [0.109, null]
    probe_kept: [0.9079999999999999, null]
  votes: {moving: 1000}
  support: 6
- if:
    onset_cos: [null, 0.986]
    lateral_share: [null, 0.5405]
    probe_hold: [0.47150000000000003, null]
    probe_peak: [null, 3.447]
    stop_force: [230.39999999999998, 720.2650000000001]
    peak_cos: [0.8560000000000001, null]
  votes: {moving: 1000}
  support: 16
- if:
    onset_cos: [null, 0.986]
    lateral_share: [null, 0.5405]
    probe_hold: [0.47150000000000003, null]
    probe_peak: [null, 3.447]
    stop_force: [720.2650000000001, null]
    probe_kept: [null, 0.8725]
  votes: {moving: 1000}
  support: 1
- if:
    onset_cos: [null, 0.986]
    lateral_share: [null, 0.5405]
    probe_hold: [0.47150000000000003, null]
    probe_peak: [null, 3.447]
    stop_force: [720.2650000000001, null]
    probe_kept: [0.8725, null]
  votes: {still: 1000}
  support: 7
- if:
    onset_cos: [null, 0.986]
    lateral_share: [null, 0.5405]
    probe_hold: [0.47150000000000003, null]
    probe_peak: [3.447, null]
  votes: {still: 1000}
  support: 10
- if:
    onset_cos: [null, 0.986]
    lateral_share: [0.5405, null]
    probe_first: [null, 86.725]
    stop_force: [null, 19.525]
    change: [null, 0.2395]
  votes: {still: 1000}
  support: 3
- if:
    onset_cos: [null, 0.986]
    lateral_share: [0.5405, null]
    probe_first: [null, 86.725]
    stop_force: [null, 19.525]
    change: [0.2395, null]
  votes: {moving: 1000}
  support: 12
- if:
    onset_cos: [null, 0.986]
    lateral_share: [0.5405, null]
    probe_first: [null, 86.725]
    stop_force: [19.525, null]
    peak_cos: [null, 0.601]
  votes: {moving: 1000}
  support: 307
- if:
    onset_cos: [null, 0.986]
    lateral_share: [0.5405, null]
    probe_first: [null, 86.725]
    stop_force: [19.525, null]
    peak_cos: [0.601, null]
    push_kept: [null, 0.903]
  votes: {moving: 1000}
  support: 27
- if:
    onset_cos: [null, 0.986]
    lateral_share: [0.5405, null]
    probe_first: [null, 86.725]
    stop_force: [19.525, null]
    peak_cos: [0.601, null]
    push_kept: [0.903, 0.9305]
  votes: {still: 1000}
  support: 2
- if:
    onset_cos: [null, 0.986]
    lateral_share: [0.5405, null]
    probe_first: [null, 86.725]
    stop_force: [19.525, 103.135]
    peak_cos: [0.601, null]
    push_kept: [0.9305, null]
  votes: {moving: 1000}
  support: 8
- if:
    onset_cos: [null, 0.986]
    lateral_share: [0.5405, null]
    probe_first: [null, 86.725]
    stop_force: [103.135, null]
    peak_cos: [0.601, null]
    push_kept: [0.9305, null]
  votes: {still: 1000}
  support: 1
- if:
    onset_cos: [null, 0.986]
    lateral_share: [0.5405, null]
    probe_first: [86.725, null]
    operation: [null, 0.5]
  votes: {moving: 1000}
  support: 119
- if:
    onset_cos: [null, 0.986]
    lateral_share: [0.5405, null]
    probe_first: [86.725, null]
    operation: [0.5, 1.5]
    trend: [null, -0.11149999999999999]
  votes: {moving: 1000}
  support: 9
- if:
    onset_cos: [null, 0.043]
    lateral_share: [0.5405, null]
    probe_first: [86.725, null]
    operation: [0.5, 1.5]
    trend: [-0.11149999999999999, 0.687]
    probe_kept: [null, 0.9115]
    probe_follow: [null, 0.878]
  votes: {still: 1000}
  support: 2
- if:
    onset_cos: [0.043, 0.986]
    lateral_share: [0.5405, null]
    probe_first: [86.725, null]
    operation: [0.5, 1.5]
    trend: [-0.11149999999999999, 0.687]
    probe_kept: [null, 0.9115]
    probe_follow: [null, 0.878]
  votes: {moving: 1000}
  support: 6
- if:
    onset_cos: [null, 0.986]
    lateral_share: [0.5405, null]
    probe_first: [86.725, null]
    operation: [0.5, 1.5]
    trend: [-0.11149999999999999, 0.687]
    probe_kept: [null, 0.9115]
    probe_follow: [0.878, null]
    peak_cos: [null, 0.39899999999999997]
  votes: {moving: 200, still: 800}
  support: 5
- if:
    onset_cos: [null, 0.986]
    lateral_share: [0.5405, null]
    probe_first: [86.725, null]
    operation: [0.5, 1.5]
    trend: [-0.11149999999999999, 0.687]
    probe_kept: [null, 0.9115]
    probe_follow: [0.878, null]
    peak_cos: [0.39899999999999997, null]
  votes: {still: 1000}
  support: 25
- if:
    onset_cos: [null, 0.986]
    lateral_share: [0.5405, null]
    probe_first: [86.725, null]
    operation: [0.5, 1.5]
    trend: [-0.11149999999999999, 0.687]
    probe_kept: [0.9115, null]
    stop_force: [null, 445.485]
  votes: {moving: 429, still: 571}
  support: 7
- if:
    onset_cos: [null, 0.986]
    lateral_share: [0.5405, null]
    probe_first: [86.725, null]
    operation: [0.5, 1.5]
    trend: [-0.11149999999999999, 0.687]
    probe_kept: [0.9115, null]
    stop_force: [445.485, null]
  votes: {moving: 1000}
  support: 9
- if:
    onset_cos: [null, 0.986]
    lateral_share: [0.5405, null]
    probe_first: [86.725, null]
    operation: [0.5, 1.5]
    trend: [0.687, null]
  votes: {moving: 1000}
  support: 10
- if:
    onset_cos: [null, 0.986]
    lateral_share: [0.5405, null]
    probe_first: [86.725, null]
    operation: [1.5, null]
  votes: {moving: 1000}
  support: 75
- if:
    onset_cos: [0.986, 0.9975]
    probe_follow: [null, 0.1215]
    operation: [null, 1.0]
  votes: {moving: 1000}
  support: 9
- if:
    onset_cos: [0.986, 0.9975]
    probe_follow: [null, 0.1215]
    operation: [1.0, null]
  votes: {still: 1000}
  support: 22
- if:
    onset_cos: [0.986, 0.9975]
    probe_follow: [0.1215, 0.9359999999999999]
  votes: {moving: 8, still: 992}
  support: 128
- if:
    onset_cos: [0.9975, null]
    probe_follow: [null, 0.9359999999999999]
  votes: {still: 1000}
  support: 324
- if:
    onset_cos: [0.986, null]
    probe_follow: [0.9359999999999999, null]
    probe_kept: [null, 0.9525]
    turn_cos: [null, 0.9984999999999999]
  votes: {moving: 1000}
  support: 10
- if:
    onset_cos: [0.986, null]
    probe_follow: [0.9359999999999999, null]
    probe_kept: [null, 0.9525]
    turn_cos: [0.9984999999999999, null]
  votes: {moving: 500, still: 500}
  support: 4
- if:
    onset_cos: [0.986, null]
    probe_follow: [0.9359999999999999, null]
    probe_kept: [0.9525, null]
    peak_cos: [null, -0.505]
  votes: {still: 1000}
  support: 14
- if:
    onset_cos: [0.986, null]
    probe_follow: [0.9359999999999999, null]
    probe_kept: [0.9525, null]
    peak_cos: [-0.505, null]
  votes: {moving: 1000}
  support: 3
- if:
    peak_cos: [null, -0.985]
    operation: [null, 0.5]
    turn_cos: [null, 0.04749999999999999]
  votes: {moving: 455, still: 545}
  support: 11
- if:
    peak_cos: [null, -0.985]
    operation: [null, 0.5]
    turn_cos: [0.04749999999999999, null]
  votes: {still: 1000}
  support: 11
- if:
    peak_cos: [null, -0.985]
    operation: [0.5, null]
  votes: {moving: 879, still: 121}
  support: 58
- if:
    peak_cos: [-0.985, 0.564]
    probe_hold: [null, 0.046]
  votes: {moving: 1000}
  support: 225
- if:
    peak_cos: [-0.985, 0.564]
    probe_hold: [0.046, null]
    probe_follow: [null, 0.303]
  votes: {moving: 1000}
  support: 27
- if:
    peak_cos: [-0.985, 0.564]
    probe_hold: [0.046, null]
    probe_follow: [0.303, 0.4105]
    change: [null, 0.24]
    force: [null, 34.685]
  votes: {still: 1000}
  support: 6
- if:
    peak_cos: [-0.985, 0.564]
    probe_hold: [0.046, null]
    probe_follow: [0.303, 0.4105]
    change: [null, 0.24]
    force: [34.685, null]
  votes: {moving: 1000}
  support: 1
- if:
    peak_cos: [-0.985, 0.564]
    probe_hold: [0.046, null]
    probe_follow: [0.303, 0.4105]
    change: [0.24, null]
  votes: {moving: 1000}
  support: 4
- if:
    peak_cos: [-0.985, 0.4155]
    probe_hold: [0.046, 0.6759999999999999]
    probe_follow: [0.4105, null]
    probe_kept: [null, 0.633]
  votes: {moving: 1000}
  support: 59
- if:
    peak_cos: [-0.985, 0.4155]
    probe_hold: [0.046, 0.6759999999999999]
    probe_follow: [0.4105, null]
    probe_kept: [0.633, 2.682]
    push_kept: [null, 1.893]
  votes: {still: 1000}
  support: 2
- if:
    peak_cos: [-0.985, 0.4155]
    probe_hold: [0.046, 0.6759999999999999]
    probe_follow: [0.4105, null]
    probe_kept: [0.633, 2.682]
    push_kept: [1.893, null]
  votes: {moving: 1000}
  support: 10
- if:
    peak_cos: [-0.985, 0.4155]
    probe_hold: [0.6759999999999999, null]
    probe_follow: [0.4105, null]
    probe_kept: [null, 2.682]
  votes: {moving: 1000}
  support: 312
- if:
    peak_cos: [-0.985, 0.4155]
    probe_hold: [0.046, null]
    probe_follow: [0.4105, null]
    probe_kept: [2.682, null]
  votes: {still: 1000}
  support: 1
- if:
    peak_cos: [0.4155, 0.564]
    probe_hold: [0.046, null]
    probe_follow: [0.4105, null]
    probe_kept: [null, 0.196]
  votes: {still: 1000}
  support: 2
- if:
    peak_cos: [0.4155, 0.564]
    probe_hold: [0.046, null]
    probe_follow: [0.4105, null]
    probe_kept: [0.196, null]
  votes: {moving: 1000}
  support: 14
- if:
    peak_cos: [0.564, 0.6705000000000001]
    probe_mid: [null, 0.747]
    rise: [null, 106.555]
    probe_first: [null, 45.34]
    stop_force: [null, 17.854999999999997]
  votes: {still: 1000}
  support: 1
- if:
    peak_cos: [0.564, 0.6705000000000001]
    probe_mid: [null, 0.747]
    rise: [null, 106.555]
    probe_first: [null, 45.34]
    stop_force: [17.854999999999997, null]
  votes: {moving: 1000}
  support: 5
- if:
    peak_cos: [0.564, 0.6705000000000001]
    probe_mid: [null, 0.747]
    rise: [null, 106.555]
    probe_first: [45.34, null]
  votes: {still: 1000}
  support: 10
- if:
    peak_cos: [0.564, 0.6705000000000001]
    probe_mid: [null, 0.747]
    rise: [106.555, null]
  votes: {moving: 1000}
  support: 6
- if:
    peak_cos: [0.564, 0.6705000000000001]
    probe_mid: [0.747, null]
    lateral_share: [null, 0.7095]
  votes: {moving: 1000}
  support: 16
- if:
    peak_cos: [0.564, 0.6705000000000001]
    probe_mid: [0.747, null]
    lateral_share: [0.7095, null]
  votes: {still: 1000}
  support: 1
- if:
    peak_cos: [0.6705000000000001, 0.9855]
    change: [null, 0.1175]
    rise: [null, 44.595]
    probe_follow: [null, 0.14450000000000002]
  votes: {moving: 1000}
  support: 4
- if:
    peak_cos: [0.6705000000000001, 0.9855]
    change: [null, 0.1175]
    rise: [null, 44.595]
    probe_follow: [0.14450000000000002, 0.9345]
    probe_first: [null, 36.585]
  votes: {moving: 500, still: 500}
  support: 2
- if:
    peak_cos: [0.6705000000000001, 0.9855]
    change: [null, 0.1175]
    rise: [null, 44.595]
    probe_follow: [0.14450000000000002, 0.9345]
    probe_first: [36.585, null]
  votes: {still: 1000}
  support: 10
- if:
    peak_cos: [0.6705000000000001, 0.9855]
    change: [null, 0.1175]
    rise: [null, 44.595]
    probe_follow: [0.9345, null]
    stop_force: [null, 156.945]
  votes: {moving: 1000}
  support: 45
- if:
    peak_cos: [0.6705000000000001, 0.9855]
    change: [null, 0.1175]
    rise: [null, 44.595]
    probe_follow: [0.9345, null]
    stop_force: [156.945, null]
    force: [null, 529.325]
  votes: {still: 1000}
  support: 9
- if:
    peak_cos: [0.6705000000000001, 0.9855]
    change: [null, 0.1175]
    rise: [null, 44.595]
    probe_follow: [0.9345, null]
    stop_force: [156.945, null]
    force: [529.325, null]
  votes: {moving: 1000}
  support: 4
- if:
    peak_cos: [0.6705000000000001, 0.97]
    change: [null, 0.1175]
    rise: [44.595, null]
    probe_peak: [null, 1.0510000000000002]
    probe_mid: [null, 0.0175]
  votes: {moving: 1000}
  support: 7
- if:
    peak_cos: [0.97, 0.9855]
    change: [null, 0.1175]
    rise: [44.595, null]
    probe_peak: [null, 1.0510000000000002]
    probe_mid: [null, 0.0175]
  votes: {still: 1000}
  support: 5
- if:
    peak_cos: [0.6705000000000001, 0.9855]
    change: [null, 0.1175]
    rise: [44.595, null]
    probe_peak: [null, 1.0510000000000002]
    probe_mid: [0.0175, null]
  votes: {still: 1000}
  support: 102
- if:
    peak_cos: [0.6705000000000001, 0.9855]
    change: [null, 0.1175]
    rise: [44.595, null]
    probe_peak: [1.0510000000000002, null]
    probe_kept: [null, 0.5405]
    probe_first: [null, 301.365]
  votes: {still: 1000}
  support: 37
- if:
    peak_cos: [0.6705000000000001, 0.9855]
    change: [null, 0.1175]
    rise: [44.595, null]
    probe_peak: [1.0510000000000002, null]
    probe_kept: [null, 0.5405]
    probe_first: [301.365, null]
    axis_cos: [null, 0.8965]
  votes: {still: 1000}
  support: 4
- if:
    peak_cos: [0.6705000000000001, 0.9855]
    change: [null, 0.1175]
    rise: [44.595, null]
    probe_peak: [1.0510000000000002, null]
    probe_kept: [null, 0.5405]
    probe_first: [301.365, null]
    axis_cos: [0.8965, null]
  votes: {moving: 1000}
  support: 8
- if:
    peak_cos: [0.6705000000000001, 0.9855]
    change: [null, 0.1175]
    rise: [44.595, null]
    probe_peak: [1.0510000000000002, null]
    probe_kept: [0.5405, null]
    axis_cos: [null, 0.73]
  votes: {moving: 1000}
  support: 9
- if:
    peak_cos: [0.6705000000000001, 0.9855]
    change: [null, 0.1175]
    rise: [44.595, null]
    probe_peak: [1.0510000000000002, null]
    probe_kept: [0.5405, null]
    axis_cos: [0.73, null]
    probe_mid: [null, 1.0339999999999998]
  votes: {still: 1000}
  support: 4
- if:
    peak_cos: [0.6705000000000001, 0.9855]
    change: [null, 0.1175]
    rise: [44.595, null]
    probe_peak: [1.0510000000000002, null]
    probe_kept: [0.5405, null]
    axis_cos: [0.73, null]
    probe_mid: [1.0339999999999998, null]
  votes: {moving: 1000}
  support: 5
- if:
    peak_cos: [0.6705000000000001, 0.9855]
    change: [0.1175, null]
    stop_force: [null, 33.595]
    onset_cos: [null, -0.5125]
  votes: {moving: 400, still: 600}
  support: 5
- if:
    peak_cos: [0.6705000000000001, 0.9855]
    change: [0.1175, null]
    stop_force: [null, 33.595]
    onset_cos: [-0.5125, 0.5780000000000001]
  votes: {still: 1000}
  support: 14
- if:
    peak_cos: [0.6705000000000001, 0.9855]
    change: [0.1175, null]
    stop_force: [null, 33.595]
    onset_cos: [0.5780000000000001, null]
  votes: {moving: 750, still: 250}
  support: 8
- if:
    peak_cos: [0.6705000000000001, 0.9855]
    change: [0.1175, null]
    stop_force: [33.595, null]
    trend: [null, -0.1465]
    lateral_share: [null, 0.2055]
  votes: {moving: 857, still: 143}
  support: 7
- if:
    peak_cos: [0.6705000000000001, 0.9855]
    change: [0.1175, null]
    stop_force: [33.595, null]
    trend: [null, -0.1465]
    lateral_share: [0.2055, null]
  votes: {moving: 1000}
  support: 60
- if:
    peak_cos: [0.6705000000000001, 0.9855]
    change: [0.1175, null]
    stop_force: [33.595, null]
    trend: [-0.1465, null]
    probe_mid: [null, 0.6885]
    probe_kept: [null, 0.040999999999999995]
    force: [null, 276.685]
  votes: {moving: 1000}
  support: 11
- if:
    peak_cos: [0.6705000000000001, 0.9855]
    change: [0.1175, 0.16849999999999998]
    stop_force: [33.595, null]
    trend: [-0.1465, null]
    probe_mid: [null, 0.6885]
    probe_kept: [null, 0.040999999999999995]
    force: [276.685, null]
    lateral_share: [null, 0.4]
  votes: {moving: 750, still: 250}
  support: 8
- if:
    peak_cos: [0.6705000000000001, 0.9855]
    change: [0.16849999999999998, null]
    stop_force: [33.595, null]
    trend: [-0.1465, null]
    probe_mid: [null, 0.6885]
    probe_kept: [null, 0.040999999999999995]
    force: [276.685, null]
    lateral_share: [null, 0.4]
  votes: {still: 1000}
  support: 5
- if:
    peak_cos: [0.6705000000000001, 0.9855]
    change: [0.1175, null]
    stop_force: [33.595, null]
    trend: [-0.1465, null]
    probe_mid: [null, 0.6885]
    probe_kept: [null, 0.040999999999999995]
    force: [276.685, null]
    lateral_share: [0.4, null]
  votes: {moving: 1000}
  support: 6
- if:
    peak_cos: [0.6705000000000001, 0.9855]
    change: [0.1175, null]
    stop_force: [33.595, null]
    trend: [-0.1465, null]
    probe_mid: [null, 0.6885]
    probe_kept: [0.040999999999999995, 0.507]
    force: [null, 43.675]
  votes: {moving: 1000}
  support: 2
- if:
    peak_cos: [0.6705000000000001, 0.9855]
    change: [0.1175, null]
    stop_force: [33.595, null]
    trend: [-0.1465, null]
    probe_mid: [null, 0.6885]
    probe_kept: [0.040999999999999995, 0.507]
    force: [43.675, 420.595]
  votes: {still: 1000}
  support: 15
- if:
    peak_cos: [0.6705000000000001, 0.9855]
    change: [0.1175, null]
    stop_force: [33.595, null]
    trend: [-0.1465, null]
    probe_mid: [null, 0.6885]
    probe_kept: [0.040999999999999995, 0.507]
    force: [420.595, null]
  votes: {moving: 1000}
  support: 1
- if:
    peak_cos: [0.6705000000000001, 0.9855]
    change: [0.1175, null]
    stop_force: [33.595, null]
    trend: [-0.1465, null]
    probe_mid: [null, 0.6885]
    probe_kept: [0.507, null]
  votes: {moving: 1000}
  support: 3
- if:
    peak_cos: [0.6705000000000001, 0.9855]
    change: [0.1175, null]
    stop_force: [33.595, null]
    trend: [-0.1465, null]
    probe_mid: [0.6885, null]
  votes: {moving: 946, still: 54}
  support: 37
- if:
    peak_cos: [0.9855, null]
    probe_hold: [null, 0.1465]
    probe_first: [null, 2.52]
  votes: {moving: 1000}
  support: 3
- if:
    peak_cos: [0.9855, null]
    probe_hold: [null, 0.1465]
    probe_first: [2.52, null]
    probe_peak: [null, 1.2559999999999998]
    onset_cos: [null, 0.9904999999999999]
    rise: [null, 94.955]
    operation: [null, 1.0]
  votes: {moving: 250, still: 750}
  support: 8
- if:
    peak_cos: [0.9855, null]
    probe_hold: [null, 0.1465]
    probe_first: [2.52, null]
    probe_peak: [null, 1.2559999999999998]
    onset_cos: [null, 0.9904999999999999]
    rise: [null, 94.955]
    operation: [1.0, null]
  votes: {still: 1000}
  support: 23
- if:
    peak_cos: [0.9855, null]
    probe_hold: [null, 0.1465]
    probe_first: [2.52, null]
    probe_peak: [null, 1.2559999999999998]
    onset_cos: [null, 0.959]
    rise: [94.955, null]
  votes: {moving: 1000}
  support: 6
- if:
    peak_cos: [0.9855, null]
    probe_hold: [null, 0.1465]
    probe_first: [2.52, null]
    probe_peak: [null, 1.2559999999999998]
    onset_cos: [0.959, 0.9904999999999999]
    rise: [94.955, null]
  votes: {moving: 364, still: 636}
  support: 11
- if:
    peak_cos: [0.9855, null]
    probe_hold: [null, 0.1465]
    probe_first: [2.52, null]
    probe_peak: [null, 1.2559999999999998]
    onset_cos: [0.9904999999999999, null]
    push_kept: [null, 1.3725]
  votes: {still: 1000}
  support: 456
- if:
    peak_cos: [0.9855, null]
    probe_hold: [null, 0.1465]
    probe_first: [2.52, null]
    probe_peak: [null, 1.2559999999999998]
    onset_cos: [0.9904999999999999, null]
    push_kept: [1.3725, null]
  votes: {moving: 1000}
  support: 1
- if:
    peak_cos: [0.9855, null]
    probe_hold: [null, 0.1465]
    probe_first: [2.52, null]
    probe_peak: [1.2559999999999998, null]
    turn_cos: [null, 0.9265]
  votes: {moving: 1000}
  support: 4
- if:
    peak_cos: [0.9855, null]
    probe_hold: [null, 0.1465]
    probe_first: [2.52, null]
    probe_peak: [1.2559999999999998, null]
    turn_cos: [0.9265, null]
  votes: {still: 1000}
  support: 3
- if:
    peak_cos: [0.9855, null]
    probe_hold: [0.1465, null]
    probe_first: [null, 68.68]
    stop_force: [null, 29.915]
  votes: {moving: 1000}
  support: 1
- if:
    peak_cos: [0.9855, null]
    probe_hold: [0.1465, null]
    probe_first: [null, 68.68]
    stop_force: [29.915, null]
  votes: {still: 1000}
  support: 11
- if:
    peak_cos: [0.9855, null]
    probe_hold: [0.1465, null]
    probe_first: [68.68, null]
  votes: {moving: 1000}
  support: 25
- if:
    onset_cos: [null, 0.9915]
    peak_cos: [null, 0.4135]
    lateral_share: [null, 0.2145]
    operation: [null, 0.5]
    stop_force: [null, 45.45]
  votes: {moving: 750, still: 250}
  support: 4
- if:
    onset_cos: [null, 0.9915]
    peak_cos: [null, 0.4135]
    lateral_share: [null, 0.2145]
    operation: [null, 0.5]
    stop_force: [45.45, null]
  votes: {still: 1000}
  support: 9
- if:
    onset_cos: [null, 0.9915]
    peak_cos: [null, 0.4135]
    lateral_share: [null, 0.2145]
    operation: [0.5, null]
  votes: {moving: 948, still: 52}
  support: 58
- if:
    onset_cos: [null, 0.9915]
    peak_cos: [null, 0.4135]
    lateral_share: [0.2145, null]
    stop_force: [null, 28.54]
    probe_mid: [null, 3.343]
  votes: {moving: 902, still: 98}
  support: 61
- if:
    onset_cos: [null, 0.9915]
    peak_cos: [null, 0.4135]
    lateral_share: [0.2145, null]
    stop_force: [null, 28.54]
    probe_mid: [3.343, null]
  votes: {still: 1000}
  support: 1
- if:
    onset_cos: [null, 0.7010000000000001]
    peak_cos: [null, 0.4135]
    lateral_share: [0.2145, null]
    stop_force: [28.54, null]
    probe_hold: [null, 2.8935]
  votes: {moving: 996, still: 4}
  support: 556
- if:
    onset_cos: [0.7010000000000001, 0.9915]
    peak_cos: [null, 0.4135]
    lateral_share: [0.2145, null]
    stop_force: [28.54, null]
    probe_hold: [null, 2.8935]
  votes: {still: 1000}
  support: 1
- if:
    onset_cos: [null, 0.9915]
    peak_cos: [null, 0.4135]
    lateral_share: [0.2145, null]
    stop_force: [28.54, null]
    probe_hold: [2.8935, null]
  votes: {moving: 500, still: 500}
  support: 4
- if:
    onset_cos: [null, 0.9490000000000001]
    peak_cos: [0.4135, null]
    change: [null, 0.12]
    probe_mid: [null, 0.0455]
    probe_hold: [null, 0.5025000000000001]
    lateral_share: [null, 0.20750000000000002]
  votes: {still: 1000}
  support: 5
- if:
    onset_cos: [null, 0.9490000000000001]
    peak_cos: [0.4135, null]
    change: [null, 0.0325]
    probe_mid: [null, 0.0455]
    probe_hold: [null, 0.5025000000000001]
    lateral_share: [0.20750000000000002, null]
  votes: {still: 1000}
  support: 2
- if:
    onset_cos: [null, 0.9490000000000001]
    peak_cos: [0.4135, null]
    change: [0.0325, 0.12]
    probe_mid: [null, 0.0455]
    probe_hold: [null, 0.5025000000000001]
    lateral_share: [0.20750000000000002, null]
  votes: {moving: 1000}
  support: 9
- if:
    onset_cos: [null, 0.8305]
    peak_cos: [0.4135, 0.6355]
    change: [null, 0.12]
    probe_mid: [0.0455, 0.88]
    probe_hold: [null, 0.5025000000000001]
    operation: [null, 1.5]
  votes: {still: 1000}
  support: 9
- if:
    onset_cos: [0.8305, 0.9490000000000001]
    peak_cos: [0.4135, 0.6355]
    change: [null, 0.12]
    probe_mid: [0.0455, 0.88]
    probe_hold: [null, 0.5025000000000001]
    operation: [null, 1.5]
  votes: {moving: 1000}
  support: 1
- if:
    onset_cos: [null, 0.9490000000000001]
    peak_cos: [0.6355, null]
    change: [null, 0.12]
    probe_mid: [0.0455, 0.88]
    probe_hold: [null, 0.5025000000000001]
    operation: [null, 1.5]
  votes: {still: 1000}
  support: 114
- if:
    onset_cos: [null, 0.9490000000000001]
    peak_cos: [0.4135, null]
    change: [null, 0.12]
    probe_mid: [0.0455, 0.88]
    probe_hold: [null, 0.5025000000000001]
    operation: [1.5, null]
    push_kept: [null, 1.01]
    axis_cos: [null, 0.995]
  votes: {moving: 500, still: 500}
  support: 2
- if:
    onset_cos: [null, 0.9490000000000001]
    peak_cos: [0.4135, null]
    change: [null, 0.12]
    probe_mid: [0.0455, 0.88]
    probe_hold: [null, 0.5025000000000001]
    operation: [1.5, null]
    push_kept: [null, 1.01]
    axis_cos: [0.995, null]
  votes: {still: 1000}
  support: 10
- if:
    onset_cos: [null, 0.9490000000000001]
    peak_cos: [0.4135, null]
    change: [null, 0.12]
    probe_mid: [0.0455, 0.88]
    probe_hold: [null, 0.5025000000000001]
    operation: [1.5, null]
    push_kept: [1.01, null]
  votes: {moving: 1000}
  support: 2
- if:
    onset_cos: [0.9490000000000001, 0.9915]
    peak_cos: [0.4135, null]
    change: [null, 0.12]
    probe_mid: [null, 0.88]
    probe_hold: [null, 0.5025000000000001]
    force: [null, 328.58500000000004]
    operation: [null, 1.0]
    rise: [null, 14.969999999999999]
  votes: {moving: 1000}
  support: 8
- if:
    onset_cos: [0.9490000000000001, 0.9915]
    peak_cos: [0.4135, null]
    change: [null, 0.12]
    probe_mid: [null, 0.88]
    probe_hold: [null, 0.5025000000000001]
    force: [null, 328.58500000000004]
    operation: [null, 1.0]
    rise: [14.969999999999999, null]
  votes: {moving: 294, still: 706}
  support: 17
- if:
    onset_cos: [0.9490000000000001, 0.9915]
    peak_cos: [0.4135, null]
    change: [null, 0.12]
    probe_mid: [null, 0.88]
    probe_hold: [null, 0.5025000000000001]
    force: [null, 328.58500000000004]
    operation: [1.0, null]
    probe_peak: [null, 1.2149999999999999]
  votes: {still: 1000}
  support: 19
- if:
    onset_cos: [0.9490000000000001, 0.9915]
    peak_cos: [0.4135, null]
    change: [null, 0.12]
    probe_mid: [null, 0.88]
    probe_hold: [null, 0.5025000000000001]
    force: [null, 328.58500000000004]
    operation: [1.0, null]
    probe_peak: [1.2149999999999999, null]
  votes: {moving: 1000}
  support: 1
- if:
    onset_cos: [0.9490000000000001, 0.9915]
    peak_cos: [0.4135, null]
    change: [null, 0.12]
    probe_mid: [null, 0.88]
    probe_hold: [null, 0.5025000000000001]
    force: [328.58500000000004, null]
  votes: {moving: 913, still: 87}
  support: 23
- if:
    onset_cos: [null, 0.9915]
    peak_cos: [0.4135, null]
    change: [null, 0.12]
    probe_mid: [null, 0.88]
    probe_hold: [0.5025000000000001, null]
    lateral_share: [null, 0.8185]
  votes: {moving: 1000}
  support: 23
- if:
    onset_cos: [null, 0.9915]
    peak_cos: [0.4135, null]
    change: [null, 0.12]
    probe_mid: [null, 0.88]
    probe_hold: [0.5025000000000001, null]
    lateral_share: [0.8185, null]
  votes: {still: 1000}
  support: 7
- if:
    onset_cos: [null, 0.9915]
    peak_cos: [0.4135, null]
    change: [null, 0.12]
    probe_mid: [0.88, null]
    operation: [null, 1.5]
    force: [null, 21.715]
  votes: {still: 1000}
  support: 1
- if:
    onset_cos: [null, 0.9915]
    peak_cos: [0.4135, null]
    change: [null, 0.12]
    probe_mid: [0.88, null]
    operation: [null, 1.5]
    force: [21.715, 147.85500000000002]
    trend: [null, -0.077]
  votes: {still: 1000}
  support: 1
- if:
    onset_cos: [null, 0.9915]
    peak_cos: [0.4135, null]
    change: [null, 0.12]
    probe_mid: [0.88, null]
    operation: [null, 1.5]
    force: [21.715, 147.85500000000002]
    trend: [-0.077, null]
  votes: {moving: 1000}
  support: 41
- if:
    onset_cos: [null, 0.873]
    peak_cos: [0.4135, 0.6965]
    change: [null, 0.12]
    probe_mid: [0.88, null]
    operation: [null, 1.5]
    force: [147.85500000000002, null]
  votes: {moving: 1000}
  support: 5
- if:
    onset_cos: [null, 0.873]
    peak_cos: [0.6965, null]
    change: [null, 0.12]
    probe_mid: [0.88, null]
    operation: [null, 1.5]
    force: [147.85500000000002, null]
    probe_kept: [null, 1.0175]
    lateral_share: [null, 0.437]
  votes: {moving: 375, still: 625}
  support: 8
- if:
    onset_cos: [null, 0.873]
    peak_cos: [0.6965, null]
    change: [null, 0.12]
    probe_mid: [0.88, null]
    operation: [null, 1.5]
    force: [147.85500000000002, null]
    probe_kept: [null, 1.0175]
    lateral_share: [0.437, null]
  votes: {still: 1000}
  support: 18
- if:
    onset_cos: [null, 0.873]
    peak_cos: [0.6965, null]
    change: [null, 0.12]
    probe_mid: [0.88, null]
    operation: [null, 1.5]
    force: [147.85500000000002, null]
    probe_kept: [1.0175, null]
  votes: {moving: 1000}
  support: 2
- if:
    onset_cos: [0.873, 0.9915]
    peak_cos: [0.4135, null]
    change: [null, 0.12]
    probe_mid: [0.88, null]
    operation: [null, 1.5]
    force: [147.85500000000002, null]
  votes: {moving: 1000}
  support: 5
- if:
    onset_cos: [null, 0.9915]
    peak_cos: [0.4135, null]
    change: [null, 0.12]
    probe_mid: [0.88, null]
    operation: [1.5, null]
  votes: {moving: 1000}
  support: 21
- if:
    onset_cos: [null, 0.9915]
    peak_cos: [0.4135, null]
    change: [0.12, null]
    rise: [null, 105.41]
    turn_cos: [null, 0.9955]
    axis_cos: [null, -0.469]
    force: [null, 28.93]
  votes: {still: 1000}
  support: 13
- if:
    onset_cos: [null, 0.9915]
    peak_cos: [0.4135, null]
    change: [0.12, null]
    rise: [null, 105.41]
    turn_cos: [null, 0.9955]
    axis_cos: [null, -0.469]
    force: [28.93, null]
  votes: {moving: 1000}
  support: 4
- if:
    onset_cos: [null, 0.9915]
    peak_cos: [0.4135, null]
    change: [0.12, null]
    rise: [null, 105.41]
    turn_cos: [null, 0.927]
    axis_cos: [-0.469, null]
  votes: {moving: 1000}
  support: 42
- if:
    onset_cos: [null, 0.7775]
    peak_cos: [0.4135, null]
    change: [0.12, null]
    rise: [null, 105.41]
    turn_cos: [0.927, 0.9955]
    axis_cos: [-0.469, 0.0315]
    probe_kept: [null, 0.39899999999999997]
  votes: {moving: 1000}
  support: 1
- if:
    onset_cos: [null, 0.7775]
    peak_cos: [0.4135, null]
    change: [0.12, null]
    rise: [null, 105.41]
    turn_cos: [0.927, 0.9955]
    axis_cos: [0.0315, null]
    probe_kept: [null, 0.39899999999999997]
  votes: {still: 1000}
  support: 5
- if:
    onset_cos: [0.7775, 0.9915]
    peak_cos: [0.4135, null]
    change: [0.12, null]
    rise: [null, 105.41]
    turn_cos: [0.927, 0.9955]
    axis_cos: [-0.469, null]
    probe_kept: [null, 0.39899999999999997]
  votes: {moving: 750, still: 250}
  support: 12
- if:
    onset_cos: [null, 0.9915]
    peak_cos: [0.4135, null]
    change: [0.12, null]
    rise: [null, 105.41]
    turn_cos: [0.927, 0.9955]
    axis_cos: [-0.469, null]
    probe_kept: [0.39899999999999997, null]
  votes: {moving: 1000}
  support: 24
- if:
    onset_cos: [null, 0.9915]
    peak_cos: [0.4135, null]
    change: [0.12, null]
    rise: [null, 105.41]
    turn_cos: [0.9955, null]
    probe_follow: [null, 0.096]
  votes: {moving: 1000}
  support: 2
- if:
    onset_cos: [null, 0.9915]
    peak_cos: [0.4135, null]
    change: [0.12, 0.29500000000000004]
    rise: [null, 105.41]
    turn_cos: [0.9955, null]
    probe_follow: [0.096, null]
  votes: {still: 1000}
  support: 13
- if:
    onset_cos: [null, 0.9915]
    peak_cos: [0.4135, null]
    change: [0.29500000000000004, null]
    rise: [null, 105.41]
    turn_cos: [0.9955, null]
    probe_follow: [0.096, null]
  votes: {moving: 1000}
  support: 1
- if:
    onset_cos: [null, 0.9915]
    peak_cos: [0.4135, null]
    change: [0.12, 0.1485]
    rise: [105.41, null]
    force: [null, 218.03]
  votes: {still: 1000}
  support: 2
- if:
    onset_cos: [null, 0.9915]
    peak_cos: [0.4135, null]
    change: [0.12, 0.1485]
    rise: [105.41, null]
    force: [218.03, null]
  votes: {moving: 1000}
  support: 15
- if:
    onset_cos: [null, 0.9915]
    peak_cos: [0.4135, null]
    change: [0.1485, null]
    rise: [105.41, null]
  votes: {moving: 1000}
  support: 73
- if:
    onset_cos: [0.9915, null]
    probe_hold: [null, 0.14900000000000002]
    change: [null, 0.0805]
  votes: {still: 1000}
  support: 366
- if:
    onset_cos: [0.9915, null]
    probe_hold: [null, 0.14900000000000002]
    change: [0.0805, null]
    axis_cos: [null, 0.9535]
  votes: {moving: 1000}
  support: 6
- if:
    onset_cos: [0.9915, null]
    probe_hold: [null, 0.14900000000000002]
    change: [0.0805, null]
    axis_cos: [0.9535, null]
    rise: [null, 156.535]
  votes: {still: 1000}
  support: 112
- if:
    onset_cos: [0.9915, null]
    probe_hold: [null, 0.14900000000000002]
    change: [0.0805, null]
    axis_cos: [0.9535, null]
    rise: [156.535, null]
  votes: {moving: 1000}
  support: 7
- if:
    onset_cos: [0.9915, null]
    probe_hold: [0.14900000000000002, null]
    push_kept: [null, 1.0]
  votes: {moving: 200, still: 800}
  support: 15
- if:
    onset_cos: [0.9915, null]
    probe_hold: [0.14900000000000002, null]
    push_kept: [1.0, null]
  votes: {moving: 1000}
  support: 10
- if:
    change: [null, 0.1885]
    probe_kept: [null, 0.552]
    turn_cos: [null, 0.9644999999999999]
    peak_cos: [null, 0.997]
    probe_follow: [null, 0.902]
    probe_mid: [null, 0.0005]
  votes: {moving: 895, still: 105}
  support: 57
- if:
    change: [null, 0.1885]
    probe_kept: [null, 0.552]
    turn_cos: [null, 0.9644999999999999]
    peak_cos: [null, 0.997]
    probe_follow: [null, 0.902]
    probe_mid: [0.0005, null]
  votes: {moving: 1000}
  support: 53
- if:
    change: [null, 0.1885]
    probe_kept: [null, 0.552]
    turn_cos: [null, 0.9644999999999999]
    peak_cos: [null, 0.8415]
    probe_follow: [0.902, null]
    stop_force: [null, 120.58]
  votes: {moving: 1000}
  support: 1
- if:
    change: [null, 0.1885]
    probe_kept: [null, 0.552]
    turn_cos: [null, 0.9644999999999999]
    peak_cos: [null, 0.8415]
    probe_follow: [0.902, null]
    stop_force: [120.58, null]
  votes: {still: 1000}
  support: 22
- if:
    change: [null, 0.1885]
    probe_kept: [null, 0.552]
    turn_cos: [null, 0.9644999999999999]
    peak_cos: [0.8415, 0.997]
    probe_follow: [0.902, null]
  votes: {moving: 1000}
  support: 4
- if:
    change: [null, 0.1885]
    probe_kept: [null, 0.552]
    turn_cos: [null, 0.9644999999999999]
    peak_cos: [0.997, null]
    probe_first: [null, 345.52]
  votes: {still: 1000}
  support: 27
- if:
    change: [null, 0.1885]
    probe_kept: [null, 0.552]
    turn_cos: [null, 0.9644999999999999]
    peak_cos: [0.997, null]
    probe_first: [345.52, null]
  votes: {moving: 500, still: 500}
  support: 2
- if:
    change: [null, 0.1885]
    probe_kept: [null, 0.552]
    turn_cos: [0.9644999999999999, null]
    onset_cos: [null, 0.6205]
    peak_cos: [null, 0.10699999999999998]
  votes: {moving: 1000}
  support: 41
- if:
    change: [null, 0.1885]
    probe_kept: [null, 0.552]
    turn_cos: [0.9644999999999999, null]
    onset_cos: [null, 0.6205]
    peak_cos: [0.10699999999999998, 0.9964999999999999]
  votes: {moving: 607, still: 393}
  support: 28
- if:
    change: [null, 0.1885]
    probe_kept: [null, 0.552]
    turn_cos: [0.9644999999999999, null]
    onset_cos: [null, 0.6205]
    peak_cos: [0.9964999999999999, null]
  votes: {still: 1000}
  support: 11
- if:
    change: [null, 0.1885]
    probe_kept: [null, 0.552]
    turn_cos: [0.9644999999999999, null]
    onset_cos: [0.6205, 0.9975]
    operation: [null, 1.5]
    probe_peak: [null, 0.9715]
    axis_cos: [null, 0.9684999999999999]
  votes: {still: 1000}
  support: 5
- if:
    change: [null, 0.1885]
    probe_kept: [null, 0.552]
    turn_cos: [0.9644999999999999, null]
    onset_cos: [0.6205, 0.9975]
    operation: [null, 1.5]
    probe_peak: [null, 0.9715]
    axis_cos: [0.9684999999999999, null]
  votes: {moving: 1000}
  support: 4
- if:
    change: [null, 0.1885]
    probe_kept: [null, 0.0035]
    turn_cos: [0.9644999999999999, null]
    onset_cos: [0.6205, 0.9975]
    operation: [null, 1.5]
    probe_peak: [0.9715, 1.278]
    trend: [null, 0.069]
  votes: {still: 1000}
  support: 9
- if:
    change: [null, 0.1885]
    probe_kept: [null, 0.0035]
    turn_cos: [0.9644999999999999, null]
    onset_cos: [0.6205, 0.9975]
    operation: [null, 1.5]
    probe_peak: [0.9715, 1.278]
    trend: [0.069, null]
  votes: {moving: 667, still: 333}
  support: 3
- if:
    change: [null, 0.1885]
    probe_kept: [0.0035, 0.552]
    turn_cos: [0.9644999999999999, null]
    onset_cos: [0.6205, 0.9975]
    operation: [null, 1.5]
    probe_peak: [0.9715, 1.278]
    probe_mid: [null, 0.0465]
    probe_follow: [null, 0.3075]
  votes: {moving: 600, still: 400}
  support: 5
- if:
    change: [null, 0.1885]
    probe_kept: [0.0035, 0.552]
    turn_cos: [0.9644999999999999, null]
    onset_cos: [0.6205, 0.9975]
    operation: [null, 1.5]
    probe_peak: [0.9715, 1.278]
    probe_mid: [null, 0.0465]
    probe_follow: [0.3075, null]
  votes: {still: 1000}
  support: 20
- if:
    change: [null, 0.1885]
    probe_kept: [0.0035, 0.552]
    turn_cos: [0.9644999999999999, null]
    onset_cos: [0.6205, 0.9975]
    operation: [null, 1.5]
    probe_peak: [0.9715, 1.278]
    probe_mid: [0.0465, null]
  votes: {still: 1000}
  support: 177
- if:
    change: [null, 0.1885]
    probe_kept: [null, 0.552]
    turn_cos: [0.9644999999999999, null]
    onset_cos: [0.6205, 0.9975]
    operation: [null, 1.5]
    probe_peak: [1.278, null]
  votes: {moving: 714, still: 286}
  support: 7
- if:
    change: [null, 0.1885]
    probe_kept: [null, 0.552]
    turn_cos: [0.9644999999999999, null]
    onset_cos: [0.6205, 0.9975]
    operation: [1.5, null]
    probe_follow: [null, 0.8445]
    probe_first: [null, 588.175]
    peak_cos: [null, 0.4515]
  votes: {moving: 1000}
  support: 1
- if:
    change: [null, 0.1885]
    probe_kept: [null, 0.552]
    turn_cos: [0.9644999999999999, null]
    onset_cos: [0.6205, 0.9975]
    operation: [1.5, null]
    probe_follow: [null, 0.8445]
    probe_first: [null, 588.175]
    peak_cos: [0.4515, null]
  votes: {still: 1000}
  support: 58
- if:
    change: [null, 0.1885]
    probe_kept: [null, 0.552]
    turn_cos: [0.9644999999999999, null]
    onset_cos: [0.6205, 0.9975]
    operation: [1.5, null]
    probe_follow: [null, 0.8445]
    probe_first: [588.175, null]
  votes: {moving: 1000}
  support: 3
- if:
    change: [null, 0.1885]
    probe_kept: [null, 0.552]
    turn_cos: [0.9644999999999999, null]
    onset_cos: [0.6205, 0.9975]
    operation: [1.5, null]
    probe_follow: [0.8445, null]
    lateral_share: [null, 0.0435]
  votes: {still: 1000}
  support: 1
- if:
    change: [null, 0.1885]
    probe_kept: [null, 0.552]
    turn_cos: [0.9644999999999999, null]
    onset_cos: [0.6205, 0.9975]
    operation: [1.5, null]
    probe_follow: [0.8445, null]
    lateral_share: [0.0435, null]
  votes: {moving: 1000}
  support: 21
- if:
    change: [null, 0.1885]
    probe_kept: [null, 0.552]
    turn_cos: [0.9644999999999999, null]
    onset_cos: [0.9975, null]
    push_kept: [null, 0.024]
  votes: {moving: 1000}
  support: 1
- if:
    change: [null, 0.1885]
    probe_kept: [null, 0.552]
    turn_cos: [0.9644999999999999, null]
    onset_cos: [0.9975, null]
    push_kept: [0.024, null]
    probe_hold: [null, 0.14900000000000002]
  votes: {still: 1000}
  support: 298
- if:
    change: [null, 0.1885]
    probe_kept: [null, 0.552]
    turn_cos: [0.9644999999999999, null]
    onset_cos: [0.9975, null]
    push_kept: [0.024, null]
    probe_hold: [0.14900000000000002, null]
  votes: {moving: 1000}
  support: 1
- if:
    change: [null, 0.1885]
    probe_kept: [0.552, null]
    axis_cos: [null, -0.985]
  votes: {still: 1000}
  support: 17
- if:
    change: [null, 0.1885]
    probe_kept: [0.552, null]
    axis_cos: [-0.985, null]
    stop_force: [null, 107.32499999999999]
    probe_follow: [null, 0.9455]
  votes: {still: 1000}
  support: 4
- if:
    change: [null, 0.1885]
    probe_kept: [0.552, null]
    axis_cos: [-0.985, null]
    stop_force: [null, 107.32499999999999]
    probe_follow: [0.9455, null]
    probe_mid: [null, 2.1155]
  votes: {moving: 1000}
  support: 261
- if:
    change: [null, 0.1885]
    probe_kept: [0.552, null]
    axis_cos: [-0.985, null]
    stop_force: [null, 107.32499999999999]
    probe_follow: [0.9455, null]
    probe_mid: [2.1155, null]
    force: [null, 54.730000000000004]
  votes: {still: 1000}
  support: 4
- if:
    change: [null, 0.1885]
    probe_kept: [0.552, null]
    axis_cos: [-0.985, null]
    stop_force: [null, 107.32499999999999]
    probe_follow: [0.9455, null]
    probe_mid: [2.1155, null]
    force: [54.730000000000004, null]
  votes: {moving: 1000}
  support: 3
- if:
    change: [null, 0.1885]
    probe_kept: [0.552, null]
    axis_cos: [-0.985, null]
    stop_force: [107.32499999999999, null]
    trend: [null, 0.028]
    peak_cos: [null, -0.0405]
  votes: {moving: 1000}
  support: 52
- if:
    change: [null, 0.1885]
    probe_kept: [0.552, null]
    axis_cos: [-0.985, 0.026500000000000003]
    stop_force: [107.32499999999999, null]
    trend: [null, 0.028]
    peak_cos: [-0.0405, null]
    force: [null, 494.35]
    probe_mid: [null, 0.9855]
  votes: {still: 1000}
  support: 6
- if:
    change: [null, 0.1885]
    probe_kept: [0.552, null]
    axis_cos: [-0.985, 0.026500000000000003]
    stop_force: [107.32499999999999, null]
    trend: [null, 0.028]
    peak_cos: [-0.0405, null]
    force: [null, 494.35]
    probe_mid: [0.9855, null]
  votes: {moving: 1000}
  support: 1
- if:
    change: [null, 0.1885]
    probe_kept: [0.552, null]
    axis_cos: [0.026500000000000003, null]
    stop_force: [107.32499999999999, null]
    trend: [null, 0.028]
    peak_cos: [-0.0405, null]
    force: [null, 494.35]
    turn_cos: [null, 0.829]
  votes: {still: 1000}
  support: 2
- if:
    change: [null, 0.1885]
    probe_kept: [0.552, null]
    axis_cos: [0.026500000000000003, null]
    stop_force: [107.32499999999999, null]
    trend: [null, 0.028]
    peak_cos: [-0.0405, null]
    force: [null, 430.21500000000003]
    turn_cos: [0.829, null]
  votes: {moving: 1000}
  support: 10
- if:
    change: [null, 0.1885]
    probe_kept: [0.552, null]
    axis_cos: [0.026500000000000003, null]
    stop_force: [107.32499999999999, null]
    trend: [null, 0.028]
    peak_cos: [-0.0405, null]
    force: [430.21500000000003, 494.35]
    turn_cos: [0.829, null]
  votes: {still: 1000}
  support: 1
- if:
    change: [null, 0.1885]
    probe_kept: [0.552, null]
    axis_cos: [-0.985, null]
    stop_force: [107.32499999999999, null]
    trend: [null, 0.028]
    peak_cos: [-0.0405, null]
    force: [494.35, null]
  votes: {moving: 1000}
  support: 8
- if:
    change: [null, 0.1885]
    probe_kept: [0.552, 1.016]
    axis_cos: [-0.985, null]
    stop_force: [107.32499999999999, null]
    trend: [0.028, null]
    lateral_share: [null, 0.3605]
  votes: {moving: 1000}
  support: 4
- if:
    change: [null, 0.1885]
    probe_kept: [0.552, 1.016]
    axis_cos: [-0.985, null]
    stop_force: [107.32499999999999, null]
    trend: [0.028, null]
    lateral_share: [0.3605, null]
    peak_cos: [null, 0.654]
    push_kept: [null, 0.5409999999999999]
  votes: {still: 1000}
  support: 1
- if:
    change: [null, 0.1885]
    probe_kept: [0.552, 1.016]
    axis_cos: [-0.985, null]
    stop_force: [107.32499999999999, null]
    trend: [0.028, null]
    lateral_share: [0.3605, null]
    peak_cos: [null, 0.654]
    push_kept: [0.5409999999999999, null]
  votes: {moving: 1000}
  support: 5
- if:
    change: [null, 0.1885]
    probe_kept: [0.552, 1.016]
    axis_cos: [-0.985, null]
    stop_force: [107.32499999999999, null]
    trend: [0.028, null]
    lateral_share: [0.3605, null]
    peak_cos: [0.654, null]
    probe_first: [null, 109.725]
  votes: {moving: 1000}
  support: 1
- if:
    change: [null, 0.1885]
    probe_kept: [0.552, 1.016]
    axis_cos: [-0.985, null]
    stop_force: [107.32499999999999, null]
    trend: [0.028, null]
    lateral_share: [0.3605, null]
    peak_cos: [0.654, null]
    probe_first: [109.725, 871.1949999999999]
  votes: {still: 1000}
  support: 16
- if:
    change: [null, 0.1885]
    probe_kept: [0.552, 1.016]
    axis_cos: [-0.985, null]
    stop_force: [107.32499999999999, null]
    trend: [0.028, null]
    lateral_share: [0.3605, null]
    peak_cos: [0.654, null]
    probe_first: [871.1949999999999, null]
  votes: {moving: 1000}
  support: 1
- if:
    change: [null, 0.1885]
    probe_kept: [1.016, null]
    axis_cos: [-0.985, null]
    stop_force: [107.32499999999999, null]
    trend: [0.028, null]
  votes: {moving: 1000}
  support: 7
- if:
    change: [0.1885, null]
    peak_cos: [null, 0.6034999999999999]
  votes: {moving: 995, still: 5}
  support: 374
- if:
    change: [0.1885, null]
    peak_cos: [0.6034999999999999, 0.81]
    onset_cos: [null, 0.9844999999999999]
    force: [null, 97.63]
    lateral_share: [null, 0.55]
  votes: {still: 1000}
  support: 24
- if:
    change: [0.1885, 0.269]
    peak_cos: [0.6034999999999999, 0.81]
    onset_cos: [null, 0.9844999999999999]
    force: [null, 97.63]
    lateral_share: [0.55, null]
  votes: {still: 1000}
  support: 1
- if:
    change: [0.269, null]
    peak_cos: [0.6034999999999999, 0.81]
    onset_cos: [null, 0.9844999999999999]
    force: [null, 97.63]
    lateral_share: [0.55, null]
  votes: {moving: 1000}
  support: 7
- if:
    change: [0.1885, null]
    peak_cos: [0.81, null]
    onset_cos: [null, 0.9844999999999999]
    force: [null, 97.63]
  votes: {moving: 947, still: 53}
  support: 19
- if:
    change: [0.1885, null]
    peak_cos: [0.6034999999999999, null]
    onset_cos: [null, 0.9844999999999999]
    force: [97.63, null]
    lateral_share: [null, 0.9139999999999999]
  votes: {moving: 1000}
  support: 52
- if:
    change: [0.1885, null]
    peak_cos: [0.6034999999999999, null]
    onset_cos: [null, 0.9844999999999999]
    force: [97.63, null]
    lateral_share: [0.9139999999999999, null]
  votes: {still: 1000}
  support: 1
- if:
    change: [0.1885, null]
    peak_cos: [0.6034999999999999, null]
    onset_cos: [0.9844999999999999, null]
    probe_follow: [null, 0.877]
    axis_cos: [null, 0.9535]
  votes: {moving: 1000}
  support: 3
- if:
    change: [0.1885, null]
    peak_cos: [0.6034999999999999, null]
    onset_cos: [0.9844999999999999, null]
    probe_follow: [null, 0.877]
    axis_cos: [0.9535, null]
  votes: {still: 1000}
  support: 23
- if:
    change: [0.1885, null]
    peak_cos: [0.6034999999999999, null]
    onset_cos: [0.9844999999999999, null]
    probe_follow: [0.877, null]
  votes: {moving: 1000}
  support: 3
- if:
    onset_cos: [null, 0.9924999999999999]
    peak_cos: [null, 0.643]
    probe_kept: [null, 3.177]
    axis_cos: [null, -0.9995]
    change: [null, -0.499]
    stop_force: [null, 82.67500000000001]
  votes: {moving: 1000}
  support: 28
- if:
    onset_cos: [null, 0.9924999999999999]
    peak_cos: [null, 0.643]
    probe_kept: [null, 3.177]
    axis_cos: [null, -0.9995]
    change: [null, -0.499]
    stop_force: [82.67500000000001, null]
  votes: {moving: 250, still: 750}
  support: 12
- if:
    onset_cos: [null, 0.9924999999999999]
    peak_cos: [null, 0.643]
    probe_kept: [null, 3.177]
    axis_cos: [null, -0.9995]
    change: [-0.499, null]
  votes: {still: 1000}
  support: 3
- if:
    onset_cos: [null, 0.671]
    peak_cos: [null, 0.4155]
    probe_kept: [null, 3.177]
    axis_cos: [-0.9995, null]
  votes: {moving: 995, still: 5}
  support: 609
- if:
    onset_cos: [0.671, 0.9924999999999999]
    peak_cos: [null, 0.4155]
    probe_kept: [null, 3.177]
    axis_cos: [-0.9995, null]
  votes: {moving: 850, still: 150}
  support: 20
- if:
    onset_cos: [null, 0.9924999999999999]
    peak_cos: [0.4155, 0.531]
    probe_kept: [null, 3.177]
    axis_cos: [-0.9995, null]
    change: [null, 0.27849999999999997]
    lateral_share: [null, 0.6835]
    probe_hold: [null, 0.872]
  votes: {moving: 1000}
  support: 5
- if:
    onset_cos: [null, 0.9924999999999999]
    peak_cos: [0.531, 0.643]
    probe_kept: [null, 3.177]
    axis_cos: [-0.9995, null]
    change: [null, 0.27849999999999997]
    lateral_share: [null, 0.6835]
    probe_hold: [null, 0.872]
  votes: {moving: 200, still: 800}
  support: 5
- if:
    onset_cos: [null, 0.9924999999999999]
    peak_cos: [0.4155, 0.643]
    probe_kept: [null, 3.177]
    axis_cos: [-0.9995, null]
    change: [null, 0.27849999999999997]
    lateral_share: [null, 0.6835]
    probe_hold: [0.872, null]
  votes: {moving: 1000}
  support: 16
- if:
    onset_cos: [null, 0.9924999999999999]
    peak_cos: [0.4155, 0.643]
    probe_kept: [null, 3.177]
    axis_cos: [-0.9995, null]
    change: [null, 0.27849999999999997]
    lateral_share: [0.6835, null]
    force: [null, 210.685]
  votes: {still: 1000}
  support: 9
- if:
    onset_cos: [null, 0.9924999999999999]
    peak_cos: [0.4155, 0.643]
    probe_kept: [null, 3.177]
    axis_cos: [-0.9995, null]
    change: [null, 0.27849999999999997]
    lateral_share: [0.6835, null]
    force: [210.685, null]
  votes: {moving: 1000}
  support: 2
- if:
    onset_cos: [null, 0.9924999999999999]
    peak_cos: [0.4155, 0.643]
    probe_kept: [null, 3.177]
    axis_cos: [-0.9995, null]
    change: [0.27849999999999997, null]
  votes: {moving: 1000}
  support: 41
- if:
    onset_cos: [null, 0.9924999999999999]
    peak_cos: [null, 0.643]
    probe_kept: [3.177, null]
    stop_force: [null, 55.879999999999995]
  votes: {still: 1000}
  support: 8
- if:
    onset_cos: [null, 0.9924999999999999]
    peak_cos: [null, 0.643]
    probe_kept: [3.177, null]
    stop_force: [55.879999999999995, null]
  votes: {moving: 1000}
  support: 2
- if:
    onset_cos: [null, 0.824]
    peak_cos: [0.643, null]
    probe_kept: [null, 0.525]
    change: [null, 0.1095]
    operation: [null, 1.5]
  votes: {still: 1000}
  support: 110
- if:
    onset_cos: [0.824, 0.9924999999999999]
    peak_cos: [0.643, null]
    probe_kept: [null, 0.525]
    change: [null, 0.1095]
    operation: [null, 1.5]
    probe_follow: [null, 0.20850000000000002]
    axis_cos: [null, 0.987]
  votes: {moving: 1000}
  support: 11
- if:
    onset_cos: [0.824, 0.9924999999999999]
    peak_cos: [0.643, null]
    probe_kept: [null, 0.525]
    change: [null, 0.1095]
    operation: [null, 1.5]
    probe_follow: [null, 0.20850000000000002]
    axis_cos: [0.987, null]
  votes: {moving: 400, still: 600}
  support: 5
- if:
    onset_cos: [0.824, 0.9924999999999999]
    peak_cos: [0.643, null]
    probe_kept: [null, 0.525]
    change: [null, 0.1095]
    operation: [null, 1.5]
    probe_follow: [0.20850000000000002, null]
    probe_first: [null, 126.99000000000001]
  votes: {moving: 625, still: 375}
  support: 8
- if:
    onset_cos: [0.824, 0.9924999999999999]
    peak_cos: [0.643, null]
    probe_kept: [null, 0.525]
    change: [null, 0.1095]
    operation: [null, 1.5]
    probe_follow: [0.20850000000000002, null]
    probe_first: [126.99000000000001, null]
  votes: {still: 1000}
  support: 23
- if:
    onset_cos: [null, 0.9924999999999999]
    peak_cos: [0.643, null]
    probe_kept: [null, 0.525]
    change: [null, 0.1095]
    operation: [1.5, null]
    probe_first: [null, 438.58500000000004]
    probe_hold: [null, 0.158]
    trend: [null, 0.14]
  votes: {still: 1000}
  support: 50
- if:
    onset_cos: [null, 0.9924999999999999]
    peak_cos: [0.643, null]
    probe_kept: [null, 0.525]
    change: [null, 0.1095]
    operation: [1.5, null]
    probe_first: [null, 438.58500000000004]
    probe_hold: [null, 0.158]
    trend: [0.14, null]
  votes: {moving: 1000}
  support: 1
- if:
    onset_cos: [null, 0.9924999999999999]
    peak_cos: [0.643, null]
    probe_kept: [null, 0.525]
    change: [null, 0.1095]
    operation: [1.5, null]
    probe_first: [null, 438.58500000000004]
    probe_hold: [0.158, null]
  votes: {moving: 1000}
  support: 10
- if:
    onset_cos: [null, 0.9924999999999999]
    peak_cos: [0.643, null]
    probe_kept: [null, 0.525]
    change: [null, 0.1095]
    operation: [1.5, null]
    probe_first: [438.58500000000004, null]
  votes: {moving: 1000}
  support: 13
- if:
    onset_cos: [null, 0.9924999999999999]
    peak_cos: [0.643, null]
    probe_kept: [null, 0.525]
    change: [0.1095, null]
    rise: [null, 135.72]
    probe_first: [null, 1.495]
  votes: {still: 1000}
  support: 3
- if:
    onset_cos: [null, 0.9924999999999999]
    peak_cos: [0.643, null]
    probe_kept: [null, 0.525]
    change: [0.1095, null]
    rise: [null, 7.07]
    probe_first: [1.495, 6.42]
  votes: {still: 1000}
  support: 2
- if:
    onset_cos: [null, 0.9924999999999999]
    peak_cos: [0.643, null]
    probe_kept: [null, 0.525]
    change: [0.1095, null]
    rise: [7.07, 135.72]
    probe_first: [1.495, 6.42]
  votes: {moving: 1000}
  support: 19
- if:
    onset_cos: [null, 0.9924999999999999]
    peak_cos: [0.643, null]
    probe_kept: [null, 0.525]
    change: [0.1095, null]
    rise: [null, 135.72]
    probe_first: [6.42, 182.70999999999998]
    trend: [null, 0.605]
    probe_hold: [null, 0.091]
    turn_cos: [null, 0.0885]
  votes: {still: 1000}
  support: 18
- if:
    onset_cos: [null, 0.9924999999999999]
    peak_cos: [0.643, 0.974]
    probe_kept: [null, 0.525]
    change: [0.1095, null]
    rise: [null, 135.72]
    probe_first: [6.42, 182.70999999999998]
    trend: [null, 0.605]
    probe_hold: [null, 0.091]
    turn_cos: [0.0885, null]
    force: [null, 192.835]
    axis_cos: [null, -0.30000000000000004]
  votes: {still: 1000}
  support: 1
- if:
    onset_cos: [null, 0.9924999999999999]
    peak_cos: [0.643, 0.974]
    probe_kept: [null, 0.525]
    change: [0.1095, null]
    rise: [null, 135.72]
    probe_first: [6.42, 182.70999999999998]
    trend: [null, 0.605]
    probe_hold: [null, 0.091]
    turn_cos: [0.0885, null]
    force: [null, 192.835]
    axis_cos: [-0.30000000000000004, null]
  votes: {moving: 1000}
  support: 11
- if:
    onset_cos: [null, 0.9924999999999999]
    peak_cos: [0.643, 0.974]
    probe_kept: [null, 0.525]
    change: [0.1095, null]
    rise: [null, 135.72]
    probe_first: [6.42, 182.70999999999998]
    trend: [null, 0.605]
    probe_hold: [null, 0.091]
    turn_cos: [0.0885, null]
    force: [192.835, null]
  votes: {still: 1000}
  support: 1
- if:
    onset_cos: [null, 0.9924999999999999]
    peak_cos: [0.974, null]
    probe_kept: [null, 0.525]
    change: [0.1095, null]
    rise: [null, 135.72]
    probe_first: [6.42, 182.70999999999998]
    trend: [null, 0.605]
    probe_hold: [null, 0.091]
    turn_cos: [0.0885, null]
  votes: {still: 1000}
  support: 7
- if:
    onset_cos: [null, 0.9924999999999999]
    peak_cos: [0.643, null]
    probe_kept: [null, 0.525]
    change: [0.1095, null]
    rise: [null, 135.72]
    probe_first: [6.42, 182.70999999999998]
    trend: [null, 0.605]
    probe_hold: [0.091, null]
  votes: {still: 1000}
  support: 20
- if:
    onset_cos: [null, 0.9924999999999999]
    peak_cos: [0.643, null]
    probe_kept: [null, 0.525]
    change: [0.1095, null]
    rise: [null, 135.72]
    probe_first: [6.42, 182.70999999999998]
    trend: [0.605, null]
  votes: {moving: 1000}
  support: 6
- if:
    onset_cos: [null, 0.9924999999999999]
    peak_cos: [0.643, null]
    probe_kept: [null, 0.525]
    change: [0.1095, null]
    rise: [null, 135.72]
    probe_first: [182.70999999999998, null]
    turn_cos: [null, 0.9975]
  votes: {moving: 1000}
  support: 8
- if:
    onset_cos: [null, 0.9924999999999999]
    peak_cos: [0.643, null]
    probe_kept: [null, 0.525]
    change: [0.1095, null]
    rise: [null, 135.72]
    probe_first: [182.70999999999998, null]
    turn_cos: [0.9975, null]
  votes: {still: 1000}
  support: 1
- if:
    onset_cos: [null, 0.9924999999999999]
    peak_cos: [0.643, null]
    probe_kept: [null, 0.525]
    change: [0.1095, null]
    rise: [135.72, null]
    probe_first: [null, 686.2550000000001]
  votes: {moving: 1000}
  support: 47
- if:
    onset_cos: [null, 0.9924999999999999]
    peak_cos: [0.643, null]
    probe_kept: [null, 0.1225]
    change: [0.1095, null]
    rise: [135.72, null]
    probe_first: [686.2550000000001, null]
  votes: {still: 1000}
  support: 3
- if:
    onset_cos: [null, 0.9924999999999999]
    peak_cos: [0.643, null]
    probe_kept: [0.1225, 0.525]
    change: [0.1095, null]
    rise: [135.72, null]
    probe_first: [686.2550000000001, null]
  votes: {moving: 1000}
  support: 3
- if:
    onset_cos: [null, 0.9924999999999999]
    peak_cos: [0.643, 0.823]
    probe_kept: [0.525, null]
    force: [null, 137.51]
  votes: {moving: 1000}
  support: 47
- if:
    onset_cos: [null, 0.9924999999999999]
    peak_cos: [0.643, 0.823]
    probe_kept: [0.525, 1.0175]
    force: [137.51, null]
    axis_cos: [null, 0.7965]
    turn_cos: [null, 0.99]
  votes: {moving: 1000}
  support: 2
- if:
    onset_cos: [null, 0.9924999999999999]
    peak_cos: [0.643, 0.823]
    probe_kept: [0.525, 1.0175]
    force: [137.51, null]
    axis_cos: [null, 0.7965]
    turn_cos: [0.99, null]
    probe_hold: [null, 0.6890000000000001]
  votes: {moving: 667, still: 333}
  support: 3
- if:
    onset_cos: [null, 0.9924999999999999]
    peak_cos: [0.643, 0.823]
    probe_kept: [0.525, 1.0175]
    force: [137.51, null]
    axis_cos: [null, 0.7965]
    turn_cos: [0.99, null]
    probe_hold: [0.6890000000000001, null]
  votes: {still: 1000}
  support: 27
- if:
    onset_cos: [null, 0.9924999999999999]
    peak_cos: [0.643, 0.823]
    probe_kept: [0.525, 1.0175]
    force: [137.51, null]
    axis_cos: [0.7965, null]
  votes: {moving: 1000}
  support: 8
- if:
    onset_cos: [null, 0.9924999999999999]
    peak_cos: [0.643, 0.823]
    probe_kept: [1.0175, null]
    force: [137.51, null]
  votes: {moving: 1000}
  support: 13
- if:
    onset_cos: [null, 0.9924999999999999]
    peak_cos: [0.823, null]
    probe_kept: [0.525, null]
    probe_mid: [null, 6.307]
  votes: {moving: 1000}
  support: 63
- if:
    onset_cos: [null, 0.9924999999999999]
    peak_cos: [0.823, null]
    probe_kept: [0.525, null]
    probe_mid: [6.307, null]
  votes: {still: 1000}
  support: 2
- if:
    onset_cos: [0.9924999999999999, null]
    probe_kept: [null, 0.0605]
    probe_follow: [null, 0.1775]
    trend: [null, -0.1095]
    force: [null, 91.93]
  votes: {moving: 1000}
  support: 1
- if:
    onset_cos: [0.9924999999999999, null]
    probe_kept: [null, 0.0605]
    probe_follow: [null, 0.1775]
    trend: [null, -0.1095]
    force: [91.93, null]
  votes: {still: 1000}
  support: 64
- if:
    onset_cos: [0.9924999999999999, null]
    probe_kept: [null, 0.0605]
    probe_follow: [null, 0.1775]
    trend: [-0.1095, null]
    lateral_share: [null, 0.174]
  votes: {still: 1000}
  support: 7
- if:
    onset_cos: [0.9924999999999999, null]
    probe_kept: [null, 0.0605]
    probe_follow: [null, 0.1775]
    trend: [-0.1095, null]
    lateral_share: [0.174, null]
  votes: {moving: 800, still: 200}
  support: 5
- if:
    onset_cos: [0.9924999999999999, null]
    probe_kept: [null, 0.0605]
    probe_follow: [0.1775, null]
  votes: {still: 1000}
  support: 345
- if:
    onset_cos: [0.9924999999999999, 0.9984999999999999]
    probe_kept: [0.0605, null]
    lateral_share: [null, 0.1145]
  votes: {still: 1000}
  support: 17
- if:
    onset_cos: [0.9924999999999999, 0.9984999999999999]
    probe_kept: [0.0605, null]
    lateral_share: [0.1145, null]
    axis_cos: [null, 0.299]
  votes: {still: 1000}
  support: 2
- if:
    onset_cos: [0.9924999999999999, 0.9984999999999999]
    probe_kept: [0.0605, null]
    lateral_share: [0.1145, null]
    axis_cos: [0.299, null]
  votes: {moving: 1000}
  support: 9
- if:
    onset_cos: [0.9984999999999999, null]
    probe_kept: [0.0605, null]
  votes: {still: 1000}
  support: 15
- if:
    lateral_share: [null, 0.1755]
    trend: [null, -0.9844999999999999]
  votes: {moving: 776, still: 224}
  support: 58
- if:
    lateral_share: [null, 0.1755]
    trend: [-0.9844999999999999, null]
    probe_follow: [null, 0.9565]
    peak_cos: [null, 0.985]
    probe_peak: [null, 0.971]
  votes: {moving: 1000}
  support: 7
- if:
    lateral_share: [null, 0.1755]
    trend: [-0.9844999999999999, null]
    probe_follow: [null, 0.9565]
    peak_cos: [null, 0.985]
    probe_peak: [0.971, null]
    rise: [null, 130.73000000000002]
  votes: {still: 1000}
  support: 12
- if:
    lateral_share: [null, 0.1755]
    trend: [-0.9844999999999999, null]
    probe_follow: [null, 0.9565]
    peak_cos: [null, 0.985]
    probe_peak: [0.971, null]
    rise: [130.73000000000002, null]
  votes: {moving: 800, still: 200}
  support: 5
- if:
    lateral_share: [null, 0.1755]
    trend: [-0.9844999999999999, null]
    probe_follow: [null, 0.9565]
    peak_cos: [0.985, null]
    change: [null, 0.07]
    probe_first: [null, 703.0699999999999]
  votes: {moving: 3, still: 997}
  support: 338
- if:
    lateral_share: [null, 0.1755]
    trend: [-0.9844999999999999, null]
    probe_follow: [null, 0.9565]
    peak_cos: [0.985, null]
    change: [null, 0.07]
    probe_first: [703.0699999999999, null]
  votes: {moving: 1000}
  support: 1
- if:
    lateral_share: [null, 0.1755]
    trend: [-0.9844999999999999, null]
    probe_follow: [null, 0.9565]
    peak_cos: [0.985, null]
    change: [0.07, 0.0725]
    force: [null, 274.9]
  votes: {moving: 500, still: 500}
  support: 2
- if:
    lateral_share: [null, 0.1755]
    trend: [-0.9844999999999999, null]
    probe_follow: [null, 0.9565]
    peak_cos: [0.985, null]
    change: [0.0725, null]
    force: [null, 274.9]
  votes: {still: 1000}
  support: 61
- if:
    lateral_share: [null, 0.1755]
    trend: [-0.9844999999999999, null]
    probe_follow: [null, 0.9565]
    peak_cos: [0.985, null]
    change: [0.07, null]
    force: [274.9, 277.66999999999996]
  votes: {moving: 1000}
  support: 3
- if:
    lateral_share: [null, 0.1515]
    trend: [-0.9844999999999999, null]
    probe_follow: [null, 0.9565]
    peak_cos: [0.985, null]
    change: [0.07, null]
    force: [277.66999999999996, null]
  votes: {still: 1000}
  support: 13
- if:
    lateral_share: [0.1515, 0.1755]
    trend: [-0.9844999999999999, null]
    probe_follow: [null, 0.9565]
    peak_cos: [0.985, null]
    change: [0.07, null]
    force: [277.66999999999996, null]
  votes: {moving: 444, still: 556}
  support: 9
- if:
    lateral_share: [null, 0.1755]
    trend: [-0.9844999999999999, null]
    probe_follow: [0.9565, null]
    peak_cos: [null, -0.4845]
  votes: {still: 1000}
  support: 13
- if:
    lateral_share: [null, 0.1755]
    trend: [-0.9844999999999999, null]
    probe_follow: [0.9565, null]
    peak_cos: [-0.4845, null]
    change: [null, 0.0175]
    turn_cos: [null, 0.9944999999999999]
  votes: {moving: 1000}
  support: 2
- if:
    lateral_share: [null, 0.1755]
    trend: [-0.9844999999999999, null]
    probe_follow: [0.9565, null]
    peak_cos: [-0.4845, null]
    change: [null, 0.0175]
    turn_cos: [0.9944999999999999, null]
  votes: {still: 1000}
  support: 5
- if:
    lateral_share: [null, 0.1755]
    trend: [-0.9844999999999999, null]
    probe_follow: [0.9565, null]
    peak_cos: [-0.4845, null]
    change: [0.0175, null]
  votes: {moving: 1000}
  support: 25
- if:
    lateral_share: [0.1755, null]
    probe_kept: [null, 0.5265]
    onset_cos: [null, 0.6435]
    peak_cos: [null, 0.6445000000000001]
  votes: {moving: 1000}
  support: 311
- if:
    lateral_share: [0.1755, null]
    probe_kept: [null, 0.5265]
    onset_cos: [null, 0.6435]
    peak_cos: [0.6445000000000001, null]
    force: [null, 18.619999999999997]
  votes: {still: 1000}
  support: 10
- if:
    lateral_share: [0.1755, null]
    probe_kept: [null, 0.5265]
    onset_cos: [null, 0.6435]
    peak_cos: [0.6445000000000001, null]
    force: [18.619999999999997, 65.66]
    axis_cos: [null, 0.8245]
    push_kept: [null, 1.1005]
  votes: {moving: 1000}
  support: 1
- if:
    lateral_share: [0.1755, null]
    probe_kept: [null, 0.5265]
    onset_cos: [null, 0.6435]
    peak_cos: [0.6445000000000001, null]
    force: [65.66, null]
    axis_cos: [null, 0.8245]
    push_kept: [null, 1.1005]
  votes: {still: 1000}
  support: 8
- if:
    lateral_share: [0.1755, null]
    probe_kept: [null, 0.5265]
    onset_cos: [null, 0.6435]
    peak_cos: [0.6445000000000001, null]
    force: [18.619999999999997, null]
    axis_cos: [null, 0.8245]
    push_kept: [1.1005, null]
  votes: {moving: 1000}
  support: 5
- if:
    lateral_share: [0.1755, null]
    probe_kept: [null, 0.5265]
    onset_cos: [null, 0.6435]
    peak_cos: [0.6445000000000001, null]
    force: [18.619999999999997, null]
    axis_cos: [0.8245, 0.975]
  votes: {moving: 1000}
  support: 26
- if:
    lateral_share: [0.1755, null]
    probe_kept: [null, 0.5265]
    onset_cos: [null, 0.6435]
    peak_cos: [0.6445000000000001, null]
    force: [18.619999999999997, null]
    axis_cos: [0.975, null]
  votes: {moving: 571, still: 429}
  support: 7
- if:
    lateral_share: [0.1755, null]
    probe_kept: [null, 0.34299999999999997]
    onset_cos: [0.6435, null]
    turn_cos: [null, 0.8714999999999999]
    axis_cos: [null, -0.4445]
  votes: {moving: 400, still: 600}
  support: 5
- if:
    lateral_share: [0.1755, null]
    probe_kept: [null, 0.34299999999999997]
    onset_cos: [0.6435, null]
    turn_cos: [null, 0.8714999999999999]
    axis_cos: [-0.4445, null]
    stop_force: [null, 17.759999999999998]
  votes: {still: 1000}
  support: 1
- if:
    lateral_share: [0.1755, null]
    probe_kept: [null, 0.34299999999999997]
    onset_cos: [0.6435, null]
    turn_cos: [null, 0.8714999999999999]
    axis_cos: [-0.4445, null]
    stop_force: [17.759999999999998, null]
  votes: {moving: 955, still: 45}
  support: 67
- if:
    lateral_share: [0.1755, null]
    probe_kept: [0.34299999999999997, 0.5265]
    onset_cos: [0.6435, null]
    turn_cos: [null, 0.8714999999999999]
  votes: {still: 1000}
  support: 3
- if:
    lateral_share: [0.1755, null]
    probe_kept: [null, 0.5265]
    onset_cos: [0.6435, null]
    turn_cos: [0.8714999999999999, null]
    probe_follow: [null, 0.4475]
    trend: [null, -0.0385]
    rise: [null, 12.805]
  votes: {moving: 1000}
  support: 4
- if:
    lateral_share: [0.1755, null]
    probe_kept: [null, 0.5265]
    onset_cos: [0.6435, null]
    turn_cos: [0.8714999999999999, 0.9644999999999999]
    probe_follow: [null, 0.4475]
    trend: [null, -0.0385]
    rise: [12.805, null]
    peak_cos: [null, 0.984]
    probe_peak: [null, 0.981]
  votes: {moving: 1000}
  support: 7
- if:
    lateral_share: [0.1755, null]
    probe_kept: [null, 0.5265]
    onset_cos: [0.6435, null]
    turn_cos: [0.9644999999999999, 0.982]
    probe_follow: [null, 0.4475]
    trend: [null, -0.0385]
    rise: [12.805, null]
    peak_cos: [null, 0.984]
    probe_peak: [null, 0.981]
  votes: {still: 1000}
  support: 5
- if:
    lateral_share: [0.1755, null]
    probe_kept: [null, 0.5265]
    onset_cos: [0.6435, null]
    turn_cos: [0.982, null]
    probe_follow: [null, 0.4475]
    trend: [null, -0.0385]
    rise: [12.805, null]
    peak_cos: [null, 0.984]
    probe_peak: [null, 0.981]
  votes: {moving: 1000}
  support: 2
- if:
    lateral_share: [0.1755, null]
    probe_kept: [null, 0.5265]
    onset_cos: [0.6435, null]
    turn_cos: [0.8714999999999999, null]
    probe_follow: [null, 0.4475]
    trend: [null, -0.0385]
    rise: [12.805, null]
    peak_cos: [null, 0.984]
    probe_peak: [0.981, null]
    push_kept: [null, 0.372]
  votes: {moving: 1000}
  support: 1
- if:
    lateral_share: [0.1755, null]
    probe_kept: [null, 0.5265]
    onset_cos: [0.6435, null]
    turn_cos: [0.8714999999999999, null]
    probe_follow: [null, 0.4475]
    trend: [null, -0.0385]
    rise: [12.805, null]
    peak_cos: [null, 0.984]
    probe_peak: [0.981, null]
    push_kept: [0.372, null]
  votes: {still: 1000}
  support: 10
- if:
    lateral_share: [0.1755, null]
    probe_kept: [null, 0.5265]
    onset_cos: [0.6435, null]
    turn_cos: [0.8714999999999999, null]
    probe_follow: [null, 0.4475]
    trend: [null, -0.0385]
    rise: [12.805, null]
    peak_cos: [0.984, null]
  votes: {still: 1000}
  support: 33
- if:
    lateral_share: [0.1755, null]
    probe_kept: [null, 0.5265]
    onset_cos: [0.6435, null]
    turn_cos: [0.8714999999999999, null]
    probe_follow: [null, 0.068]
    trend: [-0.0385, null]
    force: [null, 329.135]
  votes: {moving: 1000}
  support: 6
- if:
    lateral_share: [0.1755, null]
    probe_kept: [null, 0.5265]
    onset_cos: [0.6435, null]
    turn_cos: [0.8714999999999999, null]
    probe_follow: [0.068, 0.4475]
    trend: [-0.0385, null]
    force: [null, 27.924999999999997]
    axis_cos: [null, 0.9465]
  votes: {still: 1000}
  support: 1
- if:
    lateral_share: [0.1755, null]
    probe_kept: [null, 0.5265]
    onset_cos: [0.6435, null]
    turn_cos: [0.8714999999999999, null]
    probe_follow: [0.068, 0.4475]
    trend: [-0.0385, null]
    force: [27.924999999999997, 329.135]
    axis_cos: [null, 0.9465]
  votes: {moving: 1000}
  support: 7
- if:
    lateral_share: [0.1755, 0.1855]
    probe_kept: [null, 0.5265]
    onset_cos: [0.6435, null]
    turn_cos: [0.8714999999999999, null]
    probe_follow: [0.068, 0.4475]
    trend: [-0.0385, null]
    force: [null, 329.135]
    axis_cos: [0.9465, null]
  votes: {moving: 1000}
  support: 1
- if:
    lateral_share: [0.1855, null]
    probe_kept: [null, 0.5265]
    onset_cos: [0.6435, null]
    turn_cos: [0.8714999999999999, null]
    probe_follow: [0.068, 0.4475]
    trend: [-0.0385, null]
    force: [null, 329.135]
    axis_cos: [0.9465, null]
  votes: {still: 1000}
  support: 8
- if:
    lateral_share: [0.1755, null]
    probe_kept: [null, 0.5265]
    onset_cos: [0.6435, null]
    turn_cos: [0.8714999999999999, null]
    probe_follow: [null, 0.4475]
    trend: [-0.0385, null]
    force: [329.135, null]
  votes: {moving: 1000}
  support: 11
- if:
    lateral_share: [0.1755, null]
    probe_kept: [null, 0.5265]
    onset_cos: [0.6435, null]
    turn_cos: [0.8714999999999999, null]
    probe_follow: [0.4475, null]
    probe_peak: [null, 1.3145]
    trend: [null, 0.14550000000000002]
  votes: {still: 1000}
  support: 138
- if:
    lateral_share: [0.1755, null]
    probe_kept: [null, 0.5265]
    onset_cos: [0.6435, null]
    turn_cos: [0.8714999999999999, null]
    probe_follow: [0.4475, null]
    probe_peak: [null, 1.3145]
    trend: [0.14550000000000002, null]
    operation: [null, 1.5]
  votes: {still: 1000}
  support: 17
- if:
    lateral_share: [0.1755, null]
    probe_kept: [null, 0.5265]
    onset_cos: [0.6435, null]
    turn_cos: [0.8714999999999999, null]
    probe_follow: [0.4475, null]
    probe_peak: [null, 1.3145]
    trend: [0.14550000000000002, null]
    operation: [1.5, null]
  votes: {moving: 1000}
  support: 1
- if:
    lateral_share: [0.1755, null]
    probe_kept: [null, 0.5265]
    onset_cos: [0.6435, null]
    turn_cos: [0.8714999999999999, null]
    probe_follow: [0.4475, null]
    probe_peak: [1.3145, null]
    push_kept: [null, 0.667]
  votes: {still: 1000}
  support: 1
- if:
    lateral_share: [0.1755, null]
    probe_kept: [null, 0.5265]
    onset_cos: [0.6435, null]
    turn_cos: [0.8714999999999999, null]
    probe_follow: [0.4475, null]
    probe_peak: [1.3145, null]
    push_kept: [0.667, null]
  votes: {moving: 1000}
  support: 5
- if:
    lateral_share: [0.1755, null]
    probe_kept: [0.5265, null]
    peak_cos: [null, 0.531]
    probe_first: [null, 55.489999999999995]
    probe_mid: [null, 2.1945]
  votes: {moving: 1000}
  support: 103
- if:
    lateral_share: [0.1755, null]
    probe_kept: [0.5265, null]
    peak_cos: [null, 0.531]
    probe_first: [null, 55.489999999999995]
    probe_mid: [2.1945, null]
  votes: {still: 1000}
  support: 4
- if:
    lateral_share: [0.1755, 0.9404999999999999]
    probe_kept: [0.5265, null]
    peak_cos: [null, 0.531]
    probe_first: [55.489999999999995, null]
  votes: {moving: 1000}
  support: 195
- if:
    lateral_share: [0.9404999999999999, null]
    probe_kept: [0.5265, 0.7495]
    peak_cos: [null, 0.531]
    probe_first: [55.489999999999995, null]
  votes: {still: 1000}
  support: 1
- if:
    lateral_share: [0.9404999999999999, null]
    probe_kept: [0.7495, null]
    peak_cos: [null, 0.531]
    probe_first: [55.489999999999995, null]
  votes: {moving: 1000}
  support: 26
- if:
    lateral_share: [0.1755, null]
    probe_kept: [0.5265, null]
    peak_cos: [0.531, null]
    probe_first: [null, 21.57]
    force: [null, 249.91000000000003]
  votes: {still: 1000}
  support: 5
- if:
    lateral_share: [0.1755, null]
    probe_kept: [0.5265, null]
    peak_cos: [0.531, null]
    probe_first: [null, 21.57]
    force: [249.91000000000003, null]
  votes: {moving: 1000}
  support: 2
- if:
    lateral_share: [0.1755, null]
    probe_kept: [0.5265, null]
    peak_cos: [0.531, null]
    probe_first: [21.57, 134.79]
  votes: {moving: 1000}
  support: 116
- if:
    lateral_share: [0.1755, null]
    probe_kept: [0.5265, 0.7745]
    peak_cos: [0.531, null]
    probe_first: [134.79, null]
    change: [null, 0.076]
  votes: {moving: 1000}
  support: 3
- if:
    lateral_share: [0.1755, null]
    probe_kept: [0.7745, null]
    peak_cos: [0.531, null]
    probe_first: [134.79, null]
    change: [null, 0.076]
    probe_mid: [null, 1.0405]
  votes: {still: 1000}
  support: 22
- if:
    lateral_share: [0.1755, null]
    probe_kept: [0.7745, null]
    peak_cos: [0.531, null]
    probe_first: [134.79, null]
    change: [null, 0.076]
    probe_mid: [1.0405, null]
  votes: {moving: 750, still: 250}
  support: 4
- if:
    lateral_share: [0.1755, 0.4855]
    probe_kept: [0.5265, null]
    peak_cos: [0.531, null]
    probe_first: [134.79, null]
    change: [0.076, null]
  votes: {moving: 1000}
  support: 25
- if:
    lateral_share: [0.4855, null]
    probe_kept: [0.5265, null]
    peak_cos: [0.531, null]
    probe_first: [134.79, null]
    change: [0.076, null]
    stop_force: [null, 323.275]
  votes: {moving: 200, still: 800}
  support: 5
- if:
    lateral_share: [0.4855, null]
    probe_kept: [0.5265, null]
    peak_cos: [0.531, null]
    probe_first: [134.79, null]
    change: [0.076, null]
    stop_force: [323.275, null]
  votes: {moving: 1000}
  support: 4
- if:
    peak_cos: [null, -0.9875]
    onset_cos: [null, -0.9995]
    operation: [null, 1.0]
  votes: {moving: 462, still: 538}
  support: 13
- if:
    peak_cos: [null, -0.9875]
    onset_cos: [null, -0.9995]
    operation: [1.0, null]
  votes: {moving: 957, still: 43}
  support: 46
- if:
    peak_cos: [null, -0.9875]
    onset_cos: [-0.9995, null]
  votes: {still: 1000}
  support: 13
- if:
    peak_cos: [-0.9875, 0.67]
    probe_hold: [null, 0.848]
    onset_cos: [null, 0.6265000000000001]
    probe_kept: [null, 0.0535]
    force: [null, 17.68]
    probe_first: [null, 11.195]
  votes: {moving: 1000}
  support: 31
- if:
    peak_cos: [-0.9875, 0.67]
    probe_hold: [null, 0.848]
    onset_cos: [null, 0.6265000000000001]
    probe_kept: [null, 0.0535]
    force: [null, 17.68]
    probe_first: [11.195, null]
  votes: {still: 1000}
  support: 1
- if:
    peak_cos: [-0.9875, 0.67]
    probe_hold: [null, 0.848]
    onset_cos: [null, 0.6265000000000001]
    probe_kept: [null, 0.0535]
    force: [17.68, null]
  votes: {moving: 1000}
  support: 201
- if:
    peak_cos: [-0.9875, 0.67]
    probe_hold: [null, 0.848]
    onset_cos: [null, 0.6265000000000001]
    probe_kept: [0.0535, null]
    axis_cos: [null, -0.0935]
  votes: {moving: 1000}
  support: 66
- if:
    peak_cos: [-0.9875, 0.67]
    probe_hold: [null, 0.848]
    onset_cos: [null, 0.6265000000000001]
    probe_kept: [0.0535, null]
    axis_cos: [-0.0935, null]
    stop_force: [null, 28.52]
    turn_cos: [null, 0.883]
  votes: {moving: 1000}
  support: 2
- if:
    peak_cos: [-0.9875, 0.67]
    probe_hold: [null, 0.848]
    onset_cos: [null, 0.6265000000000001]
    probe_kept: [0.0535, null]
    axis_cos: [-0.0935, null]
    stop_force: [null, 28.52]
    turn_cos: [0.883, null]
  votes: {still: 1000}
  support: 6
- if:
    peak_cos: [-0.9875, 0.67]
    probe_hold: [null, 0.848]
    onset_cos: [null, 0.6265000000000001]
    probe_kept: [0.0535, null]
    axis_cos: [-0.0935, -0.0875]
    stop_force: [28.52, null]
  votes: {still: 1000}
  support: 2
- if:
    peak_cos: [-0.9875, 0.67]
    probe_hold: [null, 0.848]
    onset_cos: [null, 0.6265000000000001]
    probe_kept: [0.0535, null]
    axis_cos: [-0.0875, null]
    stop_force: [28.52, null]
    push_kept: [null, 0.0665]
  votes: {moving: 667, still: 333}
  support: 3
- if:
    peak_cos: [-0.9875, 0.67]
    probe_hold: [null, 0.848]
    onset_cos: [null, 0.6265000000000001]
    probe_kept: [0.0535, null]
    axis_cos: [-0.0875, null]
    stop_force: [28.52, null]
    push_kept: [0.0665, null]
  votes: {moving: 1000}
  support: 45
- if:
    peak_cos: [-0.9875, 0.67]
    probe_hold: [null, 0.848]
    onset_cos: [0.6265000000000001, null]
    change: [null, 0.0765]
  votes: {moving: 154, still: 846}
  support: 13
- if:
    peak_cos: [-0.9875, 0.67]
    probe_hold: [null, 0.848]
    onset_cos: [0.6265000000000001, null]
    change: [0.0765, null]
    probe_kept: [null, 0.1325]
  votes: {moving: 1000}
  support: 30
- if:
    peak_cos: [-0.9875, 0.67]
    probe_hold: [null, 0.848]
    onset_cos: [0.6265000000000001, null]
    change: [0.0765, null]
    probe_kept: [0.1325, null]
  votes: {moving: 750, still: 250}
  support: 4
- if:
    peak_cos: [-0.9875, 0.67]
    probe_hold: [0.848, 2.1275000000000004]
  votes: {moving: 1000}
  support: 295
- if:
    peak_cos: [-0.9875, 0.67]
    probe_hold: [2.1275000000000004, null]
    turn_cos: [null, 0.996]
    change: [null, 0.185]
  votes: {still: 1000}
  support: 6
- if:
    peak_cos: [-0.9875, 0.67]
    probe_hold: [2.1275000000000004, null]
    turn_cos: [null, 0.996]
    change: [0.185, null]
  votes: {moving: 1000}
  support: 1
- if:
    peak_cos: [-0.9875, 0.67]
    probe_hold: [2.1275000000000004, null]
    turn_cos: [0.996, null]
  votes: {moving: 1000}
  support: 3
- if:
    peak_cos: [0.67, null]
    probe_hold: [null, 0.34650000000000003]
    change: [null, 0.0325]
    onset_cos: [null, 0.9904999999999999]
  votes: {still: 1000}
  support: 72
- if:
    peak_cos: [0.67, null]
    probe_hold: [0.34650000000000003, 0.47150000000000003]
    change: [null, 0.0325]
    onset_cos: [null, 0.9904999999999999]
  votes: {moving: 400, still: 600}
  support: 5
- if:
    peak_cos: [0.67, null]
    probe_hold: [null, 0.47150000000000003]
    change: [null, 0.0325]
    onset_cos: [0.9904999999999999, null]
  votes: {still: 1000}
  support: 223
- if:
    peak_cos: [0.67, null]
    probe_hold: [null, 0.47150000000000003]
    change: [0.0325, 0.0805]
    force: [null, 50.129999999999995]
    probe_mid: [null, 0.0695]
  votes: {moving: 1000}
  support: 5
- if:
    peak_cos: [0.67, null]
    probe_hold: [null, 0.47150000000000003]
    change: [0.0325, 0.0805]
    force: [null, 50.129999999999995]
    probe_mid: [0.0695, null]
    trend: [null, 0.099]
  votes: {still: 1000}
  support: 5
- if:
    peak_cos: [0.67, null]
    probe_hold: [null, 0.47150000000000003]
    change: [0.0325, 0.0805]
    force: [null, 50.129999999999995]
    probe_mid: [0.0695, null]
    trend: [0.099, null]
  votes: {moving: 1000}
  support: 2
- if:
    peak_cos: [0.67, null]
    probe_hold: [null, 0.47150000000000003]
    change: [0.0325, 0.0805]
    force: [50.129999999999995, null]
    trend: [null, -0.0755]
  votes: {still: 1000}
  support: 78
- if:
    peak_cos: [0.67, null]
    probe_hold: [null, 0.47150000000000003]
    change: [0.0325, 0.0345]
    force: [50.129999999999995, null]
    trend: [-0.0755, null]
    stop_force: [null, 855.73]
    onset_cos: [null, 0.986]
  votes: {moving: 1000}
  support: 4
- if:
    peak_cos: [0.67, null]
    probe_hold: [null, 0.47150000000000003]
    change: [0.0325, 0.0345]
    force: [50.129999999999995, null]
    trend: [-0.0755, null]
    stop_force: [null, 855.73]
    onset_cos: [0.986, null]
  votes: {still: 1000}
  support: 5
- if:
    peak_cos: [0.67, null]
    probe_hold: [null, 0.47150000000000003]
    change: [0.0345, 0.0805]
    force: [50.129999999999995, 179.91500000000002]
    trend: [-0.0755, null]
    stop_force: [null, 855.73]
  votes: {still: 1000}
  support: 60
- if:
    peak_cos: [0.67, null]
    probe_hold: [null, 0.47150000000000003]
    change: [0.0345, 0.0805]
    force: [179.91500000000002, null]
    trend: [-0.0755, null]
    stop_force: [null, 855.73]
    push_kept: [null, 1.0710000000000002]
    axis_cos: [null, 0.9975]
  votes: {still: 1000}
  support: 24
- if:
    peak_cos: [0.67, null]
    probe_hold: [null, 0.47150000000000003]
    change: [0.0345, 0.0805]
    force: [179.91500000000002, null]
    trend: [-0.0755, null]
    stop_force: [null, 855.73]
    push_kept: [null, 1.0710000000000002]
    axis_cos: [0.9975, null]
  votes: {moving: 250, still: 750}
  support: 4
- if:
    peak_cos: [0.67, null]
    probe_hold: [null, 0.0195]
    change: [0.0345, 0.0805]
    force: [179.91500000000002, null]
    trend: [-0.0755, null]
    stop_force: [null, 855.73]
    push_kept: [1.0710000000000002, null]
  votes: {still: 1000}
  support: 4
- if:
    peak_cos: [0.67, null]
    probe_hold: [0.0195, 0.47150000000000003]
    change: [0.0345, 0.0805]
    force: [179.91500000000002, null]
    trend: [-0.0755, null]
    stop_force: [null, 855.73]
    push_kept: [1.0710000000000002, null]
  votes: {moving: 1000}
  support: 3
- if:
    peak_cos: [0.67, null]
    probe_hold: [null, 0.47150000000000003]
    change: [0.0325, 0.0805]
    force: [50.129999999999995, null]
    trend: [-0.0755, null]
    stop_force: [855.73, null]
  votes: {moving: 600, still: 400}
  support: 5
- if:
    peak_cos: [0.67, null]
    probe_hold: [null, 0.47150000000000003]
    change: [0.0805, null]
    onset_cos: [null, 0.9895]
    probe_first: [null, 4.705]
  votes: {moving: 1000}
  support: 48
- if:
    peak_cos: [0.67, null]
    probe_hold: [null, 0.47150000000000003]
    change: [0.0805, null]
    onset_cos: [null, 0.9895]
    probe_first: [4.705, null]
    rise: [null, 146.81]
    lateral_share: [null, 0.543]
    axis_cos: [null, 0.914]
  votes: {still: 1000}
  support: 52
- if:
    peak_cos: [0.67, null]
    probe_hold: [null, 0.47150000000000003]
    change: [0.0805, null]
    onset_cos: [null, 0.9895]
    probe_first: [4.705, null]
    rise: [null, 146.81]
    lateral_share: [null, 0.1505]
    axis_cos: [0.914, null]
    operation: [null, 1.5]
  votes: {still: 1000}
  support: 4
- if:
    peak_cos: [0.67, null]
    probe_hold: [null, 0.47150000000000003]
    change: [0.0805, null]
    onset_cos: [null, 0.9895]
    probe_first: [4.705, null]
    rise: [null, 146.81]
    lateral_share: [0.1505, 0.543]
    axis_cos: [0.914, null]
    operation: [null, 1.5]
  votes: {moving: 1000}
  support: 14
- if:
    peak_cos: [0.67, 0.962]
    probe_hold: [null, 0.47150000000000003]
    change: [0.0805, null]
    onset_cos: [null, 0.9895]
    probe_first: [4.705, null]
    rise: [null, 146.81]
    lateral_share: [null, 0.543]
    axis_cos: [0.914, null]
    operation: [1.5, null]
    probe_follow: [null, 0.295]
  votes: {moving: 1000}
  support: 4
- if:
    peak_cos: [0.962, null]
    probe_hold: [null, 0.47150000000000003]
    change: [0.0805, null]
    onset_cos: [null, 0.9895]
    probe_first: [4.705, null]
    rise: [null, 146.81]
    lateral_share: [null, 0.543]
    axis_cos: [0.914, null]
    operation: [1.5, null]
    probe_follow: [null, 0.295]
  votes: {still: 1000}
  support: 17
- if:
    peak_cos: [0.67, null]
    probe_hold: [null, 0.47150000000000003]
    change: [0.0805, null]
    onset_cos: [null, 0.9895]
    probe_first: [4.705, null]
    rise: [null, 146.81]
    lateral_share: [null, 0.543]
    axis_cos: [0.914, null]
    operation: [1.5, null]
    probe_follow: [0.295, null]
  votes: {moving: 1000}
  support: 6
- if:
    peak_cos: [0.67, null]
    probe_hold: [null, 0.47150000000000003]
    change: [0.0805, null]
    onset_cos: [null, 0.9895]
    probe_first: [4.705, null]
    rise: [null, 89.33500000000001]
    lateral_share: [0.543, null]
  votes: {moving: 1000}
  support: 14
- if:
    peak_cos: [0.67, null]
    probe_hold: [null, 0.47150000000000003]
    change: [0.0805, null]
    onset_cos: [null, 0.9895]
    probe_first: [4.705, null]
    rise: [89.33500000000001, 146.81]
    lateral_share: [0.543, null]
  votes: {still: 1000}
  support: 1
- if:
    peak_cos: [0.67, null]
    probe_hold: [null, 0.47150000000000003]
    change: [0.0805, null]
    onset_cos: [null, 0.9895]
    probe_first: [4.705, 686.2550000000001]
    rise: [146.81, null]
  votes: {moving: 1000}
  support: 32
- if:
    peak_cos: [0.67, null]
    probe_hold: [null, 0.47150000000000003]
    change: [0.0805, null]
    onset_cos: [null, 0.798]
    probe_first: [686.2550000000001, null]
    rise: [146.81, null]
    force: [null, 795.495]
  votes: {still: 1000}
  support: 1
- if:
    peak_cos: [0.67, null]
    probe_hold: [null, 0.47150000000000003]
    change: [0.0805, null]
    onset_cos: [0.798, 0.9895]
    probe_first: [686.2550000000001, null]
    rise: [146.81, null]
    force: [null, 795.495]
  votes: {moving: 1000}
  support: 6
- if:
    peak_cos: [0.67, null]
    probe_hold: [null, 0.47150000000000003]
    change: [0.0805, null]
    onset_cos: [null, 0.9895]
    probe_first: [686.2550000000001, null]
    rise: [146.81, null]
    force: [795.495, null]
  votes: {still: 1000}
  support: 3
- if:
    peak_cos: [0.67, 0.968]
    probe_hold: [null, 0.47150000000000003]
    change: [0.0805, null]
    onset_cos: [0.9895, null]
    probe_kept: [null, 0.2235]
    rise: [null, 181.01]
  votes: {moving: 500, still: 500}
  support: 10
- if:
    peak_cos: [0.968, null]
    probe_hold: [null, 0.47150000000000003]
    change: [0.0805, null]
    onset_cos: [0.9895, null]
    probe_kept: [null, 0.2235]
    rise: [null, 181.01]
  votes: {still: 1000}
  support: 113
- if:
    peak_cos: [0.67, null]
    probe_hold: [null, 0.47150000000000003]
    change: [0.0805, null]
    onset_cos: [0.9895, null]
    probe_kept: [null, 0.2235]
    rise: [181.01, null]
  votes: {moving: 1000}
  support: 8
- if:
    peak_cos: [0.67, null]
    probe_hold: [null, 0.47150000000000003]
    change: [0.0805, null]
    onset_cos: [0.9895, null]
    probe_kept: [0.2235, null]
  votes: {moving: 1000}
  support: 4
- if:
    peak_cos: [0.67, 0.6875]
    probe_hold: [0.47150000000000003, null]
    turn_cos: [null, 0.9824999999999999]
  votes: {moving: 667, still: 333}
  support: 3
- if:
    peak_cos: [0.6875, null]
    probe_hold: [0.47150000000000003, null]
    turn_cos: [null, 0.9824999999999999]
  votes: {moving: 1000}
  support: 58
- if:
    peak_cos: [0.67, null]
    probe_hold: [0.47150000000000003, 0.968]
    turn_cos: [0.9824999999999999, null]
    operation: [null, 1.5]
    probe_peak: [null, 0.987]
  votes: {moving: 1000}
  support: 7
- if:
    peak_cos: [0.67, null]
    probe_hold: [0.47150000000000003, 0.968]
    turn_cos: [0.9824999999999999, null]
    operation: [null, 1.5]
    probe_peak: [0.987, null]
    axis_cos: [null, 0.9355]
    onset_cos: [null, 0.7905]
  votes: {still: 1000}
  support: 6
- if:
    peak_cos: [0.67, null]
    probe_hold: [0.47150000000000003, 0.968]
    turn_cos: [0.9824999999999999, null]
    operation: [null, 1.5]
    probe_peak: [0.987, null]
    axis_cos: [null, 0.9355]
    onset_cos: [0.7905, null]
  votes: {moving: 1000}
  support: 10
- if:
    peak_cos: [0.67, null]
    probe_hold: [0.47150000000000003, 0.968]
    turn_cos: [0.9824999999999999, null]
    operation: [null, 1.5]
    probe_peak: [0.987, null]
    axis_cos: [0.9355, null]
  votes: {still: 1000}
  support: 6
- if:
    peak_cos: [0.67, null]
    probe_hold: [0.47150000000000003, 0.968]
    turn_cos: [0.9824999999999999, null]
    operation: [1.5, null]
  votes: {moving: 1000}
  support: 22
- if:
    peak_cos: [0.67, null]
    probe_hold: [0.968, 1.0019999999999998]
    turn_cos: [0.9824999999999999, null]
    probe_first: [null, 124.78999999999999]
  votes: {moving: 1000}
  support: 3
- if:
    peak_cos: [0.67, null]
    probe_hold: [0.968, 1.0019999999999998]
    turn_cos: [0.9824999999999999, null]
    probe_first: [124.78999999999999, null]
    probe_kept: [null, 1.044]
  votes: {still: 1000}
  support: 15
- if:
    peak_cos: [0.67, null]
    probe_hold: [0.968, 1.0019999999999998]
    turn_cos: [0.9824999999999999, null]
    probe_first: [124.78999999999999, null]
    probe_kept: [1.044, null]
  votes: {moving: 1000}
  support: 1
- if:
    peak_cos: [0.67, null]
    probe_hold: [1.0019999999999998, null]
    turn_cos: [0.9824999999999999, null]
  votes: {moving: 1000}
  support: 23
- if:
    probe_hold: [null, 0.5285]
    force: [null, 72.33500000000001]
    peak_cos: [null, -0.346]
    stop_force: [null, 87.35]
  votes: {moving: 1000}
  support: 63
- if:
    probe_hold: [null, 0.5285]
    force: [null, 72.33500000000001]
    peak_cos: [null, -0.346]
    stop_force: [87.35, null]
    operation: [null, 0.5]
  votes: {still: 1000}
  support: 7
- if:
    probe_hold: [null, 0.5285]
    force: [null, 72.33500000000001]
    peak_cos: [null, -0.346]
    stop_force: [87.35, 178.91]
    operation: [0.5, null]
  votes: {moving: 1000}
  support: 5
- if:
    probe_hold: [null, 0.5285]
    force: [null, 72.33500000000001]
    peak_cos: [null, -0.346]
    stop_force: [178.91, null]
    operation: [0.5, null]
  votes: {still: 1000}
  support: 2
- if:
    probe_hold: [null, 0.5285]
    force: [null, 72.33500000000001]
    peak_cos: [-0.346, -0.323]
  votes: {still: 1000}
  support: 4
- if:
    probe_hold: [null, 0.5285]
    force: [null, 72.33500000000001]
    peak_cos: [-0.323, 0.6839999999999999]
    onset_cos: [null, 0.654]
  votes: {moving: 1000}
  support: 161
- if:
    probe_hold: [null, 0.5285]
    force: [null, 72.33500000000001]
    peak_cos: [-0.323, 0.6839999999999999]
    onset_cos: [0.654, null]
    change: [null, 0.278]
  votes: {moving: 333, still: 667}
  support: 3
- if:
    probe_hold: [null, 0.5285]
    force: [null, 72.33500000000001]
    peak_cos: [-0.323, 0.6839999999999999]
    onset_cos: [0.654, null]
    change: [0.278, null]
  votes: {moving: 1000}
  support: 12
- if:
    probe_hold: [null, 0.5285]
    force: [null, 72.33500000000001]
    peak_cos: [0.6839999999999999, null]
    stop_force: [null, 77.80000000000001]
    probe_peak: [null, 1.1495]
    push_kept: [null, 0.163]
  votes: {moving: 1000}
  support: 15
- if:
    probe_hold: [null, 0.5285]
    force: [null, 72.33500000000001]
    peak_cos: [0.6839999999999999, null]
    stop_force: [null, 77.80000000000001]
    probe_peak: [null, 1.1495]
    push_kept: [0.163, null]
  votes: {moving: 156, still: 844}
  support: 32
- if:
    probe_hold: [null, 0.5285]
    force: [null, 72.33500000000001]
    peak_cos: [0.6839999999999999, null]
    stop_force: [null, 77.80000000000001]
    probe_peak: [1.1495, null]
  votes: {moving: 1000}
  support: 13
- if:
    probe_hold: [null, 0.5285]
    force: [null, 72.33500000000001]
    peak_cos: [0.6839999999999999, null]
    stop_force: [77.80000000000001, 188.745]
  votes: {still: 1000}
  support: 22
- if:
    probe_hold: [null, 0.5285]
    force: [null, 72.33500000000001]
    peak_cos: [0.6839999999999999, null]
    stop_force: [188.745, null]
  votes: {moving: 750, still: 250}
  support: 4
- if:
    probe_hold: [null, 0.5285]
    force: [72.33500000000001, null]
    axis_cos: [null, 0.5025]
    push_kept: [null, 0.925]
  votes: {moving: 1000}
  support: 74
- if:
    probe_hold: [null, 0.5285]
    force: [72.33500000000001, null]
    axis_cos: [null, 0.5025]
    push_kept: [0.925, null]
    operation: [null, 1.5]
    probe_kept: [null, 0.017]
  votes: {moving: 1000}
  support: 16
- if:
    probe_hold: [null, 0.5285]
    force: [72.33500000000001, null]
    axis_cos: [null, 0.5025]
    push_kept: [0.925, null]
    operation: [null, 1.5]
    probe_kept: [0.017, null]
    onset_cos: [null, -0.096]
  votes: {moving: 1000}
  support: 3
- if:
    probe_hold: [null, 0.5285]
    force: [72.33500000000001, null]
    axis_cos: [null, 0.5025]
    push_kept: [0.925, null]
    operation: [null, 1.5]
    probe_kept: [0.017, null]
    onset_cos: [-0.096, null]
    rise: [null, 137.92000000000002]
  votes: {still: 1000}
  support: 10
- if:
    probe_hold: [null, 0.5285]
    force: [72.33500000000001, null]
    axis_cos: [null, 0.5025]
    push_kept: [0.925, null]
    operation: [null, 1.5]
    probe_kept: [0.017, null]
    onset_cos: [-0.096, null]
    rise: [137.92000000000002, null]
  votes: {moving: 500, still: 500}
  support: 4
- if:
    probe_hold: [null, 0.5285]
    force: [72.33500000000001, null]
    axis_cos: [null, 0.5025]
    push_kept: [0.925, null]
    operation: [1.5, null]
  votes: {moving: 1000}
  support: 36
- if:
    probe_hold: [null, 0.5285]
    force: [72.33500000000001, null]
    axis_cos: [0.5025, null]
    change: [null, 0.1215]
    probe_follow: [null, 0.16399999999999998]
    trend: [null, -0.0785]
  votes: {moving: 38, still: 962}
  support: 52
- if:
    probe_hold: [null, 0.5285]
    force: [72.33500000000001, null]
    axis_cos: [0.5025, 0.9855]
    change: [null, 0.1215]
    probe_follow: [null, 0.16399999999999998]
    trend: [-0.0785, null]
  votes: {moving: 1000}
  support: 9
- if:
    probe_hold: [null, 0.5285]
    force: [72.33500000000001, 358.46000000000004]
    axis_cos: [0.9855, null]
    change: [null, 0.1215]
    probe_follow: [null, 0.16399999999999998]
    trend: [-0.0785, null]
  votes: {still: 1000}
  support: 6
- if:
    probe_hold: [null, 0.5285]
    force: [358.46000000000004, null]
    axis_cos: [0.9855, null]
    change: [null, 0.1215]
    probe_follow: [null, 0.16399999999999998]
    trend: [-0.0785, null]
  votes: {moving: 1000}
  support: 3
- if:
    probe_hold: [null, 0.5285]
    force: [72.33500000000001, null]
    axis_cos: [0.5025, null]
    change: [null, 0.1215]
    probe_follow: [0.16399999999999998, 0.9565]
    rise: [null, 223.855]
    lateral_share: [null, 0.2455]
  votes: {still: 1000}
  support: 363
- if:
    probe_hold: [null, 0.5285]
    force: [72.33500000000001, null]
    axis_cos: [0.5025, null]
    change: [null, 0.1215]
    probe_follow: [0.16399999999999998, 0.9565]
    rise: [null, 223.855]
    lateral_share: [0.2455, null]
    probe_peak: [null, 1.213]
    trend: [null, 0.1225]
  votes: {still: 1000}
  support: 51
- if:
    probe_hold: [null, 0.5285]
    force: [72.33500000000001, null]
    axis_cos: [0.5025, null]
    change: [null, 0.1215]
    probe_follow: [0.16399999999999998, 0.9565]
    rise: [null, 223.855]
    lateral_share: [0.2455, null]
    probe_peak: [null, 1.213]
    trend: [0.1225, null]
  votes: {moving: 1000}
  support: 1
- if:
    probe_hold: [null, 0.5285]
    force: [72.33500000000001, null]
    axis_cos: [0.5025, null]
    change: [null, 0.1215]
    probe_follow: [0.16399999999999998, 0.9565]
    rise: [null, 223.855]
    lateral_share: [0.2455, null]
    probe_peak: [1.213, null]
  votes: {moving: 667, still: 333}
  support: 3
- if:
    probe_hold: [null, 0.5285]
    force: [72.33500000000001, null]
    axis_cos: [0.5025, null]
    change: [null, 0.1215]
    probe_follow: [0.16399999999999998, 0.9565]
    rise: [223.855, null]
    turn_cos: [null, 0.99]
  votes: {moving: 1000}
  support: 1
- if:
    probe_hold: [null, 0.5285]
    force: [72.33500000000001, null]
    axis_cos: [0.5025, null]
    change: [null, 0.1215]
    probe_follow: [0.16399999999999998, 0.9565]
    rise: [223.855, null]
    turn_cos: [0.99, null]
    push_kept: [null, 0.946]
  votes: {moving: 500, still: 500}
  support: 4
- if:
    probe_hold: [null, 0.5285]
    force: [72.33500000000001, null]
    axis_cos: [0.5025, null]
    change: [null, 0.1215]
    probe_follow: [0.16399999999999998, 0.9565]
    rise: [223.855, null]
    turn_cos: [0.99, null]
    push_kept: [0.946, null]
  votes: {still: 1000}
  support: 20
- if:
    probe_hold: [null, 0.5285]
    force: [72.33500000000001, null]
    axis_cos: [0.5025, null]
    change: [null, 0.1215]
    probe_follow: [0.9565, null]
    peak_cos: [null, 0.808]
  votes: {still: 1000}
  support: 43
- if:
    probe_hold: [null, 0.5285]
    force: [72.33500000000001, null]
    axis_cos: [0.5025, null]
    change: [null, 0.1215]
    probe_follow: [0.9565, null]
    peak_cos: [0.808, null]
    operation: [null, 1.5]
  votes: {still: 1000}
  support: 1
- if:
    probe_hold: [null, 0.5285]
    force: [72.33500000000001, null]
    axis_cos: [0.5025, null]
    change: [null, 0.1215]
    probe_follow: [0.9565, null]
    peak_cos: [0.808, null]
    operation: [1.5, null]
  votes: {moving: 1000}
  support: 16
- if:
    probe_hold: [null, 0.5285]
    force: [72.33500000000001, null]
    axis_cos: [0.5025, null]
    change: [0.1215, null]
    peak_cos: [null, 0.9835]
    probe_kept: [null, 0.12]
    turn_cos: [null, 0.9245000000000001]
  votes: {moving: 1000}
  support: 38
- if:
    probe_hold: [null, 0.5285]
    force: [72.33500000000001, null]
    axis_cos: [0.5025, null]
    change: [0.1215, null]
    peak_cos: [null, 0.9835]
    probe_kept: [null, 0.12]
    turn_cos: [0.9245000000000001, null]
    onset_cos: [null, 0.9984999999999999]
  votes: {moving: 900, still: 100}
  support: 20
- if:
    probe_hold: [null, 0.5285]
    force: [72.33500000000001, null]
    axis_cos: [0.5025, null]
    change: [0.1215, null]
    peak_cos: [null, 0.9835]
    probe_kept: [null, 0.12]
    turn_cos: [0.9245000000000001, null]
    onset_cos: [0.9984999999999999, null]
  votes: {still: 1000}
  support: 5
- if:
    probe_hold: [null, 0.5285]
    force: [72.33500000000001, 164.005]
    axis_cos: [0.5025, null]
    change: [0.1215, null]
    peak_cos: [null, 0.9835]
    probe_kept: [0.12, null]
  votes: {still: 1000}
  support: 16
- if:
    probe_hold: [null, 0.5285]
    force: [164.005, null]
    axis_cos: [0.5025, null]
    change: [0.1215, null]
    peak_cos: [null, 0.9835]
    probe_kept: [0.12, null]
  votes: {moving: 1000}
  support: 1
- if:
    probe_hold: [null, 0.5285]
    force: [72.33500000000001, null]
    axis_cos: [0.5025, null]
    change: [0.1215, null]
    peak_cos: [0.9835, null]
    probe_first: [null, 220.195]
  votes: {still: 1000}
  support: 52
- if:
    probe_hold: [null, 0.5285]
    force: [72.33500000000001, null]
    axis_cos: [0.5025, null]
    change: [0.1215, null]
    peak_cos: [0.9835, null]
    probe_first: [220.195, null]
    rise: [null, 106.65]
  votes: {still: 1000}
  support: 6
- if:
    probe_hold: [null, 0.5285]
    force: [72.33500000000001, null]
    axis_cos: [0.5025, null]
    change: [0.1215, null]
    peak_cos: [0.9835, null]
    probe_first: [220.195, null]
    rise: [106.65, null]
  votes: {moving: 889, still: 111}
  support: 9
- if:
    probe_hold: [0.5285, null]
    onset_cos: [null, 0.993]
    probe_follow: [null, 0.9915]
    stop_force: [null, 22.54]
  votes: {still: 1000}
  support: 6
- if:
    probe_hold: [0.5285, null]
    onset_cos: [null, -0.005000000000000001]
    probe_follow: [null, 0.9915]
    stop_force: [22.54, null]
  votes: {moving: 1000}
  support: 17
- if:
    probe_hold: [0.5285, null]
    onset_cos: [-0.005000000000000001, 0.993]
    probe_follow: [null, 0.9915]
    stop_force: [22.54, 136.31]
  votes: {moving: 1000}
  support: 15
- if:
    probe_hold: [0.5285, null]
    onset_cos: [-0.005000000000000001, 0.993]
    probe_follow: [null, 0.9915]
    stop_force: [136.31, null]
    change: [null, 0.0775]
  votes: {moving: 167, still: 833}
  support: 12
- if:
    probe_hold: [0.5285, null]
    onset_cos: [-0.005000000000000001, 0.993]
    probe_follow: [null, 0.9915]
    stop_force: [136.31, null]
    change: [0.0775, null]
  votes: {moving: 1000}
  support: 2
- if:
    probe_hold: [0.5285, null]
    onset_cos: [null, -0.112]
    probe_follow: [0.9915, null]
    lateral_share: [null, 0.176]
  votes: {still: 1000}
  support: 1
- if:
    probe_hold: [0.5285, null]
    onset_cos: [null, -0.112]
    probe_follow: [0.9915, null]
    lateral_share: [0.176, null]
  votes: {moving: 1000}
  support: 189
- if:
    probe_hold: [0.5285, null]
    onset_cos: [-0.112, 0.993]
    probe_follow: [0.9915, null]
    force: [null, 137.785]
  votes: {moving: 1000}
  support: 208
- if:
    probe_hold: [0.5285, null]
    onset_cos: [-0.112, 0.993]
    probe_follow: [0.9915, null]
    force: [137.785, null]
    turn_cos: [null, 0.9955]
    axis_cos: [null, 0.1115]
  votes: {still: 1000}
  support: 1
- if:
    probe_hold: [0.5285, null]
    onset_cos: [-0.112, 0.993]
    probe_follow: [0.9915, null]
    force: [137.785, null]
    turn_cos: [null, 0.9955]
    axis_cos: [0.1115, null]
  votes: {moving: 1000}
  support: 34
- if:
    probe_hold: [0.5285, null]
    onset_cos: [-0.112, 0.993]
    probe_follow: [0.9915, null]
    force: [137.785, null]
    turn_cos: [0.9955, null]
    change: [null, 0.0055]
  votes: {moving: 1000}
  support: 9
- if:
    probe_hold: [0.5285, null]
    onset_cos: [-0.112, 0.993]
    probe_follow: [0.9915, null]
    force: [137.785, null]
    turn_cos: [0.9955, null]
    change: [0.0055, null]
    push_kept: [null, 0.815]
  votes: {still: 1000}
  support: 7
- if:
    probe_hold: [0.5285, 0.9675]
    onset_cos: [-0.112, 0.993]
    probe_follow: [0.9915, null]
    force: [137.785, null]
    turn_cos: [0.9955, null]
    change: [0.0055, null]
    push_kept: [0.815, 0.994]
    probe_kept: [null, 1.016]
    trend: [null, 0.177]
    peak_cos: [null, 0.6995]
  votes: {still: 1000}
  support: 1
- if:
    probe_hold: [0.5285, 0.9675]
    onset_cos: [-0.112, 0.993]
    probe_follow: [0.9915, null]
    force: [137.785, null]
    turn_cos: [0.9955, null]
    change: [0.0055, null]
    push_kept: [0.994, null]
    probe_kept: [null, 1.016]
    trend: [null, 0.177]
    peak_cos: [null, 0.6995]
  votes: {moving: 1000}
  support: 5
- if:
    probe_hold: [0.5285, 0.9675]
    onset_cos: [-0.112, 0.993]
    probe_follow: [0.9915, null]
    force: [137.785, null]
    turn_cos: [0.9955, null]
    change: [0.0055, null]
    push_kept: [0.815, null]
    probe_kept: [null, 1.016]
    trend: [null, 0.177]
    peak_cos: [0.6995, null]
  votes: {still: 1000}
  support: 4
- if:
    probe_hold: [0.9675, null]
    onset_cos: [-0.112, 0.993]
    probe_follow: [0.9915, null]
    force: [137.785, null]
    turn_cos: [0.9955, null]
    change: [0.0055, null]
    push_kept: [0.815, null]
    probe_kept: [null, 1.016]
    trend: [null, 0.177]
  votes: {moving: 67, still: 933}
  support: 15
- if:
    probe_hold: [0.5285, null]
    onset_cos: [-0.112, 0.993]
    probe_follow: [0.9915, null]
    force: [137.785, null]
    turn_cos: [0.9955, null]
    change: [0.0055, null]
    push_kept: [0.815, null]
    probe_kept: [null, 1.016]
    trend: [0.177, null]
  votes: {moving: 1000}
  support: 4
- if:
    probe_hold: [0.5285, null]
    onset_cos: [-0.112, 0.993]
    probe_follow: [0.9915, null]
    force: [137.785, null]
    turn_cos: [0.9955, null]
    change: [0.0055, null]
    push_kept: [0.815, null]
    probe_kept: [1.016, null]
  votes: {moving: 1000}
  support: 11
- if:
    probe_hold: [0.5285, null]
    onset_cos: [0.993, null]
    operation: [null, 1.0]
  votes: {still: 1000}
  support: 21
- if:
    probe_hold: [0.5285, null]
    onset_cos: [0.993, null]
    operation: [1.0, null]
  votes: {moving: 1000}
  support: 3
- if:
    change: [null, 0.1855]
    peak_cos: [null, 0.672]
    axis_cos: [null, -0.989]
    trend: [null, -0.504]
    stop_force: [null, 99.345]
  votes: {moving: 1000}
  support: 37
- if:
    change: [null, 0.1855]
    peak_cos: [null, 0.672]
    axis_cos: [null, -0.989]
    trend: [null, -0.504]
    stop_force: [99.345, null]
  votes: {moving: 267, still: 733}
  support: 15
- if:
    change: [null, 0.1855]
    peak_cos: [null, 0.672]
    axis_cos: [null, -0.989]
    trend: [-0.504, null]
  votes: {still: 1000}
  support: 16
- if:
    change: [null, 0.1855]
    peak_cos: [null, 0.672]
    axis_cos: [-0.989, null]
    onset_cos: [null, 0.5315000000000001]
    probe_kept: [null, 2.5540000000000003]
    force: [null, 157.2]
  votes: {moving: 1000}
  support: 238
- if:
    change: [null, 0.1855]
    peak_cos: [null, 0.672]
    axis_cos: [-0.989, null]
    onset_cos: [null, 0.5315000000000001]
    probe_kept: [null, 2.5540000000000003]
    force: [157.2, null]
    probe_mid: [null, 0.7235]
  votes: {moving: 1000}
  support: 21
- if:
    change: [null, 0.1855]
    peak_cos: [null, 0.672]
    axis_cos: [-0.989, null]
    onset_cos: [null, 0.5315000000000001]
    probe_kept: [null, 2.5540000000000003]
    force: [157.2, null]
    probe_mid: [0.7235, 0.8514999999999999]
  votes: {still: 1000}
  support: 3
- if:
    change: [null, 0.1855]
    peak_cos: [null, 0.672]
    axis_cos: [-0.989, null]
    onset_cos: [null, 0.5315000000000001]
    probe_kept: [null, 2.5540000000000003]
    force: [157.2, null]
    probe_mid: [0.8514999999999999, null]
  votes: {moving: 1000}
  support: 76
- if:
    change: [null, 0.1855]
    peak_cos: [null, 0.672]
    axis_cos: [-0.989, null]
    onset_cos: [null, 0.5315000000000001]
    probe_kept: [2.5540000000000003, null]
  votes: {still: 1000}
  support: 2
- if:
    change: [null, 0.1855]
    peak_cos: [null, 0.672]
    axis_cos: [-0.989, 0.442]
    onset_cos: [0.5315000000000001, null]
    probe_hold: [null, 0.137]
  votes: {moving: 1000}
  support: 5
- if:
    change: [null, 0.1855]
    peak_cos: [null, 0.672]
    axis_cos: [-0.989, 0.442]
    onset_cos: [0.5315000000000001, null]
    probe_hold: [0.137, null]
    stop_force: [null, 200.09]
  votes: {still: 1000}
  support: 11
- if:
    change: [null, 0.1855]
    peak_cos: [null, 0.672]
    axis_cos: [-0.989, 0.442]
    onset_cos: [0.5315000000000001, null]
    probe_hold: [0.137, null]
    stop_force: [200.09, null]
  votes: {moving: 600, still: 400}
  support: 5
- if:
    change: [null, 0.1855]
    peak_cos: [null, 0.6695]
    axis_cos: [0.442, null]
    onset_cos: [0.5315000000000001, null]
  votes: {moving: 1000}
  support: 17
- if:
    change: [null, 0.1855]
    peak_cos: [0.6695, 0.672]
    axis_cos: [0.442, null]
    onset_cos: [0.5315000000000001, null]
  votes: {still: 1000}
  support: 1
- if:
    change: [null, 0.1855]
    peak_cos: [0.672, null]
    stop_force: [null, 37.004999999999995]
    probe_mid: [null, 0.4455]
    probe_follow: [null, 0.1735]
  votes: {still: 1000}
  support: 3
- if:
    change: [null, 0.1855]
    peak_cos: [0.672, null]
    stop_force: [37.004999999999995, 88.89]
    probe_mid: [null, 0.4455]
    probe_follow: [null, 0.1735]
  votes: {moving: 1000}
  support: 14
- if:
    change: [null, 0.1855]
    peak_cos: [0.672, null]
    stop_force: [null, 39.85]
    probe_mid: [null, 0.4455]
    probe_follow: [0.1735, null]
  votes: {moving: 1000}
  support: 1
- if:
    change: [null, 0.1855]
    peak_cos: [0.672, null]
    stop_force: [39.85, 88.89]
    probe_mid: [null, 0.4455]
    probe_follow: [0.1735, null]
    probe_hold: [null, 0.0125]
  votes: {moving: 1000}
  support: 1
- if:
    change: [null, 0.1855]
    peak_cos: [0.672, null]
    stop_force: [39.85, 88.89]
    probe_mid: [null, 0.4455]
    probe_follow: [0.1735, null]
    probe_hold: [0.0125, null]
  votes: {still: 1000}
  support: 19
- if:
    change: [null, 0.1855]
    peak_cos: [0.672, null]
    stop_force: [null, 88.89]
    probe_mid: [0.4455, null]
  votes: {moving: 1000}
  support: 78
- if:
    change: [null, 0.0755]
    peak_cos: [0.672, null]
    stop_force: [88.89, null]
    onset_cos: [null, 0.9904999999999999]
    lateral_share: [null, 0.4045]
    probe_hold: [null, 0.145]
    probe_mid: [null, 0.0165]
  votes: {moving: 750, still: 250}
  support: 4
- if:
    change: [null, 0.0755]
    peak_cos: [0.672, null]
    stop_force: [88.89, null]
    onset_cos: [null, 0.9904999999999999]
    lateral_share: [null, 0.4045]
    probe_hold: [null, 0.145]
    probe_mid: [0.0165, null]
  votes: {still: 1000}
  support: 43
- if:
    change: [null, 0.0755]
    peak_cos: [0.672, null]
    stop_force: [88.89, null]
    onset_cos: [null, 0.9904999999999999]
    lateral_share: [null, 0.4045]
    probe_hold: [0.145, null]
    push_kept: [null, 0.9724999999999999]
  votes: {moving: 1000}
  support: 8
- if:
    change: [null, 0.0755]
    peak_cos: [0.672, null]
    stop_force: [88.89, null]
    onset_cos: [null, 0.9904999999999999]
    lateral_share: [null, 0.4045]
    probe_hold: [0.145, null]
    push_kept: [0.9724999999999999, null]
  votes: {moving: 500, still: 500}
  support: 12
- if:
    change: [null, 0.0755]
    peak_cos: [0.672, null]
    stop_force: [88.89, null]
    onset_cos: [null, 0.9904999999999999]
    lateral_share: [0.4045, null]
    probe_first: [null, 502.27]
  votes: {still: 1000}
  support: 94
- if:
    change: [null, 0.0755]
    peak_cos: [0.672, null]
    stop_force: [88.89, 606.295]
    onset_cos: [null, 0.9904999999999999]
    lateral_share: [0.4045, null]
    probe_first: [502.27, null]
  votes: {moving: 667, still: 333}
  support: 3
- if:
    change: [null, 0.0755]
    peak_cos: [0.672, null]
    stop_force: [606.295, null]
    onset_cos: [null, 0.9904999999999999]
    lateral_share: [0.4045, null]
    probe_first: [502.27, null]
  votes: {still: 1000}
  support: 16
- if:
    change: [null, 0.0755]
    peak_cos: [0.672, null]
    stop_force: [88.89, null]
    onset_cos: [0.9904999999999999, 0.9964999999999999]
  votes: {still: 1000}
  support: 45
- if:
    change: [0.0755, 0.1855]
    peak_cos: [0.672, null]
    stop_force: [88.89, null]
    onset_cos: [null, 0.9964999999999999]
    probe_hold: [null, 0.9944999999999999]
    probe_first: [null, 175.43]
    lateral_share: [null, 0.4135]
    rise: [null, 106.18]
  votes: {still: 1000}
  support: 15
- if:
    change: [0.0755, 0.1855]
    peak_cos: [0.672, null]
    stop_force: [88.89, null]
    onset_cos: [null, 0.9964999999999999]
    probe_hold: [null, 0.9944999999999999]
    probe_first: [null, 175.43]
    lateral_share: [null, 0.23399999999999999]
    rise: [106.18, null]
  votes: {moving: 1000}
  support: 10
- if:
    change: [0.0755, 0.1855]
    peak_cos: [0.672, null]
    stop_force: [88.89, null]
    onset_cos: [null, 0.9964999999999999]
    probe_hold: [null, 0.9944999999999999]
    probe_first: [null, 175.43]
    lateral_share: [0.23399999999999999, 0.4135]
    rise: [106.18, null]
  votes: {moving: 250, still: 750}
  support: 4
- if:
    change: [0.0755, 0.1855]
    peak_cos: [0.672, null]
    stop_force: [88.89, null]
    onset_cos: [null, 0.9964999999999999]
    probe_hold: [null, 0.9944999999999999]
    probe_first: [null, 175.43]
    lateral_share: [0.4135, null]
  votes: {still: 1000}
  support: 37
- if:
    change: [0.0755, 0.1855]
    peak_cos: [0.672, null]
    stop_force: [88.89, null]
    onset_cos: [null, 0.9964999999999999]
    probe_hold: [null, 0.1335]
    probe_first: [175.43, null]
    probe_mid: [null, 0.024]
    probe_follow: [null, 0.29000000000000004]
  votes: {moving: 1000}
  support: 20
- if:
    change: [0.0755, 0.1855]
    peak_cos: [0.672, null]
    stop_force: [88.89, null]
    onset_cos: [null, 0.9964999999999999]
    probe_hold: [null, 0.1335]
    probe_first: [175.43, null]
    probe_mid: [null, 0.024]
    probe_follow: [0.29000000000000004, null]
  votes: {moving: 222, still: 778}
  support: 9
- if:
    change: [0.0755, 0.1855]
    peak_cos: [0.672, null]
    stop_force: [88.89, null]
    onset_cos: [null, 0.9964999999999999]
    probe_hold: [null, 0.1335]
    probe_first: [175.43, null]
    probe_mid: [0.024, null]
    trend: [null, 0.2545]
  votes: {still: 1000}
  support: 7
- if:
    change: [0.0755, 0.1855]
    peak_cos: [0.672, null]
    stop_force: [88.89, null]
    onset_cos: [null, 0.9964999999999999]
    probe_hold: [null, 0.1335]
    probe_first: [175.43, null]
    probe_mid: [0.024, null]
    trend: [0.2545, null]
  votes: {moving: 1000}
  support: 1
- if:
    change: [0.0755, 0.1855]
    peak_cos: [0.672, null]
    stop_force: [88.89, null]
    onset_cos: [null, 0.9964999999999999]
    probe_hold: [0.1335, 0.9944999999999999]
    probe_first: [175.43, null]
  votes: {moving: 1000}
  support: 10
- if:
    change: [0.0755, 0.1855]
    peak_cos: [0.672, null]
    stop_force: [88.89, null]
    onset_cos: [null, 0.9964999999999999]
    probe_hold: [0.9944999999999999, null]
  votes: {moving: 1000}
  support: 9
- if:
    change: [null, 0.1855]
    peak_cos: [0.672, null]
    stop_force: [88.89, null]
    onset_cos: [0.9964999999999999, null]
    rise: [null, 205.005]
  votes: {still: 1000}
  support: 375
- if:
    change: [null, 0.1855]
    peak_cos: [0.672, null]
    stop_force: [88.89, null]
    onset_cos: [0.9964999999999999, null]
    rise: [205.005, 205.54000000000002]
  votes: {moving: 1000}
  support: 1
- if:
    change: [null, 0.1855]
    peak_cos: [0.672, null]
    stop_force: [88.89, null]
    onset_cos: [0.9964999999999999, null]
    rise: [205.54000000000002, null]
  votes: {still: 1000}
  support: 15
- if:
    change: [0.1855, null]
    onset_cos: [null, 0.9844999999999999]
    force: [null, 22.09]
    peak_cos: [null, 0.377]
    probe_hold: [null, 3.3045]
  votes: {moving: 1000}
  support: 60
- if:
    change: [0.1855, null]
    onset_cos: [null, 0.9844999999999999]
    force: [null, 22.09]
    peak_cos: [null, 0.377]
    probe_hold: [3.3045, null]
  votes: {still: 1000}
  support: 1
- if:
    change: [0.1855, null]
    onset_cos: [null, 0.9844999999999999]
    force: [null, 22.09]
    peak_cos: [0.377, null]
    operation: [null, 1.5]
  votes: {moving: 100, still: 900}
  support: 10
- if:
    change: [0.1855, null]
    onset_cos: [null, 0.9844999999999999]
    force: [null, 22.09]
    peak_cos: [0.377, null]
    operation: [1.5, null]
  votes: {moving: 1000}
  support: 2
- if:
    change: [0.1855, null]
    onset_cos: [null, 0.9844999999999999]
    force: [22.09, null]
    turn_cos: [null, 0.9515]
  votes: {moving: 1000}
  support: 264
- if:
    change: [0.1855, null]
    onset_cos: [null, 0.9844999999999999]
    force: [22.09, null]
    turn_cos: [0.9515, null]
    rise: [null, 65.345]
  votes: {moving: 1000}
  support: 56
- if:
    change: [0.1855, null]
    onset_cos: [null, 0.9844999999999999]
    force: [22.09, 102.16]
    turn_cos: [0.9515, null]
    rise: [65.345, null]
  votes: {still: 1000}
  support: 6
- if:
    change: [0.1855, null]
    onset_cos: [null, 0.9844999999999999]
    force: [102.16, null]
    turn_cos: [0.9515, null]
    rise: [65.345, 90.58500000000001]
  votes: {moving: 500, still: 500}
  support: 2
- if:
    change: [0.1855, null]
    onset_cos: [null, 0.9844999999999999]
    force: [102.16, null]
    turn_cos: [0.9515, null]
    rise: [90.58500000000001, null]
  votes: {moving: 1000}
  support: 27
- if:
    change: [0.1855, null]
    onset_cos: [0.9844999999999999, null]
    force: [null, 343.805]
  votes: {still: 1000}
  support: 31
- if:
    change: [0.1855, null]
    onset_cos: [0.9844999999999999, null]
    force: [343.805, null]
    operation: [null, 1.0]
  votes: {still: 1000}
  support: 1
- if:
    change: [0.1855, null]
    onset_cos: [0.9844999999999999, null]
    force: [343.805, null]
    operation: [1.0, null]
  votes: {moving: 1000}
  support: 10
- if:
    peak_cos: [null, 0.653]
    probe_kept: [null, 2.8484999999999996]
    lateral_share: [null, 0.107]
    turn_cos: [null, 0.0]
  votes: {moving: 857, still: 143}
  support: 56
- if:
    peak_cos: [null, 0.653]
    probe_kept: [null, 2.8484999999999996]
    lateral_share: [null, 0.107]
    turn_cos: [0.0, null]
  votes: {still: 1000}
  support: 13
- if:
    peak_cos: [null, 0.42400000000000004]
    probe_kept: [null, 2.8484999999999996]
    lateral_share: [0.107, null]
    onset_cos: [null, 0.5215000000000001]
    stop_force: [null, 19.345]
  votes: {moving: 938, still: 62}
  support: 16
- if:
    peak_cos: [0.42400000000000004, 0.653]
    probe_kept: [null, 2.8484999999999996]
    lateral_share: [0.107, null]
    onset_cos: [null, 0.5215000000000001]
    stop_force: [null, 19.345]
  votes: {still: 1000}
  support: 1
- if:
    peak_cos: [null, 0.653]
    probe_kept: [null, 2.8484999999999996]
    lateral_share: [0.107, 0.9395]
    onset_cos: [null, 0.5215000000000001]
    stop_force: [19.345, null]
  votes: {moving: 998, still: 2}
  support: 586
- if:
    peak_cos: [null, 0.653]
    probe_kept: [null, 2.8484999999999996]
    lateral_share: [0.9395, 0.9415]
    onset_cos: [null, 0.5215000000000001]
    stop_force: [19.345, null]
    change: [null, 0.11649999999999999]
  votes: {still: 1000}
  support: 3
- if:
    peak_cos: [null, 0.653]
    probe_kept: [null, 2.8484999999999996]
    lateral_share: [0.9395, 0.9415]
    onset_cos: [null, 0.5215000000000001]
    stop_force: [19.345, null]
    change: [0.11649999999999999, null]
  votes: {moving: 1000}
  support: 3
- if:
    peak_cos: [null, 0.653]
    probe_kept: [null, 2.8484999999999996]
    lateral_share: [0.9415, null]
    onset_cos: [null, 0.5215000000000001]
    stop_force: [19.345, null]
  votes: {moving: 1000}
  support: 35
- if:
    peak_cos: [null, 0.653]
    probe_kept: [null, 2.8484999999999996]
    lateral_share: [0.107, null]
    onset_cos: [0.5215000000000001, null]
    stop_force: [null, 16.43]
  votes: {moving: 200, still: 800}
  support: 5
- if:
    peak_cos: [null, 0.653]
    probe_kept: [null, 2.8484999999999996]
    lateral_share: [0.107, null]
    onset_cos: [0.5215000000000001, null]
    stop_force: [16.43, null]
  votes: {moving: 949, still: 51}
  support: 59
- if:
    peak_cos: [null, 0.653]
    probe_kept: [2.8484999999999996, null]
  votes: {still: 1000}
  support: 8
- if:
    peak_cos: [0.653, null]
    probe_kept: [null, 0.525]
    turn_cos: [null, 0.87]
    rise: [null, 4.615]
  votes: {still: 1000}
  support: 19
- if:
    peak_cos: [0.653, null]
    probe_kept: [null, 0.525]
    turn_cos: [null, 0.87]
    rise: [4.615, null]
    onset_cos: [null, 0.9904999999999999]
    axis_cos: [null, 0.6120000000000001]
    probe_follow: [null, 0.8694999999999999]
  votes: {moving: 1000}
  support: 6
- if:
    peak_cos: [0.653, null]
    probe_kept: [null, 0.525]
    turn_cos: [null, 0.87]
    rise: [4.615, null]
    onset_cos: [null, 0.9904999999999999]
    axis_cos: [null, 0.6120000000000001]
    probe_follow: [0.8694999999999999, null]
  votes: {still: 1000}
  support: 3
- if:
    peak_cos: [0.653, null]
    probe_kept: [null, 0.525]
    turn_cos: [null, 0.87]
    rise: [4.615, null]
    onset_cos: [null, 0.9904999999999999]
    axis_cos: [0.6120000000000001, null]
  votes: {moving: 1000}
  support: 48
- if:
    peak_cos: [0.653, null]
    probe_kept: [null, 0.525]
    turn_cos: [null, 0.87]
    rise: [4.615, null]
    onset_cos: [0.9904999999999999, null]
  votes: {moving: 333, still: 667}
  support: 3
- if:
    peak_cos: [0.653, 0.9915]
    probe_kept: [null, 0.525]
    turn_cos: [0.87, null]
    probe_peak: [null, 1.3135]
    probe_follow: [null, 0.1775]
    trend: [null, -0.077]
    onset_cos: [null, 0.9964999999999999]
  votes: {moving: 818, still: 182}
  support: 22
- if:
    peak_cos: [0.653, 0.9915]
    probe_kept: [null, 0.525]
    turn_cos: [0.87, null]
    probe_peak: [null, 1.3135]
    probe_follow: [null, 0.1775]
    trend: [null, -0.077]
    onset_cos: [0.9964999999999999, null]
  votes: {still: 1000}
  support: 7
- if:
    peak_cos: [0.9915, null]
    probe_kept: [null, 0.525]
    turn_cos: [0.87, null]
    probe_peak: [null, 1.3135]
    probe_follow: [null, 0.1775]
    trend: [null, -0.077]
  votes: {still: 1000}
  support: 68
- if:
    peak_cos: [0.653, 0.9895]
    probe_kept: [null, 0.525]
    turn_cos: [0.87, null]
    probe_peak: [null, 1.3135]
    probe_follow: [null, 0.1775]
    trend: [-0.077, null]
  votes: {moving: 1000}
  support: 22
- if:
    peak_cos: [0.9895, null]
    probe_kept: [null, 0.525]
    turn_cos: [0.87, null]
    probe_peak: [null, 1.3135]
    probe_follow: [null, 0.1775]
    trend: [-0.077, null]
    stop_force: [null, 341.38]
    operation: [null, 1.0]
  votes: {moving: 1000}
  support: 1
- if:
    peak_cos: [0.9895, null]
    probe_kept: [null, 0.525]
    turn_cos: [0.87, null]
    probe_peak: [null, 1.3135]
    probe_follow: [null, 0.1775]
    trend: [-0.077, null]
    stop_force: [null, 341.38]
    operation: [1.0, null]
  votes: {still: 1000}
  support: 8
- if:
    peak_cos: [0.9895, null]
    probe_kept: [null, 0.525]
    turn_cos: [0.87, null]
    probe_peak: [null, 1.3135]
    probe_follow: [null, 0.1775]
    trend: [-0.077, null]
    stop_force: [341.38, null]
  votes: {moving: 1000}
  support: 2
- if:
    peak_cos: [0.653, null]
    probe_kept: [null, 0.525]
    turn_cos: [0.87, null]
    probe_peak: [null, 1.3135]
    probe_follow: [0.1775, null]
    onset_cos: [null, 0.158]
    axis_cos: [null, 0.9575]
  votes: {moving: 200, still: 800}
  support: 5
- if:
    peak_cos: [0.653, null]
    probe_kept: [null, 0.525]
    turn_cos: [0.87, null]
    probe_peak: [null, 1.3135]
    probe_follow: [0.1775, null]
    onset_cos: [0.158, 0.9975]
    axis_cos: [null, 0.9575]
  votes: {still: 1000}
  support: 141
- if:
    peak_cos: [0.653, null]
    probe_kept: [null, 0.183]
    turn_cos: [0.87, null]
    probe_peak: [null, 1.123]
    probe_follow: [0.1775, null]
    onset_cos: [null, 0.9855]
    axis_cos: [0.9575, null]
    rise: [null, 228.545]
    push_kept: [null, 1.053]
  votes: {moving: 83, still: 917}
  support: 36
- if:
    peak_cos: [0.653, null]
    probe_kept: [null, 0.183]
    turn_cos: [0.87, null]
    probe_peak: [1.123, 1.3135]
    probe_follow: [0.1775, null]
    onset_cos: [null, 0.9855]
    axis_cos: [0.9575, null]
    rise: [null, 228.545]
    push_kept: [null, 1.053]
  votes: {moving: 600, still: 400}
  support: 5
- if:
    peak_cos: [0.653, null]
    probe_kept: [null, 0.183]
    turn_cos: [0.87, null]
    probe_peak: [null, 1.3135]
    probe_follow: [0.1775, null]
    onset_cos: [null, 0.9855]
    axis_cos: [0.9575, null]
    rise: [null, 228.545]
    push_kept: [1.053, null]
  votes: {moving: 1000}
  support: 4
- if:
    peak_cos: [0.653, null]
    probe_kept: [null, 0.183]
    turn_cos: [0.87, null]
    probe_peak: [null, 1.3135]
    probe_follow: [0.1775, null]
    onset_cos: [0.9855, 0.9975]
    axis_cos: [0.9575, null]
    rise: [null, 228.545]
  votes: {still: 1000}
  support: 118
- if:
    peak_cos: [0.653, null]
    probe_kept: [null, 0.183]
    turn_cos: [0.87, null]
    probe_peak: [null, 1.3135]
    probe_follow: [0.1775, null]
    onset_cos: [null, 0.9975]
    axis_cos: [0.9575, null]
    rise: [228.545, null]
  votes: {moving: 571, still: 429}
  support: 7
- if:
    peak_cos: [0.653, null]
    probe_kept: [0.183, 0.525]
    turn_cos: [0.87, null]
    probe_peak: [null, 1.3135]
    probe_follow: [0.1775, null]
    onset_cos: [null, 0.9975]
    axis_cos: [0.9575, null]
    force: [null, 325.04999999999995]
  votes: {moving: 500, still: 500}
  support: 2
- if:
    peak_cos: [0.653, null]
    probe_kept: [0.183, 0.525]
    turn_cos: [0.87, null]
    probe_peak: [null, 1.3135]
    probe_follow: [0.1775, null]
    onset_cos: [null, 0.9975]
    axis_cos: [0.9575, null]
    force: [325.04999999999995, null]
  votes: {moving: 1000}
  support: 14
- if:
    peak_cos: [0.653, null]
    probe_kept: [null, 0.1205]
    turn_cos: [0.87, null]
    probe_peak: [null, 1.3135]
    probe_follow: [0.1775, null]
    onset_cos: [0.9975, null]
  votes: {still: 1000}
  support: 267
- if:
    peak_cos: [0.653, null]
    probe_kept: [0.1205, 0.525]
    turn_cos: [0.87, null]
    probe_peak: [null, 1.3135]
    probe_follow: [0.1775, null]
    onset_cos: [0.9975, null]
  votes: {moving: 1000}
  support: 1
- if:
    peak_cos: [0.653, null]
    probe_kept: [null, 0.525]
    turn_cos: [0.87, null]
    probe_peak: [1.3135, 1.396]
    stop_force: [null, 413.11]
  votes: {moving: 1000}
  support: 2
- if:
    peak_cos: [0.653, null]
    probe_kept: [null, 0.525]
    turn_cos: [0.87, null]
    probe_peak: [1.396, 1.4929999999999999]
    stop_force: [null, 413.11]
  votes: {still: 1000}
  support: 5
- if:
    peak_cos: [0.653, null]
    probe_kept: [null, 0.525]
    turn_cos: [0.87, null]
    probe_peak: [1.4929999999999999, null]
    stop_force: [null, 413.11]
    probe_first: [null, 31.555]
  votes: {still: 1000}
  support: 1
- if:
    peak_cos: [0.653, null]
    probe_kept: [null, 0.525]
    turn_cos: [0.87, null]
    probe_peak: [1.4929999999999999, null]
    stop_force: [null, 413.11]
    probe_first: [31.555, null]
  votes: {moving: 1000}
  support: 7
- if:
    peak_cos: [0.653, null]
    probe_kept: [null, 0.525]
    turn_cos: [0.87, null]
    probe_peak: [1.3135, null]
    stop_force: [413.11, null]
  votes: {moving: 1000}
  support: 11
- if:
    peak_cos: [0.653, null]
    probe_kept: [0.525, null]
    force: [null, 137.785]
    probe_follow: [null, 0.9565]
  votes: {still: 1000}
  support: 6
- if:
    peak_cos: [0.653, null]
    probe_kept: [0.525, null]
    force: [null, 137.785]
    probe_follow: [0.9565, null]
  votes: {moving: 1000}
  support: 83
- if:
    peak_cos: [0.653, null]
    probe_kept: [0.525, null]
    force: [137.785, null]
    turn_cos: [null, 0.986]
  votes: {moving: 1000}
  support: 21
- if:
    peak_cos: [0.653, null]
    probe_kept: [0.525, null]
    force: [137.785, null]
    turn_cos: [0.986, null]
    operation: [null, 1.5]
    rise: [null, 115.03999999999999]
    probe_peak: [null, 1.5415]
    probe_mid: [null, 1.0385]
  votes: {still: 1000}
  support: 20
- if:
    peak_cos: [0.653, null]
    probe_kept: [0.525, null]
    force: [137.785, null]
    turn_cos: [0.986, null]
    operation: [null, 1.5]
    rise: [null, 115.03999999999999]
    probe_peak: [null, 1.5415]
    probe_mid: [1.0385, null]
  votes: {moving: 500, still: 500}
  support: 2
- if:
    peak_cos: [0.653, null]
    probe_kept: [0.525, null]
    force: [137.785, null]
    turn_cos: [0.986, null]
    operation: [null, 1.5]
    rise: [null, 115.03999999999999]
    probe_peak: [1.5415, null]
  votes: {moving: 1000}
  support: 1
- if:
    peak_cos: [0.653, null]
    probe_kept: [0.525, null]
    force: [137.785, null]
    turn_cos: [0.986, null]
    operation: [null, 1.5]
    rise: [115.03999999999999, null]
    lateral_share: [null, 0.705]
  votes: {moving: 1000}
  support: 9
- if:
    peak_cos: [0.653, null]
    probe_kept: [0.525, null]
    force: [137.785, null]
    turn_cos: [0.986, null]
    operation: [null, 1.5]
    rise: [115.03999999999999, null]
    lateral_share: [0.705, null]
  votes: {still: 1000}
  support: 1
- if:
    peak_cos: [0.653, null]
    probe_kept: [0.525, null]
    force: [137.785, null]
    turn_cos: [0.986, null]
    operation: [1.5, null]
  votes: {moving: 1000}
  support: 8
- if:
    axis_cos: [null, -0.9924999999999999]
    peak_cos: [null, 0.564]
    operation: [null, 0.5]
    force: [null, 2.02]
  votes: {moving: 667, still: 333}
  support: 3
- if:
    axis_cos: [null, -0.9924999999999999]
    peak_cos: [null, 0.564]
    operation: [null, 0.5]
    force: [2.02, null]
  votes: {still: 1000}
  support: 18
- if:
    axis_cos: [null, -0.9924999999999999]
    peak_cos: [null, 0.564]
    operation: [0.5, null]
  votes: {moving: 915, still: 85}
  support: 59
- if:
    axis_cos: [-0.9924999999999999, 0.652]
    peak_cos: [null, 0.3805]
    probe_kept: [null, 2.761]
  votes: {moving: 993, still: 7}
  support: 583
- if:
    axis_cos: [-0.9924999999999999, 0.652]
    peak_cos: [0.3805, 0.564]
    probe_kept: [null, 2.761]
    stop_force: [null, 17.85]
    push_kept: [null, 0.7765]
  votes: {moving: 1000}
  support: 4
- if:
    axis_cos: [-0.9924999999999999, 0.652]
    peak_cos: [0.3805, 0.564]
    probe_kept: [null, 2.761]
    stop_force: [null, 17.85]
    push_kept: [0.7765, null]
  votes: {still: 1000}
  support: 5
- if:
    axis_cos: [-0.9924999999999999, 0.652]
    peak_cos: [0.3805, 0.564]
    probe_kept: [null, 2.761]
    stop_force: [17.85, null]
  votes: {moving: 944, still: 56}
  support: 36
- if:
    axis_cos: [-0.9924999999999999, -0.391]
    peak_cos: [null, 0.564]
    probe_kept: [2.761, null]
  votes: {still: 1000}
  support: 4
- if:
    axis_cos: [-0.391, 0.652]
    peak_cos: [null, 0.564]
    probe_kept: [2.761, null]
  votes: {moving: 1000}
  support: 2
- if:
    axis_cos: [null, 0.652]
    peak_cos: [0.564, null]
    probe_kept: [null, 0.8825000000000001]
    probe_mid: [null, 0.1945]
    trend: [null, -0.8594999999999999]
  votes: {moving: 1000}
  support: 9
- if:
    axis_cos: [null, 0.652]
    peak_cos: [0.564, null]
    probe_kept: [null, 0.8825000000000001]
    probe_mid: [null, 0.1945]
    trend: [-0.8594999999999999, null]
    onset_cos: [null, 0.5275]
  votes: {still: 1000}
  support: 16
- if:
    axis_cos: [null, 0.652]
    peak_cos: [0.564, null]
    probe_kept: [null, 0.8825000000000001]
    probe_mid: [null, 0.1945]
    trend: [-0.8594999999999999, null]
    onset_cos: [0.5275, null]
  votes: {moving: 842, still: 158}
  support: 19
- if:
    axis_cos: [null, 0.652]
    peak_cos: [0.564, null]
    probe_kept: [null, 0.8825000000000001]
    probe_mid: [0.1945, null]
    change: [null, 0.106]
    probe_peak: [null, 0.966]
  votes: {moving: 400, still: 600}
  support: 5
- if:
    axis_cos: [null, 0.652]
    peak_cos: [0.564, null]
    probe_kept: [null, 0.8825000000000001]
    probe_mid: [0.1945, null]
    change: [null, 0.106]
    probe_peak: [0.966, null]
    operation: [null, 1.5]
  votes: {still: 1000}
  support: 34
- if:
    axis_cos: [null, 0.652]
    peak_cos: [0.564, null]
    probe_kept: [null, 0.8825000000000001]
    probe_mid: [0.1945, null]
    change: [null, 0.106]
    probe_peak: [0.966, null]
    operation: [1.5, null]
  votes: {moving: 1000}
  support: 1
- if:
    axis_cos: [null, 0.652]
    peak_cos: [0.564, null]
    probe_kept: [null, 0.163]
    probe_mid: [0.1945, null]
    change: [0.106, null]
  votes: {moving: 1000}
  support: 5
- if:
    axis_cos: [null, 0.652]
    peak_cos: [0.564, null]
    probe_kept: [0.163, 0.8825000000000001]
    probe_mid: [0.1945, null]
    change: [0.106, null]
  votes: {moving: 333, still: 667}
  support: 6
- if:
    axis_cos: [null, 0.652]
    peak_cos: [0.564, null]
    probe_kept: [0.8825000000000001, null]
    rise: [null, 73.525]
    probe_peak: [null, 1.0145]
  votes: {moving: 500, still: 500}
  support: 2
- if:
    axis_cos: [null, 0.652]
    peak_cos: [0.564, null]
    probe_kept: [0.8825000000000001, null]
    rise: [null, 73.525]
    probe_peak: [1.0145, null]
  votes: {moving: 1000}
  support: 31
- if:
    axis_cos: [null, 0.652]
    peak_cos: [0.564, null]
    probe_kept: [0.8825000000000001, null]
    rise: [73.525, null]
  votes: {still: 1000}
  support: 4
- if:
    axis_cos: [0.652, null]
    stop_force: [null, 90.49000000000001]
    peak_cos: [null, 0.9895]
    probe_kept: [null, 0.0295]
  votes: {moving: 1000}
  support: 31
- if:
    axis_cos: [0.652, null]
    stop_force: [null, 90.49000000000001]
    peak_cos: [null, 0.9895]
    probe_kept: [0.0295, 0.244]
    probe_follow: [null, 0.21100000000000002]
  votes: {moving: 1000}
  support: 9
- if:
    axis_cos: [0.652, null]
    stop_force: [null, 90.49000000000001]
    peak_cos: [null, 0.9895]
    probe_kept: [0.0295, 0.244]
    probe_follow: [0.21100000000000002, null]
    push_kept: [null, 1.532]
  votes: {still: 1000}
  support: 13
- if:
    axis_cos: [0.652, null]
    stop_force: [null, 90.49000000000001]
    peak_cos: [null, 0.9895]
    probe_kept: [0.0295, 0.244]
    probe_follow: [0.21100000000000002, null]
    push_kept: [1.532, null]
  votes: {moving: 1000}
  support: 2
- if:
    axis_cos: [0.652, null]
    stop_force: [null, 90.49000000000001]
    peak_cos: [null, 0.9895]
    probe_kept: [0.244, null]
    probe_mid: [null, 0.41]
  votes: {still: 1000}
  support: 1
- if:
    axis_cos: [0.652, null]
    stop_force: [null, 90.49000000000001]
    peak_cos: [null, 0.9895]
    probe_kept: [0.244, null]
    probe_mid: [0.41, null]
  votes: {moving: 1000}
  support: 68
- if:
    axis_cos: [0.652, null]
    stop_force: [null, 90.49000000000001]
    peak_cos: [0.9895, null]
  votes: {still: 1000}
  support: 19
- if:
    axis_cos: [0.652, 0.9735]
    stop_force: [90.49000000000001, null]
    onset_cos: [null, 0.9924999999999999]
    probe_follow: [null, 0.402]
  votes: {moving: 972, still: 28}
  support: 36
- if:
    axis_cos: [0.9735, null]
    stop_force: [90.49000000000001, null]
    onset_cos: [null, 0.9924999999999999]
    probe_follow: [null, 0.402]
    probe_first: [null, 275.165]
  votes: {moving: 125, still: 875}
  support: 24
- if:
    axis_cos: [0.9735, null]
    stop_force: [90.49000000000001, null]
    onset_cos: [null, 0.9924999999999999]
    probe_follow: [null, 0.402]
    probe_first: [275.165, null]
  votes: {moving: 1000}
  support: 11
- if:
    axis_cos: [0.652, null]
    stop_force: [90.49000000000001, null]
    onset_cos: [null, 0.9924999999999999]
    probe_follow: [0.402, null]
    probe_kept: [null, 0.498]
    peak_cos: [null, 0.9025000000000001]
  votes: {still: 1000}
  support: 139
- if:
    axis_cos: [0.652, null]
    stop_force: [90.49000000000001, null]
    onset_cos: [null, 0.9924999999999999]
    probe_follow: [0.402, null]
    probe_kept: [null, 0.498]
    peak_cos: [0.9025000000000001, null]
    probe_mid: [null, 0.362]
    force: [null, 418.97]
  votes: {still: 1000}
  support: 29
- if:
    axis_cos: [0.652, null]
    stop_force: [90.49000000000001, null]
    onset_cos: [null, 0.9924999999999999]
    probe_follow: [0.402, null]
    probe_kept: [null, 0.498]
    peak_cos: [0.9025000000000001, null]
    probe_mid: [null, 0.362]
    force: [418.97, null]
    operation: [null, 1.0]
    trend: [null, 0.03900000000000001]
  votes: {still: 1000}
  support: 6
- if:
    axis_cos: [0.652, null]
    stop_force: [90.49000000000001, null]
    onset_cos: [null, 0.9924999999999999]
    probe_follow: [0.402, null]
    probe_kept: [null, 0.498]
    peak_cos: [0.9025000000000001, null]
    probe_mid: [null, 0.362]
    force: [418.97, null]
    operation: [null, 1.0]
    trend: [0.03900000000000001, null]
  votes: {moving: 1000}
  support: 1
- if:
    axis_cos: [0.652, null]
    stop_force: [90.49000000000001, null]
    onset_cos: [null, 0.9924999999999999]
    probe_follow: [0.402, null]
    probe_kept: [null, 0.498]
    peak_cos: [0.9025000000000001, null]
    probe_mid: [null, 0.362]
    force: [418.97, null]
    operation: [1.0, null]
  votes: {moving: 1000}
  support: 3
- if:
    axis_cos: [0.652, null]
    stop_force: [90.49000000000001, null]
    onset_cos: [null, 0.9924999999999999]
    probe_follow: [0.402, 0.571]
    probe_kept: [null, 0.498]
    peak_cos: [0.9025000000000001, null]
    probe_mid: [0.362, null]
  votes: {moving: 250, still: 750}
  support: 4
- if:
    axis_cos: [0.652, null]
    stop_force: [90.49000000000001, null]
    onset_cos: [null, 0.9924999999999999]
    probe_follow: [0.571, null]
    probe_kept: [null, 0.498]
    peak_cos: [0.9025000000000001, null]
    probe_mid: [0.362, null]
  votes: {moving: 1000}
  support: 15
- if:
    axis_cos: [0.652, null]
    stop_force: [90.49000000000001, null]
    onset_cos: [null, 0.9924999999999999]
    probe_follow: [0.402, null]
    probe_kept: [0.498, null]
    rise: [null, 38.879999999999995]
    push_kept: [null, 0.9324999999999999]
  votes: {moving: 1000}
  support: 1
- if:
    axis_cos: [0.652, null]
    stop_force: [90.49000000000001, null]
    onset_cos: [null, 0.9924999999999999]
    probe_follow: [0.402, null]
    probe_kept: [0.498, null]
    rise: [null, 38.879999999999995]
    push_kept: [0.9324999999999999, null]
  votes: {still: 1000}
  support: 11
- if:
    axis_cos: [0.652, null]
    stop_force: [90.49000000000001, null]
    onset_cos: [null, 0.9924999999999999]
    probe_follow: [0.402, null]
    probe_kept: [0.498, null]
    rise: [38.879999999999995, null]
    turn_cos: [null, 0.9975]
  votes: {moving: 1000}
  support: 31
- if:
    axis_cos: [0.652, null]
    stop_force: [90.49000000000001, null]
    onset_cos: [null, 0.9924999999999999]
    probe_follow: [0.402, null]
    probe_kept: [0.498, null]
    rise: [38.879999999999995, null]
    turn_cos: [0.9975, null]
  votes: {moving: 500, still: 500}
  support: 10
- if:
    axis_cos: [0.652, 0.9535]
    stop_force: [90.49000000000001, null]
    onset_cos: [0.9924999999999999, null]
    probe_follow: [null, 0.878]
  votes: {moving: 1000}
  support: 3
- if:
    axis_cos: [0.9535, null]
    stop_force: [90.49000000000001, null]
    onset_cos: [0.9924999999999999, null]
    probe_follow: [null, 0.878]
    change: [null, 0.099]
  votes: {still: 1000}
  support: 375
- if:
    axis_cos: [0.9535, null]
    stop_force: [90.49000000000001, null]
    onset_cos: [0.9924999999999999, null]
    probe_follow: [null, 0.878]
    change: [0.099, null]
    rise: [null, 159.8]
  votes: {still: 1000}
  support: 62
- if:
    axis_cos: [0.9535, null]
    stop_force: [90.49000000000001, null]
    onset_cos: [0.9924999999999999, null]
    probe_follow: [null, 0.878]
    change: [0.099, null]
    rise: [159.8, null]
  votes: {moving: 1000}
  support: 4
- if:
    axis_cos: [0.652, null]
    stop_force: [90.49000000000001, null]
    onset_cos: [0.9924999999999999, null]
    probe_follow: [0.878, null]
    turn_cos: [null, 0.9935]
  votes: {moving: 1000}
  support: 12
- if:
    axis_cos: [0.652, null]
    stop_force: [90.49000000000001, null]
    onset_cos: [0.9924999999999999, null]
    probe_follow: [0.878, null]
    turn_cos: [0.9935, null]
  votes: {still: 1000}
  support: 5
- if:
    onset_cos: [null, 0.6445000000000001]
    lateral_share: [null, 0.502]
    probe_hold: [null, 3.9234999999999998]
    peak_cos: [null, 0.641]
    axis_cos: [null, -0.9995]
    push_kept: [null, -0.0020000000000000018]
    probe_first: [null, 5.645]
  votes: {moving: 700, still: 300}
  support: 40
- if:
    onset_cos: [null, 0.6445000000000001]
    lateral_share: [null, 0.502]
    probe_hold: [null, 3.9234999999999998]
    peak_cos: [null, 0.641]
    axis_cos: [null, -0.9995]
    push_kept: [null, -0.0020000000000000018]
    probe_first: [5.645, null]
  votes: {moving: 1000}
  support: 23
- if:
    onset_cos: [null, 0.6445000000000001]
    lateral_share: [null, 0.502]
    probe_hold: [null, 3.9234999999999998]
    peak_cos: [null, 0.641]
    axis_cos: [null, -0.9995]
    push_kept: [-0.0020000000000000018, null]
  votes: {still: 1000}
  support: 3
- if:
    onset_cos: [null, 0.6445000000000001]
    lateral_share: [null, 0.502]
    probe_hold: [null, 3.9234999999999998]
    peak_cos: [null, 0.641]
    axis_cos: [-0.9995, null]
  votes: {moving: 1000}
  support: 113
- if:
    onset_cos: [null, 0.6445000000000001]
    lateral_share: [null, 0.502]
    probe_hold: [null, 3.9234999999999998]
    peak_cos: [0.641, null]
    change: [null, 0.027]
    probe_kept: [null, 0.2315]
  votes: {still: 1000}
  support: 10
- if:
    onset_cos: [null, 0.6445000000000001]
    lateral_share: [null, 0.502]
    probe_hold: [null, 3.9234999999999998]
    peak_cos: [0.641, null]
    change: [null, 0.027]
    probe_kept: [0.2315, null]
  votes: {moving: 1000}
  support: 1
- if:
    onset_cos: [null, 0.6445000000000001]
    lateral_share: [null, 0.2315]
    probe_hold: [null, 3.9234999999999998]
    peak_cos: [0.641, null]
    change: [0.027, null]
    stop_force: [null, 27.509999999999998]
  votes: {moving: 1000}
  support: 4
- if:
    onset_cos: [null, 0.6445000000000001]
    lateral_share: [0.2315, 0.502]
    probe_hold: [null, 3.9234999999999998]
    peak_cos: [0.641, null]
    change: [0.027, null]
    stop_force: [null, 27.509999999999998]
  votes: {still: 1000}
  support: 13
- if:
    onset_cos: [null, 0.6445000000000001]
    lateral_share: [null, 0.502]
    probe_hold: [null, 3.9234999999999998]
    peak_cos: [0.641, null]
    change: [0.027, null]
    stop_force: [27.509999999999998, null]
    turn_cos: [null, 0.9935]
  votes: {moving: 1000}
  support: 40
- if:
    onset_cos: [null, 0.6445000000000001]
    lateral_share: [null, 0.502]
    probe_hold: [null, 3.9234999999999998]
    peak_cos: [0.641, null]
    change: [0.027, null]
    stop_force: [27.509999999999998, null]
    turn_cos: [0.9935, null]
    trend: [null, -0.273]
  votes: {still: 1000}
  support: 1
- if:
    onset_cos: [null, 0.6445000000000001]
    lateral_share: [null, 0.502]
    probe_hold: [null, 3.9234999999999998]
    peak_cos: [0.641, null]
    change: [0.027, null]
    stop_force: [27.509999999999998, 140.575]
    turn_cos: [0.9935, null]
    trend: [-0.273, null]
  votes: {moving: 1000}
  support: 15
- if:
    onset_cos: [null, 0.6445000000000001]
    lateral_share: [null, 0.502]
    probe_hold: [null, 3.9234999999999998]
    peak_cos: [0.641, null]
    change: [0.027, null]
    stop_force: [140.575, null]
    turn_cos: [0.9935, null]
    trend: [-0.273, null]
  votes: {still: 1000}
  support: 2
- if:
    onset_cos: [null, 0.6445000000000001]
    lateral_share: [null, 0.502]
    probe_hold: [3.9234999999999998, null]
  votes: {still: 1000}
  support: 6
- if:
    onset_cos: [null, 0.6445000000000001]
    lateral_share: [0.502, null]
    change: [null, 0.07050000000000001]
    probe_mid: [null, 0.766]
    axis_cos: [null, -0.175]
    trend: [null, -0.022]
  votes: {moving: 1000}
  support: 3
- if:
    onset_cos: [null, 0.6445000000000001]
    lateral_share: [0.502, null]
    change: [null, 0.07050000000000001]
    probe_mid: [null, 0.766]
    axis_cos: [null, -0.175]
    trend: [-0.022, null]
  votes: {still: 1000}
  support: 4
- if:
    onset_cos: [null, 0.6445000000000001]
    lateral_share: [0.502, null]
    change: [null, 0.07050000000000001]
    probe_mid: [null, 0.766]
    axis_cos: [-0.175, null]
    peak_cos: [null, 0.3685]
  votes: {moving: 1000}
  support: 24
- if:
    onset_cos: [null, 0.6445000000000001]
    lateral_share: [0.502, null]
    change: [null, 0.0525]
    probe_mid: [null, 0.766]
    axis_cos: [-0.175, null]
    peak_cos: [0.3685, null]
  votes: {moving: 1000}
  support: 4
- if:
    onset_cos: [null, 0.6445000000000001]
    lateral_share: [0.502, null]
    change: [0.0525, 0.07050000000000001]
    probe_mid: [null, 0.766]
    axis_cos: [-0.175, null]
    peak_cos: [0.3685, null]
  votes: {still: 1000}
  support: 2
- if:
    onset_cos: [null, 0.6445000000000001]
    lateral_share: [0.502, null]
    change: [null, 0.07050000000000001]
    probe_mid: [0.766, null]
    trend: [null, 0.0815]
  votes: {moving: 1000}
  support: 214
- if:
    onset_cos: [null, 0.6445000000000001]
    lateral_share: [0.502, null]
    change: [null, 0.07050000000000001]
    probe_mid: [0.766, null]
    trend: [0.0815, null]
  votes: {moving: 800, still: 200}
  support: 5
- if:
    onset_cos: [null, 0.6445000000000001]
    lateral_share: [0.502, null]
    change: [0.07050000000000001, null]
  votes: {moving: 1000}
  support: 292
- if:
    onset_cos: [0.6445000000000001, 0.9895]
    probe_kept: [null, 0.5265]
    probe_follow: [null, 0.2535]
    axis_cos: [null, -0.454]
    stop_force: [null, 783.91]
  votes: {still: 1000}
  support: 9
- if:
    onset_cos: [0.6445000000000001, 0.9895]
    probe_kept: [null, 0.5265]
    probe_follow: [null, 0.2535]
    axis_cos: [null, -0.454]
    stop_force: [783.91, null]
  votes: {moving: 1000}
  support: 1
- if:
    onset_cos: [0.6445000000000001, 0.911]
    probe_kept: [null, 0.5265]
    probe_follow: [null, 0.2535]
    axis_cos: [-0.454, null]
    lateral_share: [null, 0.1605]
  votes: {still: 1000}
  support: 6
- if:
    onset_cos: [0.911, 0.9895]
    probe_kept: [null, 0.5265]
    probe_follow: [null, 0.2535]
    axis_cos: [-0.454, null]
    lateral_share: [null, 0.1605]
  votes: {moving: 600, still: 400}
  support: 10
- if:
    onset_cos: [0.6445000000000001, 0.9895]
    probe_kept: [null, 0.5265]
    probe_follow: [null, 0.2535]
    axis_cos: [-0.454, null]
    lateral_share: [0.1605, null]
  votes: {moving: 963, still: 37}
  support: 82
- if:
    onset_cos: [0.9895, null]
    probe_kept: [null, 0.5265]
    probe_follow: [null, 0.2535]
    trend: [null, 0.226]
    axis_cos: [null, 0.9544999999999999]
  votes: {moving: 400, still: 600}
  support: 5
- if:
    onset_cos: [0.9895, null]
    probe_kept: [null, 0.5265]
    probe_follow: [null, 0.2535]
    trend: [null, 0.226]
    axis_cos: [0.9544999999999999, null]
    push_kept: [null, 1.307]
    operation: [null, 1.0]
  votes: {moving: 125, still: 875}
  support: 8
- if:
    onset_cos: [0.9895, null]
    probe_kept: [null, 0.5265]
    probe_follow: [null, 0.2535]
    trend: [null, 0.226]
    axis_cos: [0.9544999999999999, null]
    push_kept: [null, 1.307]
    operation: [1.0, null]
  votes: {still: 1000}
  support: 103
- if:
    onset_cos: [0.9895, null]
    probe_kept: [null, 0.5265]
    probe_follow: [null, 0.2535]
    trend: [null, 0.226]
    axis_cos: [0.9544999999999999, null]
    push_kept: [1.307, null]
  votes: {moving: 1000}
  support: 1
- if:
    onset_cos: [0.9895, null]
    probe_kept: [null, 0.5265]
    probe_follow: [null, 0.2535]
    trend: [0.226, null]
  votes: {moving: 1000}
  support: 3
- if:
    onset_cos: [0.6445000000000001, null]
    probe_kept: [null, 0.5265]
    probe_follow: [0.2535, null]
    probe_peak: [null, 1.4954999999999998]
    turn_cos: [null, 0.9915]
    change: [null, 0.1085]
    rise: [null, 183.34]
    push_kept: [null, 0.8069999999999999]
    axis_cos: [null, 0.987]
  votes: {moving: 667, still: 333}
  support: 3
- if:
    onset_cos: [0.6445000000000001, null]
    probe_kept: [null, 0.5265]
    probe_follow: [0.2535, null]
    probe_peak: [null, 1.4954999999999998]
    turn_cos: [null, 0.9915]
    change: [null, 0.1085]
    rise: [null, 183.34]
    push_kept: [null, 0.8069999999999999]
    axis_cos: [0.987, null]
  votes: {still: 1000}
  support: 9
- if:
    onset_cos: [0.6445000000000001, null]
    probe_kept: [null, 0.5265]
    probe_follow: [0.2535, null]
    probe_peak: [null, 1.4954999999999998]
    turn_cos: [null, 0.9915]
    change: [null, 0.1085]
    rise: [null, 183.34]
    push_kept: [0.8069999999999999, null]
  votes: {still: 1000}
  support: 78
- if:
    onset_cos: [0.6445000000000001, null]
    probe_kept: [null, 0.5265]
    probe_follow: [0.2535, null]
    probe_peak: [null, 1.4954999999999998]
    turn_cos: [null, 0.9915]
    change: [null, 0.1085]
    rise: [183.34, null]
  votes: {moving: 600, still: 400}
  support: 5
- if:
    onset_cos: [0.6445000000000001, null]
    probe_kept: [null, 0.5265]
    probe_follow: [0.2535, null]
    probe_peak: [null, 1.4954999999999998]
    turn_cos: [null, 0.9915]
    change: [0.1085, null]
    probe_mid: [null, 0.076]
  votes: {moving: 1000}
  support: 8
- if:
    onset_cos: [0.6445000000000001, null]
    probe_kept: [null, 0.5265]
    probe_follow: [0.2535, null]
    probe_peak: [null, 1.4954999999999998]
    turn_cos: [null, 0.9915]
    change: [0.1085, null]
    probe_mid: [0.076, null]
    probe_first: [null, 307.025]
  votes: {still: 1000}
  support: 20
- if:
    onset_cos: [0.6445000000000001, null]
    probe_kept: [null, 0.5265]
    probe_follow: [0.2535, null]
    probe_peak: [null, 1.4954999999999998]
    turn_cos: [null, 0.9915]
    change: [0.1085, null]
    probe_mid: [0.076, null]
    probe_first: [307.025, null]
  votes: {moving: 750, still: 250}
  support: 8
- if:
    onset_cos: [0.6445000000000001, 0.794]
    probe_kept: [null, 0.5265]
    probe_follow: [0.2535, null]
    probe_peak: [null, 1.4954999999999998]
    turn_cos: [0.9915, null]
  votes: {still: 1000}
  support: 86
- if:
    onset_cos: [0.794, 0.9955]
    probe_kept: [null, 0.244]
    probe_follow: [0.2535, null]
    probe_peak: [null, 1.4954999999999998]
    turn_cos: [0.9915, null]
  votes: {moving: 55, still: 945}
  support: 73
- if:
    onset_cos: [0.794, 0.9955]
    probe_kept: [0.244, 0.5265]
    probe_follow: [0.2535, null]
    probe_peak: [null, 1.4954999999999998]
    turn_cos: [0.9915, null]
  votes: {moving: 750, still: 250}
  support: 4
- if:
    onset_cos: [0.9955, null]
    probe_kept: [null, 0.5265]
    probe_follow: [0.2535, null]
    probe_peak: [null, 1.4954999999999998]
    turn_cos: [0.9915, null]
  votes: {still: 1000}
  support: 258
- if:
    onset_cos: [0.6445000000000001, null]
    probe_kept: [null, 0.5265]
    probe_follow: [0.2535, null]
    probe_peak: [1.4954999999999998, null]
  votes: {moving: 1000}
  support: 15
- if:
    onset_cos: [0.6445000000000001, null]
    probe_kept: [0.5265, null]
    trend: [null, 0.1105]
    axis_cos: [null, 0.164]
    probe_hold: [null, 1.134]
  votes: {still: 1000}
  support: 16
- if:
    onset_cos: [0.6445000000000001, null]
    probe_kept: [0.5265, null]
    trend: [null, 0.1105]
    axis_cos: [null, 0.164]
    probe_hold: [1.134, null]
  votes: {moving: 1000}
  support: 1
- if:
    onset_cos: [0.6445000000000001, null]
    probe_kept: [0.5265, null]
    trend: [null, 0.1105]
    axis_cos: [0.164, null]
    operation: [null, 1.5]
    probe_follow: [null, 0.9915]
  votes: {still: 1000}
  support: 8
- if:
    onset_cos: [0.6445000000000001, null]
    probe_kept: [0.5265, null]
    trend: [null, 0.1105]
    axis_cos: [0.164, null]
    operation: [null, 1.5]
    probe_follow: [0.9915, null]
    probe_first: [null, 216.335]
  votes: {moving: 1000}
  support: 30
- if:
    onset_cos: [0.6445000000000001, null]
    probe_kept: [0.5265, null]
    trend: [null, 0.1105]
    axis_cos: [0.164, 0.7755000000000001]
    operation: [null, 1.5]
    probe_follow: [0.9915, null]
    probe_first: [216.335, null]
  votes: {still: 1000}
  support: 8
- if:
    onset_cos: [0.6445000000000001, null]
    probe_kept: [0.5265, null]
    trend: [null, 0.1105]
    axis_cos: [0.7755000000000001, null]
    operation: [null, 1.5]
    probe_follow: [0.9915, null]
    probe_first: [216.335, null]
  votes: {moving: 1000}
  support: 4
- if:
    onset_cos: [0.6445000000000001, null]
    probe_kept: [0.5265, null]
    trend: [null, 0.1105]
    axis_cos: [0.164, null]
    operation: [1.5, null]
  votes: {moving: 1000}
  support: 27
- if:
    onset_cos: [0.6445000000000001, null]
    probe_kept: [0.5265, null]
    trend: [0.1105, null]
  votes: {moving: 1000}
  support: 63
- if:
    peak_cos: [null, 0.672]
    axis_cos: [null, -0.837]
    probe_mid: [null, 0.9895]
    stop_force: [null, 152.07999999999998]
  votes: {moving: 1000}
  support: 77
- if:
    peak_cos: [null, 0.672]
    axis_cos: [null, -0.837]
    probe_mid: [null, 0.9895]
    stop_force: [152.07999999999998, null]
    force: [null, 9.475]
  votes: {moving: 667, still: 333}
  support: 9
- if:
    peak_cos: [null, 0.672]
    axis_cos: [null, -0.837]
    probe_mid: [null, 0.9895]
    stop_force: [152.07999999999998, null]
    force: [9.475, null]
  votes: {moving: 1000}
  support: 15
- if:
    peak_cos: [null, -0.975]
    axis_cos: [null, -0.837]
    probe_mid: [0.9895, null]
  votes: {still: 1000}
  support: 9
- if:
    peak_cos: [-0.975, 0.672]
    axis_cos: [null, -0.8614999999999999]
    probe_mid: [0.9895, null]
    operation: [null, 0.5]
  votes: {still: 1000}
  support: 2
- if:
    peak_cos: [-0.975, 0.672]
    axis_cos: [null, -0.8614999999999999]
    probe_mid: [0.9895, null]
    operation: [0.5, null]
  votes: {moving: 941, still: 59}
  support: 17
- if:
    peak_cos: [-0.975, 0.672]
    axis_cos: [-0.8614999999999999, -0.837]
    probe_mid: [0.9895, null]
  votes: {still: 1000}
  support: 2
- if:
    peak_cos: [null, 0.672]
    axis_cos: [-0.837, null]
    onset_cos: [null, 0.5315000000000001]
  votes: {moving: 988, still: 12}
  support: 591
- if:
    peak_cos: [null, 0.672]
    axis_cos: [-0.837, null]
    onset_cos: [0.5315000000000001, null]
    probe_hold: [null, 0.0245]
  votes: {moving: 1000}
  support: 20
- if:
    peak_cos: [null, 0.672]
    axis_cos: [-0.837, null]
    onset_cos: [0.5315000000000001, null]
    probe_hold: [0.0245, 0.050499999999999996]
    lateral_share: [null, 0.728]
  votes: {still: 1000}
  support: 2
- if:
    peak_cos: [null, 0.672]
    axis_cos: [-0.837, null]
    onset_cos: [0.5315000000000001, null]
    probe_hold: [0.050499999999999996, null]
    lateral_share: [null, 0.728]
    force: [null, 15.445]
  votes: {still: 1000}
  support: 1
- if:
    peak_cos: [null, 0.672]
    axis_cos: [-0.837, null]
    onset_cos: [0.5315000000000001, null]
    probe_hold: [0.050499999999999996, null]
    lateral_share: [null, 0.728]
    force: [15.445, null]
  votes: {moving: 1000}
  support: 21
- if:
    peak_cos: [null, 0.672]
    axis_cos: [-0.837, -0.0175]
    onset_cos: [0.5315000000000001, null]
    probe_hold: [0.0245, null]
    lateral_share: [0.728, null]
  votes: {moving: 800, still: 200}
  support: 5
- if:
    peak_cos: [null, 0.672]
    axis_cos: [-0.0175, null]
    onset_cos: [0.5315000000000001, null]
    probe_hold: [0.0245, null]
    lateral_share: [0.728, null]
  votes: {still: 1000}
  support: 11
- if:
    peak_cos: [0.672, null]
    probe_kept: [null, 0.5135000000000001]
    axis_cos: [null, 0.9795]
    probe_first: [null, 9.625]
    onset_cos: [null, 0.998]
    stop_force: [null, 24.85]
  votes: {still: 1000}
  support: 3
- if:
    peak_cos: [0.672, null]
    probe_kept: [null, 0.5135000000000001]
    axis_cos: [null, 0.9795]
    probe_first: [null, 1.31]
    onset_cos: [null, 0.998]
    stop_force: [24.85, null]
  votes: {moving: 667, still: 333}
  support: 3
- if:
    peak_cos: [0.672, null]
    probe_kept: [null, 0.5135000000000001]
    axis_cos: [null, 0.9795]
    probe_first: [1.31, 9.625]
    onset_cos: [null, 0.998]
    stop_force: [24.85, null]
  votes: {moving: 1000}
  support: 54
- if:
    peak_cos: [0.672, null]
    probe_kept: [null, 0.5135000000000001]
    axis_cos: [null, 0.9795]
    probe_first: [null, 9.625]
    onset_cos: [0.998, null]
    trend: [null, -0.154]
  votes: {still: 1000}
  support: 4
- if:
    peak_cos: [0.672, null]
    probe_kept: [null, 0.5135000000000001]
    axis_cos: [null, 0.9795]
    probe_first: [null, 9.625]
    onset_cos: [0.998, null]
    trend: [-0.154, null]
  votes: {moving: 1000}
  support: 2
- if:
    peak_cos: [0.672, null]
    probe_kept: [null, 0.5135000000000001]
    axis_cos: [null, 0.9795]
    probe_first: [9.625, null]
    probe_peak: [null, 1.1275]
    probe_follow: [null, 0.185]
    turn_cos: [null, -0.492]
  votes: {moving: 1000}
  support: 1
- if:
    peak_cos: [0.672, null]
    probe_kept: [null, 0.5135000000000001]
    axis_cos: [null, 0.9795]
    probe_first: [9.625, null]
    probe_peak: [null, 1.1275]
    probe_follow: [null, 0.185]
    turn_cos: [-0.492, 0.616]
  votes: {still: 1000}
  support: 7
- if:
    peak_cos: [0.672, null]
    probe_kept: [null, 0.5135000000000001]
    axis_cos: [null, 0.9795]
    probe_first: [9.625, null]
    probe_peak: [null, 1.1275]
    probe_follow: [null, 0.185]
    turn_cos: [0.616, 0.9935]
  votes: {moving: 1000}
  support: 14
- if:
    peak_cos: [0.672, null]
    probe_kept: [null, 0.5135000000000001]
    axis_cos: [null, 0.9795]
    probe_first: [9.625, null]
    probe_peak: [null, 1.1275]
    probe_follow: [null, 0.185]
    turn_cos: [0.9935, null]
  votes: {moving: 333, still: 667}
  support: 3
- if:
    peak_cos: [0.672, null]
    probe_kept: [null, 0.5135000000000001]
    axis_cos: [null, 0.9795]
    probe_first: [9.625, null]
    probe_peak: [null, 1.1275]
    probe_follow: [0.185, null]
    probe_mid: [null, 0.865]
    onset_cos: [null, -0.7655000000000001]
  votes: {moving: 1000}
  support: 3
- if:
    peak_cos: [0.672, null]
    probe_kept: [null, 0.5135000000000001]
    axis_cos: [null, 0.9795]
    probe_first: [9.625, null]
    probe_peak: [null, 1.1275]
    probe_follow: [0.185, null]
    probe_mid: [null, 0.006]
    onset_cos: [-0.7655000000000001, null]
  votes: {moving: 500, still: 500}
  support: 2
- if:
    peak_cos: [0.672, null]
    probe_kept: [null, 0.5135000000000001]
    axis_cos: [null, 0.9795]
    probe_first: [9.625, null]
    probe_peak: [null, 1.1275]
    probe_follow: [0.185, null]
    probe_mid: [0.006, 0.865]
    onset_cos: [-0.7655000000000001, null]
  votes: {still: 1000}
  support: 148
- if:
    peak_cos: [0.672, null]
    probe_kept: [null, 0.5135000000000001]
    axis_cos: [null, 0.9795]
    probe_first: [9.625, null]
    probe_peak: [null, 1.1275]
    probe_follow: [0.185, null]
    probe_mid: [0.865, null]
    change: [null, 0.056]
  votes: {still: 1000}
  support: 6
- if:
    peak_cos: [0.672, null]
    probe_kept: [null, 0.5135000000000001]
    axis_cos: [null, 0.9795]
    probe_first: [9.625, null]
    probe_peak: [null, 1.1275]
    probe_follow: [0.185, null]
    probe_mid: [0.865, null]
    change: [0.056, null]
  votes: {moving: 1000}
  support: 3
- if:
    peak_cos: [0.672, null]
    probe_kept: [null, 0.5135000000000001]
    axis_cos: [null, 0.9335]
    probe_first: [9.625, 65.95]
    probe_peak: [1.1275, null]
    probe_follow: [null, 0.89]
    force: [null, 16.25]
  votes: {still: 1000}
  support: 1
- if:
    peak_cos: [0.672, null]
    probe_kept: [null, 0.5135000000000001]
    axis_cos: [null, 0.9335]
    probe_first: [9.625, 65.95]
    probe_peak: [1.1275, null]
    probe_follow: [null, 0.89]
    force: [16.25, 68.68]
  votes: {moving: 1000}
  support: 8
- if:
    peak_cos: [0.672, null]
    probe_kept: [null, 0.5135000000000001]
    axis_cos: [null, 0.9335]
    probe_first: [9.625, 65.95]
    probe_peak: [1.1275, null]
    probe_follow: [null, 0.89]
    force: [68.68, null]
  votes: {still: 1000}
  support: 3
- if:
    peak_cos: [0.672, null]
    probe_kept: [null, 0.5135000000000001]
    axis_cos: [null, 0.9335]
    probe_first: [65.95, null]
    probe_peak: [1.1275, null]
    probe_follow: [null, 0.89]
  votes: {moving: 1000}
  support: 23
- if:
    peak_cos: [0.672, null]
    probe_kept: [null, 0.5135000000000001]
    axis_cos: [0.9335, 0.9795]
    probe_first: [9.625, null]
    probe_peak: [1.1275, null]
    probe_follow: [null, 0.89]
    operation: [null, 0.5]
  votes: {still: 1000}
  support: 10
- if:
    peak_cos: [0.672, null]
    probe_kept: [null, 0.5135000000000001]
    axis_cos: [0.9335, 0.96]
    probe_first: [9.625, null]
    probe_peak: [1.1275, null]
    probe_follow: [null, 0.89]
    operation: [0.5, null]
  votes: {still: 1000}
  support: 2
- if:
    peak_cos: [0.672, null]
    probe_kept: [null, 0.5135000000000001]
    axis_cos: [0.96, 0.9795]
    probe_first: [9.625, null]
    probe_peak: [1.1275, null]
    probe_follow: [null, 0.89]
    operation: [0.5, null]
  votes: {moving: 1000}
  support: 9
- if:
    peak_cos: [0.672, null]
    probe_kept: [null, 0.5135000000000001]
    axis_cos: [null, 0.9795]
    probe_first: [9.625, null]
    probe_peak: [1.1275, null]
    probe_follow: [0.89, null]
    stop_force: [null, 327.74]
  votes: {still: 1000}
  support: 19
- if:
    peak_cos: [0.672, null]
    probe_kept: [null, 0.5135000000000001]
    axis_cos: [null, 0.9795]
    probe_first: [9.625, null]
    probe_peak: [1.1275, null]
    probe_follow: [0.89, null]
    stop_force: [327.74, null]
  votes: {moving: 1000}
  support: 1
- if:
    peak_cos: [0.672, 0.929]
    probe_kept: [null, 0.1285]
    axis_cos: [0.9795, null]
    force: [null, 715.415]
    probe_peak: [null, 1.3065]
  votes: {moving: 1000}
  support: 2
- if:
    peak_cos: [0.929, null]
    probe_kept: [null, 0.1285]
    axis_cos: [0.9795, null]
    force: [null, 715.415]
    probe_peak: [null, 1.3065]
    probe_mid: [null, 0.0275]
    probe_follow: [null, 0.2555]
    rise: [null, 14.305]
  votes: {moving: 1000}
  support: 2
- if:
    peak_cos: [0.929, null]
    probe_kept: [null, 0.1285]
    axis_cos: [0.9795, null]
    force: [null, 715.415]
    probe_peak: [null, 1.3065]
    probe_mid: [null, 0.0275]
    probe_follow: [null, 0.23149999999999998]
    rise: [14.305, 138.72]
  votes: {still: 1000}
  support: 66
- if:
    peak_cos: [0.929, null]
    probe_kept: [null, 0.1285]
    axis_cos: [0.9795, null]
    force: [null, 715.415]
    probe_peak: [null, 1.3065]
    probe_mid: [null, 0.0275]
    probe_follow: [null, 0.23149999999999998]
    rise: [138.72, null]
  votes: {moving: 182, still: 818}
  support: 11
- if:
    peak_cos: [0.929, null]
    probe_kept: [null, 0.1285]
    axis_cos: [0.9795, null]
    force: [null, 715.415]
    probe_peak: [null, 1.3065]
    probe_mid: [null, 0.0275]
    probe_follow: [0.23149999999999998, 0.2555]
    rise: [14.305, null]
  votes: {moving: 800, still: 200}
  support: 5
- if:
    peak_cos: [0.929, null]
    probe_kept: [null, 0.1285]
    axis_cos: [0.9795, null]
    force: [null, 715.415]
    probe_peak: [null, 1.3065]
    probe_mid: [null, 0.0275]
    probe_follow: [0.2555, null]
  votes: {still: 1000}
  support: 141
- if:
    peak_cos: [0.929, null]
    probe_kept: [null, 0.1285]
    axis_cos: [0.9795, null]
    force: [null, 715.415]
    probe_peak: [null, 1.3065]
    probe_mid: [0.0275, null]
  votes: {still: 1000}
  support: 248
- if:
    peak_cos: [0.672, null]
    probe_kept: [null, 0.1285]
    axis_cos: [0.9795, null]
    force: [null, 715.415]
    probe_peak: [1.3065, null]
    turn_cos: [null, 0.973]
  votes: {moving: 1000}
  support: 4
- if:
    peak_cos: [0.672, null]
    probe_kept: [null, 0.1285]
    axis_cos: [0.9795, null]
    force: [null, 715.415]
    probe_peak: [1.3065, null]
    turn_cos: [0.973, null]
  votes: {still: 1000}
  support: 2
- if:
    peak_cos: [0.672, null]
    probe_kept: [null, 0.1285]
    axis_cos: [0.9795, null]
    force: [715.415, null]
  votes: {moving: 750, still: 250}
  support: 4
- if:
    peak_cos: [0.672, null]
    probe_kept: [0.1285, 0.5135000000000001]
    axis_cos: [0.9795, null]
    lateral_share: [null, 0.0435]
  votes: {still: 1000}
  support: 4
- if:
    peak_cos: [0.672, null]
    probe_kept: [0.1285, 0.5135000000000001]
    axis_cos: [0.9795, null]
    lateral_share: [0.0435, null]
    force: [null, 325.04999999999995]
  votes: {moving: 250, still: 750}
  support: 4
- if:
    peak_cos: [0.672, null]
    probe_kept: [0.1285, 0.5135000000000001]
    axis_cos: [0.9795, null]
    lateral_share: [0.0435, null]
    force: [325.04999999999995, null]
  votes: {moving: 1000}
  support: 16
- if:
    peak_cos: [0.672, null]
    probe_kept: [0.5135000000000001, null]
    probe_mid: [null, 0.9975]
    change: [null, 0.305]
    lateral_share: [null, 0.8685]
    onset_cos: [null, 0.997]
  votes: {moving: 1000}
  support: 77
- if:
    peak_cos: [0.672, null]
    probe_kept: [0.5135000000000001, null]
    probe_mid: [null, 0.9975]
    change: [null, 0.305]
    lateral_share: [null, 0.8685]
    onset_cos: [0.997, null]
  votes: {still: 1000}
  support: 1
- if:
    peak_cos: [0.672, null]
    probe_kept: [0.5135000000000001, null]
    probe_mid: [null, 0.9975]
    change: [null, 0.305]
    lateral_share: [0.8685, null]
  votes: {still: 1000}
  support: 1
- if:
    peak_cos: [0.672, null]
    probe_kept: [0.5135000000000001, null]
    probe_mid: [null, 0.9975]
    change: [0.305, null]
  votes: {moving: 500, still: 500}
  support: 4
- if:
    peak_cos: [0.672, 0.8345]
    probe_kept: [0.5135000000000001, null]
    probe_mid: [0.9975, null]
    probe_hold: [null, 1.0125]
    turn_cos: [null, 0.979]
  votes: {moving: 1000}
  support: 5
- if:
    peak_cos: [0.672, 0.8345]
    probe_kept: [0.5135000000000001, null]
    probe_mid: [0.9975, null]
    probe_hold: [null, 1.0125]
    turn_cos: [0.979, null]
    stop_force: [null, 83.525]
  votes: {moving: 1000}
  support: 2
- if:
    peak_cos: [0.672, 0.8345]
    probe_kept: [0.5135000000000001, null]
    probe_mid: [0.9975, null]
    probe_hold: [null, 1.0125]
    turn_cos: [0.979, null]
    stop_force: [83.525, null]
    axis_cos: [null, 0.818]
  votes: {still: 1000}
  support: 21
- if:
    peak_cos: [0.672, 0.8345]
    probe_kept: [0.5135000000000001, null]
    probe_mid: [0.9975, null]
    probe_hold: [null, 1.0125]
    turn_cos: [0.979, null]
    stop_force: [83.525, null]
    axis_cos: [0.818, null]
  votes: {moving: 1000}
  support: 1
- if:
    peak_cos: [0.8345, null]
    probe_kept: [0.5135000000000001, null]
    probe_mid: [0.9975, null]
    probe_hold: [null, 1.0125]
  votes: {moving: 1000}
  support: 10
- if:
    peak_cos: [0.672, null]
    probe_kept: [0.5135000000000001, null]
    probe_mid: [0.9975, null]
    probe_hold: [1.0125, null]
    force: [null, 20.59]
  votes: {still: 1000}
  support: 2
- if:
    peak_cos: [0.672, null]
    probe_kept: [0.5135000000000001, null]
    probe_mid: [0.9975, null]
    probe_hold: [1.0125, null]
    force: [20.59, null]
  votes: {moving: 1000}
  support: 27
- if:
    probe_hold: [null, 0.46950000000000003]
    force: [null, 67.625]
    lateral_share: [null, 0.5075000000000001]
    push_kept: [null, 0.357]
    turn_cos: [null, -0.40549999999999997]
    operation: [null, 1.5]
    rise: [null, 1.045]
  votes: {still: 1000}
  support: 9
- if:
    probe_hold: [null, 0.46950000000000003]
    force: [null, 67.625]
    lateral_share: [null, 0.5075000000000001]
    push_kept: [null, 0.357]
    turn_cos: [null, -0.40549999999999997]
    operation: [null, 1.5]
    rise: [1.045, null]
  votes: {moving: 667, still: 333}
  support: 6
- if:
    probe_hold: [null, 0.46950000000000003]
    force: [null, 67.625]
    lateral_share: [null, 0.5075000000000001]
    push_kept: [null, 0.357]
    turn_cos: [null, -0.40549999999999997]
    operation: [1.5, null]
  votes: {moving: 957, still: 43}
  support: 47
- if:
    probe_hold: [null, 0.46950000000000003]
    force: [null, 67.625]
    lateral_share: [null, 0.5075000000000001]
    push_kept: [null, 0.357]
    turn_cos: [-0.40549999999999997, null]
  votes: {moving: 1000}
  support: 47
- if:
    probe_hold: [null, 0.46950000000000003]
    force: [null, 67.625]
    lateral_share: [null, 0.5075000000000001]
    push_kept: [0.357, 0.502]
    change: [null, 0.6875]
  votes: {moving: 1000}
  support: 2
- if:
    probe_hold: [null, 0.46950000000000003]
    force: [null, 67.625]
    lateral_share: [null, 0.5075000000000001]
    push_kept: [0.502, 0.6114999999999999]
    change: [null, 0.6875]
  votes: {still: 1000}
  support: 5
- if:
    probe_hold: [null, 0.46950000000000003]
    force: [null, 67.625]
    lateral_share: [null, 0.5075000000000001]
    push_kept: [0.6114999999999999, 0.8474999999999999]
    change: [null, 0.6875]
  votes: {moving: 1000}
  support: 13
- if:
    probe_hold: [null, 0.46950000000000003]
    force: [null, 67.625]
    lateral_share: [null, 0.5075000000000001]
    push_kept: [0.8474999999999999, null]
    change: [null, 0.6875]
    peak_cos: [null, 0.6225]
  votes: {moving: 1000}
  support: 9
- if:
    probe_hold: [null, 0.46950000000000003]
    force: [null, 67.625]
    lateral_share: [null, 0.5075000000000001]
    push_kept: [0.8474999999999999, null]
    change: [null, 0.6875]
    peak_cos: [0.6225, null]
    probe_first: [null, 70.07]
  votes: {still: 1000}
  support: 20
- if:
    probe_hold: [null, 0.46950000000000003]
    force: [null, 67.625]
    lateral_share: [null, 0.5075000000000001]
    push_kept: [0.8474999999999999, null]
    change: [null, 0.6875]
    peak_cos: [0.6225, null]
    probe_first: [70.07, null]
  votes: {moving: 333, still: 667}
  support: 3
- if:
    probe_hold: [null, 0.46950000000000003]
    force: [null, 67.625]
    lateral_share: [null, 0.5075000000000001]
    push_kept: [0.357, null]
    change: [0.6875, null]
  votes: {still: 1000}
  support: 8
- if:
    probe_hold: [null, 0.46950000000000003]
    force: [null, 67.625]
    lateral_share: [0.5075000000000001, null]
    operation: [null, 0.5]
    peak_cos: [null, 0.13]
  votes: {moving: 1000}
  support: 44
- if:
    probe_hold: [null, 0.46950000000000003]
    force: [null, 67.625]
    lateral_share: [0.5075000000000001, null]
    operation: [null, 0.5]
    peak_cos: [0.13, 0.151]
    turn_cos: [null, 0.997]
  votes: {still: 1000}
  support: 1
- if:
    probe_hold: [null, 0.46950000000000003]
    force: [null, 67.625]
    lateral_share: [0.5075000000000001, null]
    operation: [null, 0.5]
    peak_cos: [0.151, null]
    turn_cos: [null, 0.997]
  votes: {moving: 1000}
  support: 8
- if:
    probe_hold: [null, 0.46950000000000003]
    force: [null, 67.625]
    lateral_share: [0.5075000000000001, null]
    operation: [null, 0.5]
    peak_cos: [0.13, null]
    turn_cos: [0.997, null]
  votes: {still: 1000}
  support: 3
- if:
    probe_hold: [null, 0.46950000000000003]
    force: [null, 67.625]
    lateral_share: [0.5075000000000001, null]
    operation: [0.5, null]
  votes: {moving: 1000}
  support: 98
- if:
    probe_hold: [null, 0.46950000000000003]
    force: [67.625, null]
    probe_follow: [null, 0.277]
    onset_cos: [null, 0.9824999999999999]
    peak_cos: [null, 0.9964999999999999]
  votes: {moving: 1000}
  support: 151
- if:
    probe_hold: [null, 0.46950000000000003]
    force: [67.625, null]
    probe_follow: [null, 0.277]
    onset_cos: [null, 0.9824999999999999]
    peak_cos: [0.9964999999999999, null]
  votes: {moving: 167, still: 833}
  support: 6
- if:
    probe_hold: [null, 0.46950000000000003]
    force: [67.625, null]
    probe_follow: [null, 0.277]
    onset_cos: [0.9824999999999999, null]
    peak_cos: [null, 0.9984999999999999]
    push_kept: [null, 0.8580000000000001]
    probe_kept: [null, 0.047]
    stop_force: [null, 563.755]
  votes: {moving: 24, still: 976}
  support: 42
- if:
    probe_hold: [null, 0.46950000000000003]
    force: [67.625, null]
    probe_follow: [null, 0.277]
    onset_cos: [0.9824999999999999, null]
    peak_cos: [null, 0.9984999999999999]
    push_kept: [null, 0.8580000000000001]
    probe_kept: [null, 0.047]
    stop_force: [563.755, null]
  votes: {moving: 1000}
  support: 1
- if:
    probe_hold: [null, 0.46950000000000003]
    force: [67.625, null]
    probe_follow: [null, 0.277]
    onset_cos: [0.9824999999999999, null]
    peak_cos: [null, 0.9984999999999999]
    push_kept: [null, 0.8580000000000001]
    probe_kept: [0.047, null]
  votes: {moving: 667, still: 333}
  support: 3
- if:
    probe_hold: [null, 0.46950000000000003]
    force: [67.625, null]
    probe_follow: [null, 0.277]
    onset_cos: [0.9824999999999999, null]
    peak_cos: [null, 0.9984999999999999]
    push_kept: [0.8580000000000001, null]
    stop_force: [null, 200.255]
  votes: {still: 1000}
  support: 3
- if:
    probe_hold: [null, 0.46950000000000003]
    force: [67.625, null]
    probe_follow: [null, 0.277]
    onset_cos: [0.9824999999999999, null]
    peak_cos: [null, 0.9984999999999999]
    push_kept: [0.8580000000000001, null]
    stop_force: [200.255, null]
  votes: {moving: 1000}
  support: 4
- if:
    probe_hold: [null, 0.46950000000000003]
    force: [67.625, null]
    probe_follow: [null, 0.277]
    onset_cos: [0.9824999999999999, null]
    peak_cos: [0.9984999999999999, null]
  votes: {still: 1000}
  support: 58
- if:
    probe_hold: [null, 0.46950000000000003]
    force: [67.625, null]
    probe_follow: [0.277, null]
    probe_peak: [null, 1.3205]
    peak_cos: [null, 0.607]
    probe_kept: [null, 0.1745]
    change: [null, 0.037500000000000006]
  votes: {moving: 750, still: 250}
  support: 4
- if:
    probe_hold: [null, 0.46950000000000003]
    force: [67.625, null]
    probe_follow: [0.277, null]
    probe_peak: [null, 1.3205]
    peak_cos: [null, 0.607]
    probe_kept: [null, 0.1745]
    change: [0.037500000000000006, null]
  votes: {moving: 1000}
  support: 25
- if:
    probe_hold: [null, 0.46950000000000003]
    force: [67.625, null]
    probe_follow: [0.277, null]
    probe_peak: [null, 1.3205]
    peak_cos: [null, 0.607]
    probe_kept: [0.1745, null]
    operation: [null, 1.5]
  votes: {still: 1000}
  support: 4
- if:
    probe_hold: [null, 0.46950000000000003]
    force: [67.625, null]
    probe_follow: [0.277, null]
    probe_peak: [null, 1.3205]
    peak_cos: [null, 0.607]
    probe_kept: [0.1745, null]
    operation: [1.5, null]
  votes: {moving: 1000}
  support: 3
- if:
    probe_hold: [null, 0.46950000000000003]
    force: [67.625, null]
    probe_follow: [0.277, 0.7695000000000001]
    probe_peak: [null, 1.3205]
    peak_cos: [0.607, null]
    trend: [null, 0.1525]
    turn_cos: [null, 0.9085]
  votes: {moving: 1000}
  support: 4
- if:
    probe_hold: [null, 0.46950000000000003]
    force: [67.625, null]
    probe_follow: [0.277, 0.3845]
    probe_peak: [null, 0.9544999999999999]
    peak_cos: [0.607, null]
    trend: [null, 0.1525]
    turn_cos: [0.9085, null]
    operation: [null, 1.0]
  votes: {moving: 1000}
  support: 2
- if:
    probe_hold: [null, 0.46950000000000003]
    force: [67.625, null]
    probe_follow: [0.277, 0.3845]
    probe_peak: [null, 0.9544999999999999]
    peak_cos: [0.607, null]
    trend: [null, 0.1525]
    turn_cos: [0.9085, null]
    operation: [1.0, null]
  votes: {still: 1000}
  support: 6
- if:
    probe_hold: [null, 0.46950000000000003]
    force: [67.625, null]
    probe_follow: [0.277, 0.3845]
    probe_peak: [0.9544999999999999, 1.3205]
    peak_cos: [0.607, null]
    trend: [null, 0.1525]
    turn_cos: [0.9085, null]
  votes: {still: 1000}
  support: 58
- if:
    probe_hold: [null, 0.46950000000000003]
    force: [67.625, null]
    probe_follow: [0.3845, 0.7695000000000001]
    probe_peak: [null, 1.3205]
    peak_cos: [0.607, null]
    trend: [null, 0.1525]
    turn_cos: [0.9085, null]
  votes: {still: 1000}
  support: 377
- if:
    probe_hold: [null, 0.46950000000000003]
    force: [67.625, 222.515]
    probe_follow: [0.7695000000000001, null]
    probe_peak: [null, 1.3205]
    peak_cos: [0.607, null]
    trend: [null, 0.1525]
    push_kept: [null, 1.2055]
  votes: {still: 1000}
  support: 39
- if:
    probe_hold: [null, 0.46950000000000003]
    force: [67.625, 222.515]
    probe_follow: [0.7695000000000001, null]
    probe_peak: [null, 1.3205]
    peak_cos: [0.607, null]
    trend: [null, 0.1525]
    push_kept: [1.2055, 1.3079999999999998]
  votes: {moving: 1000}
  support: 2
- if:
    probe_hold: [null, 0.46950000000000003]
    force: [67.625, 222.515]
    probe_follow: [0.7695000000000001, null]
    probe_peak: [null, 1.3205]
    peak_cos: [0.607, null]
    trend: [null, 0.1525]
    push_kept: [1.3079999999999998, null]
  votes: {still: 1000}
  support: 4
- if:
    probe_hold: [null, 0.46950000000000003]
    force: [222.515, null]
    probe_follow: [0.7695000000000001, null]
    probe_peak: [null, 0.9895]
    peak_cos: [0.607, null]
    trend: [null, 0.1525]
    push_kept: [null, 1.193]
  votes: {moving: 1000}
  support: 1
- if:
    probe_hold: [null, 0.46950000000000003]
    force: [222.515, null]
    probe_follow: [0.7695000000000001, null]
    probe_peak: [0.9895, 1.0394999999999999]
    peak_cos: [0.607, null]
    trend: [null, 0.1525]
    push_kept: [null, 1.193]
  votes: {still: 1000}
  support: 10
- if:
    probe_hold: [null, 0.46950000000000003]
    force: [222.515, null]
    probe_follow: [0.7695000000000001, null]
    probe_peak: [null, 1.0394999999999999]
    peak_cos: [0.607, null]
    trend: [null, 0.1525]
    push_kept: [1.193, null]
  votes: {moving: 1000}
  support: 2
- if:
    probe_hold: [null, 0.46950000000000003]
    force: [222.515, null]
    probe_follow: [0.7695000000000001, null]
    probe_peak: [1.0394999999999999, 1.3205]
    peak_cos: [0.607, null]
    trend: [null, 0.1525]
  votes: {moving: 1000}
  support: 6
- if:
    probe_hold: [null, 0.46950000000000003]
    force: [67.625, null]
    probe_follow: [0.277, null]
    probe_peak: [null, 1.3205]
    peak_cos: [0.607, null]
    trend: [0.1525, null]
  votes: {moving: 385, still: 615}
  support: 26
- if:
    probe_hold: [null, 0.46950000000000003]
    force: [67.625, 81.055]
    probe_follow: [0.277, null]
    probe_peak: [1.3205, null]
    operation: [null, 1.5]
  votes: {still: 1000}
  support: 1
- if:
    probe_hold: [null, 0.46950000000000003]
    force: [67.625, 81.055]
    probe_follow: [0.277, null]
    probe_peak: [1.3205, null]
    operation: [1.5, null]
  votes: {moving: 1000}
  support: 5
- if:
    probe_hold: [null, 0.46950000000000003]
    force: [81.055, null]
    probe_follow: [0.277, null]
    probe_peak: [1.3205, null]
  votes: {moving: 1000}
  support: 55
- if:
    probe_hold: [0.46950000000000003, null]
    probe_follow: [null, 0.9455]
  votes: {still: 1000}
  support: 8
- if:
    probe_hold: [0.46950000000000003, null]
    probe_follow: [0.9455, null]
    axis_cos: [null, -0.9924999999999999]
  votes: {still: 1000}
  support: 9
- if:
    probe_hold: [0.46950000000000003, null]
    probe_follow: [0.9455, null]
    axis_cos: [-0.9924999999999999, null]
    probe_first: [null, 104.985]
    onset_cos: [null, -0.772]
    probe_peak: [null, 3.5795000000000003]
  votes: {moving: 1000}
  support: 19
- if:
    probe_hold: [0.46950000000000003, null]
    probe_follow: [0.9455, null]
    axis_cos: [-0.9924999999999999, null]
    probe_first: [null, 104.985]
    onset_cos: [null, -0.772]
    probe_peak: [3.5795000000000003, null]
  votes: {still: 1000}
  support: 3
- if:
    probe_hold: [0.46950000000000003, null]
    probe_follow: [0.9455, null]
    axis_cos: [-0.9924999999999999, null]
    probe_first: [null, 104.985]
    onset_cos: [-0.772, null]
  votes: {moving: 1000}
  support: 303
- if:
    probe_hold: [0.46950000000000003, null]
    probe_follow: [0.9455, null]
    axis_cos: [-0.9924999999999999, null]
    probe_first: [104.985, null]
    operation: [null, 0.5]
  votes: {moving: 1000}
  support: 73
- if:
    probe_hold: [0.46950000000000003, 0.881]
    probe_follow: [0.9455, null]
    axis_cos: [-0.9924999999999999, null]
    probe_first: [104.985, null]
    operation: [0.5, null]
    trend: [null, 0.16749999999999998]
    probe_peak: [null, 1.0565]
    push_kept: [null, 1.0375]
    peak_cos: [null, 0.8714999999999999]
  votes: {moving: 111, still: 889}
  support: 9
- if:
    probe_hold: [0.46950000000000003, 0.881]
    probe_follow: [0.9455, null]
    axis_cos: [-0.9924999999999999, null]
    probe_first: [104.985, null]
    operation: [0.5, null]
    trend: [null, 0.16749999999999998]
    probe_peak: [null, 1.0565]
    push_kept: [null, 1.0375]
    peak_cos: [0.8714999999999999, null]
  votes: {moving: 1000}
  support: 3
- if:
    probe_hold: [0.881, null]
    probe_follow: [0.9455, null]
    axis_cos: [-0.9924999999999999, null]
    probe_first: [104.985, null]
    operation: [0.5, null]
    trend: [null, 0.16749999999999998]
    probe_peak: [null, 1.0565]
    push_kept: [null, 1.0375]
  votes: {moving: 889, still: 111}
  support: 9
- if:
    probe_hold: [0.46950000000000003, null]
    probe_follow: [0.9455, null]
    axis_cos: [-0.9924999999999999, null]
    probe_first: [104.985, null]
    operation: [0.5, null]
    trend: [null, 0.16749999999999998]
    probe_peak: [null, 1.0565]
    push_kept: [1.0375, null]
  votes: {still: 1000}
  support: 15
- if:
    probe_hold: [0.46950000000000003, null]
    probe_follow: [0.9455, null]
    axis_cos: [-0.9924999999999999, null]
    probe_first: [104.985, null]
    operation: [0.5, null]
    trend: [null, 0.16749999999999998]
    probe_peak: [1.0565, null]
    rise: [null, 77.84]
    probe_kept: [null, 0.7455]
  votes: {moving: 1000}
  support: 4
- if:
    probe_hold: [0.46950000000000003, null]
    probe_follow: [0.9455, null]
    axis_cos: [-0.9924999999999999, null]
    probe_first: [104.985, null]
    operation: [0.5, null]
    trend: [null, 0.16749999999999998]
    probe_peak: [1.0565, null]
    rise: [null, 77.84]
    probe_kept: [0.7455, null]
    stop_force: [null, 262.015]
  votes: {still: 1000}
  support: 6
- if:
    probe_hold: [0.46950000000000003, null]
    probe_follow: [0.9455, null]
    axis_cos: [-0.9924999999999999, null]
    probe_first: [104.985, null]
    operation: [0.5, null]
    trend: [null, 0.16749999999999998]
    probe_peak: [1.0565, null]
    rise: [null, 77.84]
    probe_kept: [0.7455, null]
    stop_force: [262.015, null]
  votes: {moving: 750, still: 250}
  support: 4
- if:
    probe_hold: [0.46950000000000003, null]
    probe_follow: [0.9455, null]
    axis_cos: [-0.9924999999999999, null]
    probe_first: [104.985, null]
    operation: [0.5, null]
    trend: [null, 0.16749999999999998]
    probe_peak: [1.0565, null]
    rise: [77.84, null]
    force: [null, 143.44]
  votes: {moving: 750, still: 250}
  support: 4
- if:
    probe_hold: [0.46950000000000003, null]
    probe_follow: [0.9455, null]
    axis_cos: [-0.9924999999999999, null]
    probe_first: [104.985, null]
    operation: [0.5, null]
    trend: [null, 0.16749999999999998]
    probe_peak: [1.0565, null]
    rise: [77.84, null]
    force: [143.44, null]
  votes: {moving: 1000}
  support: 34
- if:
    probe_hold: [0.46950000000000003, null]
    probe_follow: [0.9455, null]
    axis_cos: [-0.9924999999999999, null]
    probe_first: [104.985, null]
    operation: [0.5, null]
    trend: [0.16749999999999998, null]
  votes: {moving: 1000}
  support: 43
- if:
    change: [null, 0.206]
    peak_cos: [null, 0.67]
    onset_cos: [null, 0.598]
    probe_kept: [null, 2.5540000000000003]
    push_kept: [null, -0.493]
  votes: {moving: 800, still: 200}
  support: 60
- if:
    change: [null, 0.206]
    peak_cos: [null, 0.67]
    onset_cos: [null, 0.598]
    probe_kept: [null, 2.5540000000000003]
    push_kept: [-0.493, null]
    trend: [null, 0.5525]
  votes: {moving: 1000}
  support: 348
- if:
    change: [null, 0.206]
    peak_cos: [null, 0.67]
    onset_cos: [null, 0.598]
    probe_kept: [null, 2.5540000000000003]
    push_kept: [-0.493, null]
    trend: [0.5525, null]
  votes: {moving: 600, still: 400}
  support: 5
- if:
    change: [null, 0.206]
    peak_cos: [null, 0.67]
    onset_cos: [null, 0.598]
    probe_kept: [2.5540000000000003, null]
    force: [null, 57.120000000000005]
  votes: {still: 1000}
  support: 6
- if:
    change: [null, 0.206]
    peak_cos: [null, 0.67]
    onset_cos: [null, 0.598]
    probe_kept: [2.5540000000000003, null]
    force: [57.120000000000005, null]
  votes: {moving: 1000}
  support: 1
- if:
    change: [null, 0.206]
    peak_cos: [null, 0.67]
    onset_cos: [0.598, null]
    push_kept: [null, 1.133]
    probe_mid: [null, 0.1945]
    trend: [null, -0.10350000000000001]
  votes: {still: 1000}
  support: 1
- if:
    change: [null, 0.206]
    peak_cos: [null, 0.67]
    onset_cos: [0.598, null]
    push_kept: [null, 1.133]
    probe_mid: [null, 0.1945]
    trend: [-0.10350000000000001, null]
  votes: {moving: 1000}
  support: 6
- if:
    change: [null, 0.206]
    peak_cos: [null, 0.67]
    onset_cos: [0.598, null]
    push_kept: [null, 0.8995]
    probe_mid: [0.1945, null]
  votes: {moving: 600, still: 400}
  support: 5
- if:
    change: [null, 0.206]
    peak_cos: [null, 0.67]
    onset_cos: [0.598, null]
    push_kept: [0.8995, 1.133]
    probe_mid: [0.1945, null]
  votes: {moving: 136, still: 864}
  support: 22
- if:
    change: [null, 0.206]
    peak_cos: [null, 0.67]
    onset_cos: [0.598, null]
    push_kept: [1.133, null]
  votes: {moving: 1000}
  support: 8
- if:
    change: [null, 0.0785]
    peak_cos: [0.67, null]
    stop_force: [null, 96.285]
    probe_kept: [null, 0.182]
    push_kept: [null, 1.0325]
    turn_cos: [null, -0.3115]
  votes: {moving: 1000}
  support: 1
- if:
    change: [null, 0.0785]
    peak_cos: [0.67, null]
    stop_force: [null, 96.285]
    probe_kept: [null, 0.182]
    push_kept: [null, 1.0325]
    turn_cos: [-0.3115, null]
  votes: {still: 1000}
  support: 29
- if:
    change: [null, 0.0785]
    peak_cos: [0.67, null]
    stop_force: [null, 96.285]
    probe_kept: [null, 0.182]
    push_kept: [1.0325, null]
  votes: {moving: 1000}
  support: 2
- if:
    change: [0.0785, 0.206]
    peak_cos: [0.67, null]
    stop_force: [null, 96.285]
    probe_kept: [null, 0.182]
    turn_cos: [null, 0.9895]
  votes: {moving: 1000}
  support: 21
- if:
    change: [0.0785, 0.206]
    peak_cos: [0.67, null]
    stop_force: [null, 96.285]
    probe_kept: [null, 0.182]
    turn_cos: [0.9895, null]
    probe_follow: [null, 0.0325]
  votes: {moving: 1000}
  support: 3
- if:
    change: [0.0785, 0.206]
    peak_cos: [0.67, null]
    stop_force: [null, 96.285]
    probe_kept: [null, 0.182]
    turn_cos: [0.9895, null]
    probe_follow: [0.0325, null]
  votes: {still: 1000}
  support: 7
- if:
    change: [null, 0.206]
    peak_cos: [0.67, null]
    stop_force: [null, 96.285]
    probe_kept: [0.182, null]
    axis_cos: [null, 0.9944999999999999]
  votes: {moving: 1000}
  support: 73
- if:
    change: [null, 0.206]
    peak_cos: [0.67, null]
    stop_force: [null, 96.285]
    probe_kept: [0.182, null]
    axis_cos: [0.9944999999999999, null]
  votes: {still: 1000}
  support: 1
- if:
    change: [null, 0.0215]
    peak_cos: [0.67, null]
    stop_force: [96.285, null]
    trend: [null, 0.097]
    probe_kept: [null, 0.1595]
  votes: {still: 1000}
  support: 192
- if:
    change: [0.0215, 0.206]
    peak_cos: [0.67, 0.982]
    stop_force: [96.285, null]
    trend: [null, 0.097]
    probe_kept: [null, 0.1595]
    probe_follow: [null, 0.382]
    force: [null, 297.95]
    lateral_share: [null, 0.43100000000000005]
  votes: {still: 1000}
  support: 10
- if:
    change: [0.0215, 0.206]
    peak_cos: [0.67, 0.982]
    stop_force: [96.285, null]
    trend: [null, 0.097]
    probe_kept: [null, 0.1595]
    probe_follow: [null, 0.382]
    force: [null, 297.95]
    lateral_share: [0.43100000000000005, null]
  votes: {moving: 1000}
  support: 1
- if:
    change: [0.0215, 0.206]
    peak_cos: [0.67, 0.982]
    stop_force: [96.285, null]
    trend: [null, 0.097]
    probe_kept: [null, 0.1595]
    probe_follow: [null, 0.382]
    force: [297.95, null]
  votes: {moving: 762, still: 238}
  support: 21
- if:
    change: [0.0215, 0.206]
    peak_cos: [0.982, null]
    stop_force: [96.285, null]
    trend: [null, 0.097]
    probe_kept: [null, 0.1595]
    probe_follow: [null, 0.382]
  votes: {moving: 49, still: 951}
  support: 122
- if:
    change: [0.0215, 0.206]
    peak_cos: [0.67, null]
    stop_force: [96.285, null]
    trend: [null, 0.097]
    probe_kept: [null, 0.05]
    probe_follow: [0.382, null]
  votes: {still: 1000}
  support: 160
- if:
    change: [0.0215, 0.151]
    peak_cos: [0.67, null]
    stop_force: [96.285, null]
    trend: [null, 0.097]
    probe_kept: [0.05, 0.1595]
    probe_follow: [0.382, null]
    force: [null, 456.45]
  votes: {still: 1000}
  support: 34
- if:
    change: [0.0215, 0.151]
    peak_cos: [0.67, null]
    stop_force: [96.285, null]
    trend: [null, 0.097]
    probe_kept: [0.05, 0.1595]
    probe_follow: [0.382, null]
    force: [456.45, null]
  votes: {moving: 1000}
  support: 1
- if:
    change: [0.151, 0.206]
    peak_cos: [0.67, null]
    stop_force: [96.285, null]
    trend: [null, 0.097]
    probe_kept: [0.05, 0.1595]
    probe_follow: [0.382, null]
  votes: {moving: 1000}
  support: 2
- if:
    change: [null, 0.206]
    peak_cos: [0.67, null]
    stop_force: [96.285, null]
    trend: [null, 0.097]
    probe_kept: [0.1595, null]
    lateral_share: [null, 0.2955]
  votes: {moving: 1000}
  support: 20
- if:
    change: [null, 0.206]
    peak_cos: [0.67, null]
    stop_force: [96.285, null]
    trend: [null, 0.097]
    probe_kept: [0.1595, null]
    lateral_share: [0.2955, null]
    probe_hold: [null, 0.5640000000000001]
  votes: {still: 1000}
  support: 50
- if:
    change: [null, 0.206]
    peak_cos: [0.67, null]
    stop_force: [96.285, null]
    trend: [null, 0.097]
    probe_kept: [0.1595, null]
    lateral_share: [0.2955, 0.40549999999999997]
    probe_hold: [0.5640000000000001, null]
    operation: [null, 1.5]
  votes: {moving: 1000}
  support: 3
- if:
    change: [null, 0.206]
    peak_cos: [0.67, null]
    stop_force: [96.285, null]
    trend: [null, 0.097]
    probe_kept: [0.1595, null]
    lateral_share: [0.40549999999999997, null]
    probe_hold: [0.5640000000000001, null]
    operation: [null, 1.5]
    probe_mid: [null, 0.9954999999999999]
    axis_cos: [null, 0.2745]
  votes: {still: 1000}
  support: 3
- if:
    change: [null, 0.206]
    peak_cos: [0.67, null]
    stop_force: [96.285, null]
    trend: [null, 0.097]
    probe_kept: [0.1595, null]
    lateral_share: [0.40549999999999997, null]
    probe_hold: [0.5640000000000001, null]
    operation: [null, 1.5]
    probe_mid: [null, 0.9954999999999999]
    axis_cos: [0.2745, null]
  votes: {moving: 1000}
  support: 5
- if:
    change: [null, 0.206]
    peak_cos: [0.67, null]
    stop_force: [96.285, null]
    trend: [null, 0.097]
    probe_kept: [0.1595, null]
    lateral_share: [0.40549999999999997, null]
    probe_hold: [0.5640000000000001, null]
    operation: [null, 1.5]
    probe_mid: [0.9954999999999999, null]
    turn_cos: [null, 0.9430000000000001]
  votes: {moving: 1000}
  support: 1
- if:
    change: [null, 0.206]
    peak_cos: [0.67, null]
    stop_force: [96.285, null]
    trend: [null, 0.097]
    probe_kept: [0.1595, null]
    lateral_share: [0.40549999999999997, null]
    probe_hold: [0.5640000000000001, null]
    operation: [null, 1.5]
    probe_mid: [0.9954999999999999, null]
    turn_cos: [0.9430000000000001, null]
  votes: {still: 1000}
  support: 15
- if:
    change: [null, 0.206]
    peak_cos: [0.67, null]
    stop_force: [96.285, null]
    trend: [null, 0.097]
    probe_kept: [0.1595, null]
    lateral_share: [0.2955, null]
    probe_hold: [0.5640000000000001, null]
    operation: [1.5, null]
  votes: {moving: 1000}
  support: 7
- if:
    change: [null, 0.206]
    peak_cos: [0.67, null]
    stop_force: [96.285, null]
    trend: [0.097, null]
    push_kept: [null, 1.0975000000000001]
    force: [null, 198.2]
  votes: {moving: 500, still: 500}
  support: 8
- if:
    change: [null, 0.206]
    peak_cos: [0.67, null]
    stop_force: [96.285, null]
    trend: [0.097, null]
    push_kept: [null, 1.0975000000000001]
    force: [198.2, null]
  votes: {moving: 1000}
  support: 16
- if:
    change: [null, 0.206]
    peak_cos: [0.67, null]
    stop_force: [96.285, null]
    trend: [0.097, null]
    push_kept: [1.0975000000000001, 1.2309999999999999]
    probe_first: [null, 311.86]
  votes: {still: 1000}
  support: 15
- if:
    change: [null, 0.206]
    peak_cos: [0.67, null]
    stop_force: [96.285, null]
    trend: [0.097, null]
    push_kept: [1.0975000000000001, 1.2309999999999999]
    probe_first: [311.86, null]
    onset_cos: [null, 0.9695]
  votes: {moving: 1000}
  support: 8
- if:
    change: [null, 0.206]
    peak_cos: [0.67, null]
    stop_force: [96.285, null]
    trend: [0.097, null]
    push_kept: [1.0975000000000001, 1.2309999999999999]
    probe_first: [311.86, null]
    onset_cos: [0.9695, null]
  votes: {still: 1000}
  support: 1
- if:
    change: [null, 0.206]
    peak_cos: [0.67, null]
    stop_force: [96.285, null]
    trend: [0.097, null]
    push_kept: [1.2309999999999999, null]
  votes: {moving: 1000}
  support: 15
- if:
    change: [0.206, null]
    axis_cos: [null, 0.9735]
    peak_cos: [null, 0.672]
    onset_cos: [null, -0.964]
  votes: {moving: 800, still: 200}
  support: 5
- if:
    change: [0.206, null]
    axis_cos: [null, 0.9735]
    peak_cos: [null, 0.672]
    onset_cos: [-0.964, null]
  votes: {moving: 997, still: 3}
  support: 337
- if:
    change: [0.206, null]
    axis_cos: [null, 0.9735]
    peak_cos: [0.672, null]
    force: [null, 97.63]
    push_kept: [null, 0.101]
  votes: {moving: 1000}
  support: 11
- if:
    change: [0.206, null]
    axis_cos: [null, 0.9735]
    peak_cos: [0.672, null]
    force: [null, 97.63]
    push_kept: [0.101, null]
    turn_cos: [null, 0.437]
  votes: {still: 1000}
  support: 16
- if:
    change: [0.206, null]
    axis_cos: [null, 0.9735]
    peak_cos: [0.672, null]
    force: [null, 97.63]
    push_kept: [0.101, null]
    turn_cos: [0.437, 0.9179999999999999]
    operation: [null, 1.5]
  votes: {moving: 1000}
  support: 3
- if:
    change: [0.206, null]
    axis_cos: [null, 0.9735]
    peak_cos: [0.672, null]
    force: [null, 97.63]
    push_kept: [0.101, 0.8959999999999999]
    turn_cos: [0.9179999999999999, null]
    operation: [null, 1.5]
  votes: {moving: 1000}
  support: 1
- if:
    change: [0.206, null]
    axis_cos: [null, 0.9735]
    peak_cos: [0.672, null]
    force: [null, 97.63]
    push_kept: [0.8959999999999999, null]
    turn_cos: [0.9179999999999999, null]
    operation: [null, 1.5]
  votes: {still: 1000}
  support: 8
- if:
    change: [0.206, null]
    axis_cos: [null, 0.9735]
    peak_cos: [0.672, null]
    force: [null, 97.63]
    push_kept: [0.101, null]
    turn_cos: [0.437, null]
    operation: [1.5, null]
  votes: {moving: 1000}
  support: 6
- if:
    change: [0.206, null]
    axis_cos: [null, 0.9735]
    peak_cos: [0.672, null]
    force: [97.63, null]
  votes: {moving: 1000}
  support: 40
- if:
    change: [0.206, null]
    axis_cos: [0.9735, null]
    lateral_share: [null, 0.1645]
  votes: {still: 1000}
  support: 18
- if:
    change: [0.206, null]
    axis_cos: [0.9735, null]
    lateral_share: [0.1645, null]
  votes: {moving: 765, still: 235}
  support: 17
- if:
    force: [null, 18.835]
    probe_follow: [null, 0.9455]
    turn_cos: [null, 0.9884999999999999]
    stop_force: [null, 28.465]
    lateral_share: [null, 0.438]
    change: [null, 0.5535]
    trend: [null, -0.395]
  votes: {moving: 1000}
  support: 3
- if:
    force: [null, 18.835]
    probe_follow: [null, 0.9455]
    turn_cos: [null, 0.9884999999999999]
    stop_force: [null, 28.465]
    lateral_share: [null, 0.438]
    change: [null, 0.5535]
    trend: [-0.395, null]
    peak_cos: [null, -0.04999999999999999]
  votes: {moving: 1000}
  support: 1
- if:
    force: [null, 18.835]
    probe_follow: [null, 0.9455]
    turn_cos: [null, 0.9884999999999999]
    stop_force: [null, 28.465]
    lateral_share: [null, 0.438]
    change: [null, 0.5535]
    trend: [-0.395, null]
    peak_cos: [-0.04999999999999999, null]
  votes: {still: 1000}
  support: 7
- if:
    force: [null, 18.835]
    probe_follow: [null, 0.9455]
    turn_cos: [null, 0.9884999999999999]
    stop_force: [null, 28.465]
    lateral_share: [null, 0.438]
    change: [0.5535, 1.4515]
  votes: {still: 1000}
  support: 13
- if:
    force: [null, 18.835]
    probe_follow: [null, 0.9455]
    turn_cos: [null, 0.9884999999999999]
    stop_force: [null, 28.465]
    lateral_share: [null, 0.438]
    change: [1.4515, null]
  votes: {moving: 1000}
  support: 3
- if:
    force: [null, 18.835]
    probe_follow: [null, 0.9455]
    turn_cos: [null, 0.9884999999999999]
    stop_force: [null, 28.465]
    lateral_share: [0.438, null]
  votes: {moving: 842, still: 158}
  support: 19
- if:
    force: [null, 18.835]
    probe_follow: [null, 0.9455]
    turn_cos: [null, 0.9884999999999999]
    stop_force: [28.465, null]
    operation: [null, 0.5]
  votes: {moving: 100, still: 900}
  support: 10
- if:
    force: [null, 18.835]
    probe_follow: [null, 0.9455]
    turn_cos: [null, 0.9884999999999999]
    stop_force: [28.465, 31.075000000000003]
    operation: [0.5, null]
  votes: {moving: 750, still: 250}
  support: 4
- if:
    force: [null, 18.835]
    probe_follow: [null, 0.9455]
    turn_cos: [null, 0.9884999999999999]
    stop_force: [31.075000000000003, 142.305]
    operation: [0.5, null]
  votes: {moving: 1000}
  support: 58
- if:
    force: [null, 18.835]
    probe_follow: [null, 0.9455]
    turn_cos: [null, 0.9884999999999999]
    stop_force: [142.305, null]
    operation: [0.5, null]
  votes: {moving: 556, still: 444}
  support: 9
- if:
    force: [18.835, 76.985]
    probe_follow: [null, 0.8685]
    turn_cos: [null, 0.9884999999999999]
    axis_cos: [null, 0.6725000000000001]
  votes: {moving: 1000}
  support: 137
- if:
    force: [18.835, 76.985]
    probe_follow: [0.8685, 0.9455]
    turn_cos: [null, 0.9884999999999999]
    axis_cos: [null, 0.6725000000000001]
  votes: {still: 1000}
  support: 1
- if:
    force: [18.835, 76.985]
    probe_follow: [null, 0.9455]
    turn_cos: [null, 0.9884999999999999]
    axis_cos: [0.6725000000000001, null]
  votes: {moving: 690, still: 310}
  support: 29
- if:
    force: [null, 76.985]
    probe_follow: [null, 0.11649999999999999]
    turn_cos: [0.9884999999999999, null]
  votes: {moving: 929, still: 71}
  support: 14
- if:
    force: [null, 76.985]
    probe_follow: [0.11649999999999999, 0.9455]
    turn_cos: [0.9884999999999999, null]
    axis_cos: [null, 0.6005]
    push_kept: [null, 0.9305]
  votes: {moving: 250, still: 750}
  support: 4
- if:
    force: [null, 76.985]
    probe_follow: [0.11649999999999999, 0.9455]
    turn_cos: [0.9884999999999999, null]
    axis_cos: [null, 0.6005]
    push_kept: [0.9305, null]
  votes: {moving: 1000}
  support: 13
- if:
    force: [null, 76.985]
    probe_follow: [0.11649999999999999, 0.9455]
    turn_cos: [0.9884999999999999, null]
    axis_cos: [0.6005, null]
  votes: {still: 1000}
  support: 36
- if:
    force: [null, 76.985]
    probe_follow: [0.9455, null]
    onset_cos: [null, -0.897]
  votes: {moving: 812, still: 188}
  support: 16
- if:
    force: [null, 76.985]
    probe_follow: [0.9455, null]
    onset_cos: [-0.897, null]
    axis_cos: [null, -0.993]
  votes: {still: 1000}
  support: 1
- if:
    force: [null, 76.985]
    probe_follow: [0.9455, null]
    onset_cos: [-0.897, null]
    axis_cos: [-0.993, null]
    probe_kept: [null, 0.1985]
  votes: {moving: 750, still: 250}
  support: 4
- if:
    force: [null, 76.985]
    probe_follow: [0.9455, null]
    onset_cos: [-0.897, null]
    axis_cos: [-0.993, null]
    probe_kept: [0.1985, null]
  votes: {moving: 1000}
  support: 278
- if:
    force: [76.985, null]
    trend: [null, 0.1605]
    peak_cos: [null, 0.6515]
    axis_cos: [null, -0.9995]
  votes: {still: 1000}
  support: 5
- if:
    force: [76.985, null]
    trend: [null, 0.1605]
    peak_cos: [null, 0.6515]
    axis_cos: [-0.9995, null]
    onset_cos: [null, -0.157]
  votes: {moving: 1000}
  support: 93
- if:
    force: [76.985, null]
    trend: [null, 0.1605]
    peak_cos: [null, 0.6515]
    axis_cos: [-0.9995, null]
    onset_cos: [-0.157, null]
    probe_peak: [null, 1.0655000000000001]
    change: [null, 0.036000000000000004]
    push_kept: [null, 0.974]
  votes: {still: 1000}
  support: 5
- if:
    force: [76.985, null]
    trend: [null, 0.1605]
    peak_cos: [null, 0.6515]
    axis_cos: [-0.9995, null]
    onset_cos: [-0.157, null]
    probe_peak: [null, 1.0655000000000001]
    change: [null, 0.036000000000000004]
    push_kept: [0.974, null]
  votes: {moving: 778, still: 222}
  support: 9
- if:
    force: [76.985, null]
    trend: [null, 0.1605]
    peak_cos: [null, 0.6515]
    axis_cos: [-0.9995, null]
    onset_cos: [-0.157, null]
    probe_peak: [null, 1.0655000000000001]
    change: [0.036000000000000004, null]
  votes: {moving: 1000}
  support: 26
- if:
    force: [76.985, null]
    trend: [null, 0.1605]
    peak_cos: [null, 0.6515]
    axis_cos: [-0.9995, null]
    onset_cos: [-0.157, null]
    probe_peak: [1.0655000000000001, null]
  votes: {moving: 1000}
  support: 64
- if:
    force: [76.985, 550.235]
    trend: [null, 0.1605]
    peak_cos: [0.6515, 0.9904999999999999]
    change: [null, 0.1355]
    probe_kept: [null, 0.018500000000000003]
    probe_follow: [null, 0.369]
    onset_cos: [null, 0.9884999999999999]
  votes: {moving: 1000}
  support: 5
- if:
    force: [76.985, 550.235]
    trend: [null, 0.1605]
    peak_cos: [0.6515, 0.9904999999999999]
    change: [null, 0.1355]
    probe_kept: [null, 0.018500000000000003]
    probe_follow: [null, 0.369]
    onset_cos: [0.9884999999999999, null]
  votes: {moving: 250, still: 750}
  support: 4
- if:
    force: [76.985, 550.235]
    trend: [null, 0.1605]
    peak_cos: [0.6515, 0.9904999999999999]
    change: [null, 0.1355]
    probe_kept: [0.018500000000000003, 0.159]
    probe_follow: [null, 0.369]
  votes: {still: 1000}
  support: 6
- if:
    force: [550.235, null]
    trend: [null, 0.1605]
    peak_cos: [0.6515, 0.9904999999999999]
    change: [null, 0.1355]
    probe_kept: [null, 0.159]
    probe_follow: [null, 0.369]
  votes: {moving: 1000}
  support: 11
- if:
    force: [76.985, null]
    trend: [null, 0.1605]
    peak_cos: [0.9904999999999999, null]
    change: [null, 0.1355]
    probe_kept: [null, 0.159]
    probe_follow: [null, 0.369]
    push_kept: [null, 0.915]
  votes: {still: 1000}
  support: 83
- if:
    force: [76.985, 358.46000000000004]
    trend: [null, -0.0285]
    peak_cos: [0.9904999999999999, null]
    change: [null, 0.1355]
    probe_kept: [null, 0.159]
    probe_follow: [null, 0.369]
    push_kept: [0.915, null]
    onset_cos: [null, 0.9755]
  votes: {moving: 1000}
  support: 2
- if:
    force: [76.985, 358.46000000000004]
    trend: [null, -0.0285]
    peak_cos: [0.9904999999999999, null]
    change: [null, 0.1355]
    probe_kept: [null, 0.159]
    probe_follow: [null, 0.369]
    push_kept: [0.915, null]
    onset_cos: [0.9755, null]
  votes: {still: 1000}
  support: 4
- if:
    force: [76.985, 358.46000000000004]
    trend: [-0.0285, 0.1605]
    peak_cos: [0.9904999999999999, null]
    change: [null, 0.1355]
    probe_kept: [null, 0.159]
    probe_follow: [null, 0.369]
    push_kept: [0.915, null]
  votes: {still: 1000}
  support: 25
- if:
    force: [358.46000000000004, null]
    trend: [null, 0.1605]
    peak_cos: [0.9904999999999999, null]
    change: [null, 0.1355]
    probe_kept: [null, 0.159]
    probe_follow: [null, 0.369]
    push_kept: [0.915, null]
  votes: {moving: 1000}
  support: 5
- if:
    force: [76.985, null]
    trend: [null, 0.1605]
    peak_cos: [0.6515, null]
    change: [null, 0.1355]
    probe_kept: [null, 0.159]
    probe_follow: [0.369, null]
    probe_peak: [null, 1.326]
  votes: {still: 1000}
  support: 410
- if:
    force: [76.985, null]
    trend: [null, 0.1605]
    peak_cos: [0.6515, null]
    change: [null, 0.1355]
    probe_kept: [null, 0.159]
    probe_follow: [0.369, null]
    probe_peak: [1.326, null]
  votes: {moving: 1000}
  support: 1
- if:
    force: [76.985, null]
    trend: [null, 0.1605]
    peak_cos: [0.6515, 0.813]
    change: [null, 0.1355]
    probe_kept: [0.159, null]
    stop_force: [null, 110.485]
  votes: {moving: 1000}
  support: 3
- if:
    force: [76.985, 166.94]
    trend: [null, 0.1605]
    peak_cos: [0.6515, 0.813]
    change: [null, 0.1355]
    probe_kept: [0.159, null]
    stop_force: [110.485, null]
  votes: {still: 1000}
  support: 42
- if:
    force: [166.94, null]
    trend: [null, 0.1605]
    peak_cos: [0.6515, 0.813]
    change: [null, 0.1355]
    probe_kept: [0.159, null]
    stop_force: [110.485, null]
    turn_cos: [null, 0.9864999999999999]
  votes: {moving: 1000}
  support: 2
- if:
    force: [166.94, null]
    trend: [null, 0.1605]
    peak_cos: [0.6515, 0.813]
    change: [null, 0.1355]
    probe_kept: [0.159, null]
    stop_force: [110.485, null]
    turn_cos: [0.9864999999999999, null]
    operation: [null, 0.5]
  votes: {moving: 1000}
  support: 1
- if:
    force: [166.94, null]
    trend: [null, 0.1605]
    peak_cos: [0.6515, 0.813]
    change: [null, 0.03]
    probe_kept: [0.159, null]
    stop_force: [110.485, null]
    turn_cos: [0.9864999999999999, null]
    operation: [0.5, null]
    probe_hold: [null, 0.8815]
  votes: {still: 1000}
  support: 8
- if:
    force: [166.94, null]
    trend: [null, 0.1605]
    peak_cos: [0.6515, 0.813]
    change: [null, 0.03]
    probe_kept: [0.159, null]
    stop_force: [110.485, null]
    turn_cos: [0.9864999999999999, null]
    operation: [0.5, null]
    probe_hold: [0.8815, null]
  votes: {moving: 1000}
  support: 3
- if:
    force: [166.94, null]
    trend: [null, 0.1605]
    peak_cos: [0.6515, 0.813]
    change: [0.03, 0.1355]
    probe_kept: [0.159, null]
    stop_force: [110.485, null]
    turn_cos: [0.9864999999999999, null]
    operation: [0.5, null]
  votes: {still: 1000}
  support: 19
- if:
    force: [76.985, null]
    trend: [null, 0.1605]
    peak_cos: [0.813, null]
    change: [null, 0.012]
    probe_kept: [0.159, null]
  votes: {still: 1000}
  support: 4
- if:
    force: [76.985, null]
    trend: [null, 0.1605]
    peak_cos: [0.813, null]
    change: [0.012, 0.1355]
    probe_kept: [0.159, null]
  votes: {moving: 1000}
  support: 27
- if:
    force: [76.985, null]
    trend: [null, 0.1605]
    peak_cos: [0.6515, null]
    change: [0.1355, null]
    lateral_share: [null, 0.1595]
  votes: {still: 1000}
  support: 31
- if:
    force: [76.985, null]
    trend: [null, 0.1605]
    peak_cos: [0.6515, 0.7545]
    change: [0.1355, null]
    lateral_share: [0.1595, null]
  votes: {moving: 500, still: 500}
  support: 10
- if:
    force: [76.985, null]
    trend: [null, 0.1605]
    peak_cos: [0.7545, null]
    change: [0.1355, null]
    lateral_share: [0.1595, null]
  votes: {moving: 905, still: 95}
  support: 63
- if:
    force: [76.985, null]
    trend: [0.1605, 0.507]
    onset_cos: [null, 0.6065]
  votes: {moving: 1000}
  support: 28
- if:
    force: [76.985, 380.705]
    trend: [0.1605, 0.507]
    onset_cos: [0.6065, null]
    rise: [null, 112.18]
    probe_mid: [null, 0.7989999999999999]
    axis_cos: [null, 0.08950000000000001]
  votes: {moving: 1000}
  support: 1
- if:
    force: [76.985, 380.705]
    trend: [0.1605, 0.507]
    onset_cos: [0.6065, null]
    rise: [null, 112.18]
    probe_mid: [null, 0.7989999999999999]
    axis_cos: [0.08950000000000001, null]
  votes: {still: 1000}
  support: 17
- if:
    force: [380.705, null]
    trend: [0.1605, 0.507]
    onset_cos: [0.6065, null]
    rise: [null, 112.18]
    probe_mid: [null, 0.7989999999999999]
  votes: {moving: 1000}
  support: 1
- if:
    force: [76.985, null]
    trend: [0.1605, 0.507]
    onset_cos: [0.6065, null]
    rise: [null, 112.18]
    probe_mid: [0.7989999999999999, null]
  votes: {moving: 1000}
  support: 5
- if:
    force: [76.985, null]
    trend: [0.1605, 0.1845]
    onset_cos: [0.6065, null]
    rise: [112.18, null]
  votes: {still: 1000}
  support: 1
- if:
    force: [76.985, null]
    trend: [0.1845, 0.507]
    onset_cos: [0.6065, null]
    rise: [112.18, null]
  votes: {moving: 1000}
  support: 23
- if:
    force: [76.985, null]
    trend: [0.507, null]
  votes: {moving: 1000}
  support: 64
- if:
    rise: [null, 37.465]
    peak_cos: [null, 0.636]
    axis_cos: [null, -0.6495]
    stop_force: [null, 93.215]
    probe_kept: [null, 2.197]
  votes: {moving: 1000}
  support: 104
- if:
    rise: [null, 37.465]
    peak_cos: [0.636, 0.992]
    axis_cos: [null, -0.6495]
    stop_force: [null, 93.215]
    probe_kept: [null, 2.197]
  votes: {still: 1000}
  support: 10
- if:
    rise: [null, 37.465]
    peak_cos: [null, 0.992]
    axis_cos: [null, -0.6495]
    stop_force: [null, 93.215]
    probe_kept: [2.197, null]
  votes: {still: 1000}
  support: 3
- if:
    rise: [null, 37.465]
    peak_cos: [null, 0.992]
    axis_cos: [-0.6495, -0.5934999999999999]
    stop_force: [null, 93.215]
    force: [null, 33.989999999999995]
  votes: {still: 1000}
  support: 7
- if:
    rise: [null, 37.465]
    peak_cos: [null, 0.992]
    axis_cos: [-0.6495, -0.5934999999999999]
    stop_force: [null, 93.215]
    force: [33.989999999999995, null]
  votes: {moving: 1000}
  support: 1
- if:
    rise: [null, 37.465]
    peak_cos: [null, 0.992]
    axis_cos: [null, -0.5934999999999999]
    stop_force: [93.215, null]
    trend: [null, -0.018500000000000003]
  votes: {moving: 690, still: 310}
  support: 29
- if:
    rise: [null, 37.465]
    peak_cos: [null, 0.992]
    axis_cos: [null, -0.5934999999999999]
    stop_force: [93.215, null]
    trend: [-0.018500000000000003, null]
  votes: {still: 1000}
  support: 8
- if:
    rise: [null, 37.465]
    peak_cos: [null, 0.992]
    axis_cos: [-0.5934999999999999, null]
    probe_follow: [null, 0.0635]
  votes: {moving: 1000}
  support: 113
- if:
    rise: [null, 37.465]
    peak_cos: [null, 0.685]
    axis_cos: [-0.5934999999999999, null]
    probe_follow: [0.0635, null]
    lateral_share: [null, 0.6234999999999999]
    force: [null, 14.835]
  votes: {moving: 800, still: 200}
  support: 5
- if:
    rise: [null, 37.465]
    peak_cos: [null, 0.685]
    axis_cos: [-0.5934999999999999, null]
    probe_follow: [0.0635, null]
    lateral_share: [null, 0.6234999999999999]
    force: [14.835, null]
  votes: {moving: 1000}
  support: 45
- if:
    rise: [null, 37.465]
    peak_cos: [0.685, 0.992]
    axis_cos: [-0.5934999999999999, null]
    probe_follow: [0.0635, null]
    lateral_share: [null, 0.6234999999999999]
    turn_cos: [null, 0.9955]
    probe_first: [null, 21.84]
  votes: {still: 1000}
  support: 2
- if:
    rise: [null, 37.465]
    peak_cos: [0.685, 0.992]
    axis_cos: [-0.5934999999999999, null]
    probe_follow: [0.0635, null]
    lateral_share: [null, 0.6234999999999999]
    turn_cos: [null, 0.9955]
    probe_first: [21.84, null]
    force: [null, 425.77500000000003]
  votes: {moving: 1000}
  support: 60
- if:
    rise: [null, 37.465]
    peak_cos: [0.685, 0.992]
    axis_cos: [-0.5934999999999999, null]
    probe_follow: [0.0635, null]
    lateral_share: [null, 0.6234999999999999]
    turn_cos: [null, 0.9955]
    probe_first: [21.84, null]
    force: [425.77500000000003, null]
  votes: {moving: 500, still: 500}
  support: 2
- if:
    rise: [null, 37.465]
    peak_cos: [0.685, 0.992]
    axis_cos: [-0.5934999999999999, null]
    probe_follow: [0.0635, null]
    lateral_share: [null, 0.6234999999999999]
    turn_cos: [0.9955, null]
    probe_kept: [null, 0.369]
    push_kept: [null, 1.0259999999999998]
  votes: {moving: 62, still: 938}
  support: 16
- if:
    rise: [null, 37.465]
    peak_cos: [0.685, 0.992]
    axis_cos: [-0.5934999999999999, null]
    probe_follow: [0.0635, null]
    lateral_share: [null, 0.6234999999999999]
    turn_cos: [0.9955, null]
    probe_kept: [null, 0.369]
    push_kept: [1.0259999999999998, null]
  votes: {moving: 750, still: 250}
  support: 4
- if:
    rise: [null, 37.465]
    peak_cos: [0.685, 0.992]
    axis_cos: [-0.5934999999999999, null]
    probe_follow: [0.0635, null]
    lateral_share: [null, 0.6234999999999999]
    turn_cos: [0.9955, null]
    probe_kept: [0.369, null]
    probe_mid: [null, 1.0005]
  votes: {moving: 1000}
  support: 14
- if:
    rise: [null, 37.465]
    peak_cos: [0.685, 0.992]
    axis_cos: [-0.5934999999999999, null]
    probe_follow: [0.0635, null]
    lateral_share: [null, 0.6234999999999999]
    turn_cos: [0.9955, null]
    probe_kept: [0.369, null]
    probe_mid: [1.0005, null]
    probe_first: [null, 112.23]
  votes: {moving: 1000}
  support: 4
- if:
    rise: [null, 37.465]
    peak_cos: [0.685, 0.992]
    axis_cos: [-0.5934999999999999, null]
    probe_follow: [0.0635, null]
    lateral_share: [null, 0.6234999999999999]
    turn_cos: [0.9955, null]
    probe_kept: [0.369, null]
    probe_mid: [1.0005, null]
    probe_first: [112.23, null]
  votes: {still: 1000}
  support: 10
- if:
    rise: [null, 37.465]
    peak_cos: [null, 0.992]
    axis_cos: [-0.5934999999999999, null]
    probe_follow: [0.0635, null]
    lateral_share: [0.6234999999999999, null]
    probe_hold: [null, 0.874]
    operation: [null, 1.5]
    change: [null, 0.1825]
    trend: [null, 0.47800000000000004]
    force: [null, 103.31]
  votes: {moving: 1000}
  support: 16
- if:
    rise: [null, 37.465]
    peak_cos: [null, 0.992]
    axis_cos: [-0.5934999999999999, null]
    probe_follow: [0.0635, null]
    lateral_share: [0.6234999999999999, null]
    probe_hold: [null, 0.874]
    operation: [null, 1.5]
    change: [null, 0.1825]
    trend: [null, 0.47800000000000004]
    force: [103.31, null]
    push_kept: [null, 0.958]
  votes: {still: 1000}
  support: 3
- if:
    rise: [null, 37.465]
    peak_cos: [null, 0.992]
    axis_cos: [-0.5934999999999999, null]
    probe_follow: [0.0635, null]
    lateral_share: [0.6234999999999999, null]
    probe_hold: [null, 0.874]
    operation: [null, 1.5]
    change: [null, 0.1825]
    trend: [null, 0.47800000000000004]
    force: [103.31, null]
    push_kept: [0.958, null]
  votes: {moving: 1000}
  support: 4
- if:
    rise: [null, 37.465]
    peak_cos: [null, 0.992]
    axis_cos: [-0.5934999999999999, null]
    probe_follow: [0.0635, null]
    lateral_share: [0.6234999999999999, null]
    probe_hold: [null, 0.874]
    operation: [null, 1.5]
    change: [null, 0.1825]
    trend: [0.47800000000000004, null]
  votes: {still: 1000}
  support: 4
- if:
    rise: [null, 37.465]
    peak_cos: [null, 0.992]
    axis_cos: [-0.5934999999999999, null]
    probe_follow: [0.0635, null]
    lateral_share: [0.6234999999999999, null]
    probe_hold: [null, 0.874]
    operation: [null, 1.5]
    change: [0.1825, null]
  votes: {moving: 1000}
  support: 32
- if:
    rise: [null, 37.465]
    peak_cos: [null, 0.992]
    axis_cos: [-0.5934999999999999, null]
    probe_follow: [0.0635, null]
    lateral_share: [0.6234999999999999, null]
    probe_hold: [null, 0.874]
    operation: [1.5, null]
  votes: {moving: 1000}
  support: 48
- if:
    rise: [null, 37.465]
    peak_cos: [null, 0.992]
    axis_cos: [-0.5934999999999999, null]
    probe_follow: [0.0635, null]
    lateral_share: [0.6234999999999999, null]
    probe_hold: [0.874, null]
  votes: {moving: 1000}
  support: 207
- if:
    rise: [null, 37.465]
    peak_cos: [0.992, null]
  votes: {still: 1000}
  support: 43
- if:
    rise: [37.465, null]
    probe_kept: [null, 0.498]
    axis_cos: [null, 0.4875]
    peak_cos: [null, 0.4415]
  votes: {moving: 1000}
  support: 109
- if:
    rise: [37.465, null]
    probe_kept: [null, 0.498]
    axis_cos: [null, 0.4875]
    peak_cos: [0.4415, null]
    probe_follow: [null, 0.178]
  votes: {moving: 1000}
  support: 13
- if:
    rise: [37.465, null]
    probe_kept: [null, 0.498]
    axis_cos: [null, 0.4875]
    peak_cos: [0.4415, null]
    probe_follow: [0.178, null]
    turn_cos: [null, 0.9564999999999999]
  votes: {still: 1000}
  support: 11
- if:
    rise: [37.465, null]
    probe_kept: [null, 0.498]
    axis_cos: [null, 0.4875]
    peak_cos: [0.4415, null]
    probe_follow: [0.178, null]
    turn_cos: [0.9564999999999999, null]
    probe_peak: [null, 1.0265]
  votes: {still: 1000}
  support: 7
- if:
    rise: [37.465, null]
    probe_kept: [null, 0.498]
    axis_cos: [null, 0.4875]
    peak_cos: [0.4415, null]
    probe_follow: [0.178, null]
    turn_cos: [0.9564999999999999, null]
    probe_peak: [1.0265, null]
  votes: {moving: 750, still: 250}
  support: 8
- if:
    rise: [37.465, null]
    probe_kept: [null, 0.1355]
    axis_cos: [0.4875, null]
    push_kept: [null, 0.65]
    lateral_share: [null, 0.1885]
    peak_cos: [null, 0.982]
  votes: {moving: 500, still: 500}
  support: 2
- if:
    rise: [37.465, null]
    probe_kept: [null, 0.1355]
    axis_cos: [0.4875, null]
    push_kept: [null, 0.65]
    lateral_share: [null, 0.1885]
    peak_cos: [0.982, null]
  votes: {still: 1000}
  support: 40
- if:
    rise: [37.465, null]
    probe_kept: [0.1355, 0.498]
    axis_cos: [0.4875, null]
    push_kept: [null, 0.65]
    lateral_share: [null, 0.1885]
  votes: {moving: 1000}
  support: 2
- if:
    rise: [37.465, null]
    probe_kept: [null, 0.498]
    axis_cos: [0.4875, null]
    push_kept: [null, 0.65]
    lateral_share: [0.1885, null]
    change: [null, 0.20800000000000002]
    turn_cos: [null, 0.998]
  votes: {moving: 190, still: 810}
  support: 21
- if:
    rise: [37.465, null]
    probe_kept: [null, 0.498]
    axis_cos: [0.4875, null]
    push_kept: [null, 0.65]
    lateral_share: [0.1885, null]
    change: [null, 0.20800000000000002]
    turn_cos: [0.998, null]
  votes: {moving: 1000}
  support: 4
- if:
    rise: [37.465, null]
    probe_kept: [null, 0.498]
    axis_cos: [0.4875, null]
    push_kept: [null, 0.65]
    lateral_share: [0.1885, null]
    change: [0.20800000000000002, null]
    peak_cos: [null, 0.9904999999999999]
  votes: {moving: 960, still: 40}
  support: 25
- if:
    rise: [37.465, null]
    probe_kept: [null, 0.498]
    axis_cos: [0.4875, null]
    push_kept: [null, 0.65]
    lateral_share: [0.1885, null]
    change: [0.20800000000000002, null]
    peak_cos: [0.9904999999999999, null]
  votes: {still: 1000}
  support: 2
- if:
    rise: [37.465, 146.62]
    probe_kept: [null, 0.498]
    axis_cos: [0.4875, null]
    push_kept: [0.65, 1.0815000000000001]
    change: [null, 0.217]
    probe_follow: [null, 0.9565]
    turn_cos: [null, 0.956]
    peak_cos: [null, 0.9445]
  votes: {moving: 1000}
  support: 2
- if:
    rise: [37.465, 146.62]
    probe_kept: [null, 0.498]
    axis_cos: [0.4875, null]
    push_kept: [0.65, 1.0815000000000001]
    change: [null, 0.217]
    probe_follow: [null, 0.9565]
    turn_cos: [null, 0.956]
    peak_cos: [0.9445, null]
  votes: {still: 1000}
  support: 11
- if:
    rise: [146.62, null]
    probe_kept: [null, 0.498]
    axis_cos: [0.4875, null]
    push_kept: [0.65, 1.0815000000000001]
    change: [null, 0.217]
    probe_follow: [null, 0.9565]
    turn_cos: [null, 0.956]
  votes: {moving: 1000}
  support: 3
- if:
    rise: [37.465, null]
    probe_kept: [null, 0.498]
    axis_cos: [0.4875, null]
    push_kept: [0.65, 1.0815000000000001]
    change: [null, 0.217]
    probe_follow: [null, 0.9565]
    turn_cos: [0.956, null]
    onset_cos: [null, 0.9465]
    probe_peak: [null, 1.3195000000000001]
  votes: {still: 1000}
  support: 87
- if:
    rise: [37.465, null]
    probe_kept: [null, 0.053]
    axis_cos: [0.4875, null]
    push_kept: [0.65, 1.0815000000000001]
    change: [null, 0.217]
    probe_follow: [null, 0.9565]
    turn_cos: [0.956, null]
    onset_cos: [null, 0.9465]
    probe_peak: [1.3195000000000001, null]
  votes: {moving: 1000}
  support: 3
- if:
    rise: [37.465, null]
    probe_kept: [0.053, 0.498]
    axis_cos: [0.4875, null]
    push_kept: [0.65, 1.0815000000000001]
    change: [null, 0.217]
    probe_follow: [null, 0.9565]
    turn_cos: [0.956, null]
    onset_cos: [null, 0.9465]
    probe_peak: [1.3195000000000001, null]
  votes: {still: 1000}
  support: 4
- if:
    rise: [37.465, 96.285]
    probe_kept: [null, 0.498]
    axis_cos: [0.4875, null]
    push_kept: [0.65, 1.0815000000000001]
    change: [null, 0.217]
    probe_follow: [null, 0.9565]
    turn_cos: [0.956, null]
    onset_cos: [0.9465, 0.9904999999999999]
  votes: {still: 1000}
  support: 13
- if:
    rise: [96.285, null]
    probe_kept: [null, 0.498]
    axis_cos: [0.4875, null]
    push_kept: [0.65, 1.0815000000000001]
    change: [null, 0.217]
    probe_follow: [null, 0.9565]
    turn_cos: [0.956, null]
    onset_cos: [0.9465, 0.9904999999999999]
  votes: {moving: 500, still: 500}
  support: 14
- if:
    rise: [37.465, null]
    probe_kept: [null, 0.498]
    axis_cos: [0.4875, null]
    push_kept: [0.65, 1.0815000000000001]
    change: [null, 0.217]
    probe_follow: [null, 0.9565]
    turn_cos: [0.956, null]
    onset_cos: [0.9904999999999999, null]
  votes: {still: 1000}
  support: 335
- if:
    rise: [37.465, null]
    probe_kept: [null, 0.498]
    axis_cos: [0.4875, null]
    push_kept: [0.65, 1.0815000000000001]
    change: [null, 0.217]
    probe_follow: [0.9565, null]
    lateral_share: [null, 0.2565]
    onset_cos: [null, 0.9844999999999999]
  votes: {moving: 1000}
  support: 11
- if:
    rise: [37.465, null]
    probe_kept: [null, 0.498]
    axis_cos: [0.4875, null]
    push_kept: [0.65, 1.0815000000000001]
    change: [null, 0.217]
    probe_follow: [0.9565, null]
    lateral_share: [null, 0.2565]
    onset_cos: [0.9844999999999999, null]
  votes: {moving: 500, still: 500}
  support: 4
- if:
    rise: [37.465, null]
    probe_kept: [null, 0.498]
    axis_cos: [0.4875, null]
    push_kept: [0.65, 1.0815000000000001]
    change: [null, 0.217]
    probe_follow: [0.9565, null]
    lateral_share: [0.2565, null]
  votes: {still: 1000}
  support: 29
- if:
    rise: [37.465, null]
    probe_kept: [null, 0.498]
    axis_cos: [0.4875, null]
    push_kept: [0.65, 1.0815000000000001]
    change: [0.217, null]
    onset_cos: [null, 0.9884999999999999]
  votes: {moving: 1000}
  support: 11
- if:
    rise: [37.465, null]
    probe_kept: [null, 0.498]
    axis_cos: [0.4875, null]
    push_kept: [0.65, 1.0815000000000001]
    change: [0.217, null]
    onset_cos: [0.9884999999999999, null]
  votes: {still: 1000}
  support: 1
- if:
    rise: [37.465, 112.18]
    probe_kept: [null, 0.498]
    axis_cos: [0.4875, null]
    push_kept: [1.0815000000000001, null]
    operation: [null, 1.5]
  votes: {still: 1000}
  support: 19
- if:
    rise: [112.18, null]
    probe_kept: [null, 0.498]
    axis_cos: [0.4875, null]
    push_kept: [1.0815000000000001, null]
    operation: [null, 1.5]
    change: [null, 0.109]
  votes: {still: 1000}
  support: 5
- if:
    rise: [112.18, null]
    probe_kept: [null, 0.498]
    axis_cos: [0.4875, null]
    push_kept: [1.0815000000000001, null]
    operation: [null, 1.5]
    change: [0.109, null]
  votes: {moving: 1000}
  support: 2
- if:
    rise: [37.465, null]
    probe_kept: [null, 0.498]
    axis_cos: [0.4875, null]
    push_kept: [1.0815000000000001, null]
    operation: [1.5, null]
    onset_cos: [null, 0.9955]
  votes: {moving: 1000}
  support: 15
- if:
    rise: [37.465, null]
    probe_kept: [null, 0.498]
    axis_cos: [0.4875, null]
    push_kept: [1.0815000000000001, null]
    operation: [1.5, null]
    onset_cos: [0.9955, null]
    stop_force: [null, 601.71]
  votes: {moving: 143, still: 857}
  support: 7
- if:
    rise: [37.465, null]
    probe_kept: [null, 0.498]
    axis_cos: [0.4875, null]
    push_kept: [1.0815000000000001, null]
    operation: [1.5, null]
    onset_cos: [0.9955, null]
    stop_force: [601.71, null]
  votes: {moving: 1000}
  support: 2
- if:
    rise: [37.465, null]
    probe_kept: [0.498, null]
    operation: [null, 1.5]
    axis_cos: [null, -0.1245]
  votes: {moving: 1000}
  support: 29
- if:
    rise: [37.465, null]
    probe_kept: [0.498, 0.7995]
    operation: [null, 1.5]
    axis_cos: [-0.1245, null]
    push_kept: [null, 1.0805]
    probe_hold: [null, 0.9864999999999999]
    trend: [null, 0.023]
  votes: {still: 1000}
  support: 2
- if:
    rise: [37.465, null]
    probe_kept: [0.7995, null]
    operation: [null, 1.5]
    axis_cos: [-0.1245, null]
    push_kept: [null, 1.0805]
    probe_hold: [null, 0.9864999999999999]
    trend: [null, 0.023]
  votes: {moving: 1000}
  support: 6
- if:
    rise: [37.465, null]
    probe_kept: [0.498, null]
    operation: [null, 1.5]
    axis_cos: [-0.1245, null]
    push_kept: [null, 1.0805]
    probe_hold: [null, 0.9864999999999999]
    trend: [0.023, null]
    probe_first: [null, 871.1949999999999]
  votes: {still: 1000}
  support: 8
- if:
    rise: [37.465, null]
    probe_kept: [0.498, null]
    operation: [null, 1.5]
    axis_cos: [-0.1245, null]
    push_kept: [null, 1.0805]
    probe_hold: [null, 0.9864999999999999]
    trend: [0.023, null]
    probe_first: [871.1949999999999, null]
  votes: {moving: 1000}
  support: 1
- if:
    rise: [37.465, null]
    probe_kept: [0.498, null]
    operation: [null, 1.5]
    axis_cos: [-0.1245, null]
    push_kept: [null, 1.0805]
    probe_hold: [0.9864999999999999, null]
  votes: {moving: 925, still: 75}
  support: 40
- if:
    rise: [37.465, null]
    probe_kept: [0.498, null]
    operation: [null, 1.5]
    axis_cos: [-0.1245, null]
    push_kept: [1.0805, null]
  votes: {moving: 1000}
  support: 21
- if:
    rise: [37.465, null]
    probe_kept: [0.498, null]
    operation: [1.5, null]
  votes: {moving: 1000}
  support: 48
- if:
    onset_cos: [null, 0.9864999999999999]
    probe_kept: [null, 0.727]
    turn_cos: [null, 0.9844999999999999]
    probe_follow: [null, 0.791]
    probe_peak: [null, 1.1139999999999999]
    probe_first: [null, 4.755]
    axis_cos: [null, -0.986]
    operation: [null, 0.5]
  votes: {moving: 500, still: 500}
  support: 6
- if:
    onset_cos: [null, 0.9864999999999999]
    probe_kept: [null, 0.727]
    turn_cos: [null, 0.9844999999999999]
    probe_follow: [null, 0.791]
    probe_peak: [null, 1.1139999999999999]
    probe_first: [null, 4.755]
    axis_cos: [null, -0.9875]
    operation: [0.5, null]
  votes: {moving: 964, still: 36}
  support: 28
- if:
    onset_cos: [null, 0.9864999999999999]
    probe_kept: [null, 0.727]
    turn_cos: [null, 0.9844999999999999]
    probe_follow: [null, 0.791]
    probe_peak: [null, 1.1139999999999999]
    probe_first: [null, 4.755]
    axis_cos: [-0.9875, -0.986]
    operation: [0.5, null]
  votes: {still: 1000}
  support: 1
- if:
    onset_cos: [null, 0.9864999999999999]
    probe_kept: [null, 0.727]
    turn_cos: [null, 0.9844999999999999]
    probe_follow: [null, 0.791]
    probe_peak: [null, 1.1139999999999999]
    probe_first: [null, 4.755]
    axis_cos: [-0.986, null]
    change: [null, 0.08]
  votes: {still: 1000}
  support: 1
- if:
    onset_cos: [null, 0.9864999999999999]
    probe_kept: [null, 0.727]
    turn_cos: [null, 0.9844999999999999]
    probe_follow: [null, 0.791]
    probe_peak: [null, 1.1139999999999999]
    probe_first: [null, 4.755]
    axis_cos: [-0.986, null]
    change: [0.08, null]
  votes: {moving: 1000}
  support: 94
- if:
    onset_cos: [null, 0.9864999999999999]
    probe_kept: [null, 0.727]
    turn_cos: [null, 0.9844999999999999]
    probe_follow: [null, 0.791]
    probe_peak: [null, 1.1139999999999999]
    probe_first: [4.755, null]
    axis_cos: [null, -0.5835]
    peak_cos: [null, 0.4355]
  votes: {moving: 914, still: 86}
  support: 58
- if:
    onset_cos: [null, 0.9864999999999999]
    probe_kept: [null, 0.727]
    turn_cos: [null, 0.9844999999999999]
    probe_follow: [null, 0.791]
    probe_peak: [null, 1.1139999999999999]
    probe_first: [4.755, null]
    axis_cos: [null, -0.5835]
    peak_cos: [0.4355, null]
  votes: {still: 1000}
  support: 18
- if:
    onset_cos: [null, 0.9864999999999999]
    probe_kept: [null, 0.727]
    turn_cos: [null, 0.9844999999999999]
    probe_follow: [null, 0.791]
    probe_peak: [null, 1.1139999999999999]
    probe_first: [4.755, null]
    axis_cos: [-0.5835, 0.9864999999999999]
  votes: {moving: 1000}
  support: 93
- if:
    onset_cos: [null, 0.9864999999999999]
    probe_kept: [null, 0.727]
    turn_cos: [null, 0.9844999999999999]
    probe_follow: [null, 0.791]
    probe_peak: [null, 1.1139999999999999]
    probe_first: [4.755, null]
    axis_cos: [0.9864999999999999, null]
    change: [null, 0.1175]
  votes: {still: 1000}
  support: 10
- if:
    onset_cos: [null, 0.9864999999999999]
    probe_kept: [null, 0.727]
    turn_cos: [null, 0.9844999999999999]
    probe_follow: [null, 0.791]
    probe_peak: [null, 1.1139999999999999]
    probe_first: [4.755, null]
    axis_cos: [0.9864999999999999, null]
    change: [0.1175, null]
  votes: {moving: 1000}
  support: 6
- if:
    onset_cos: [null, 0.9864999999999999]
    probe_kept: [null, 0.727]
    turn_cos: [null, 0.982]
    probe_follow: [null, 0.791]
    probe_peak: [1.1139999999999999, null]
  votes: {moving: 1000}
  support: 116
- if:
    onset_cos: [null, 0.9864999999999999]
    probe_kept: [null, 0.727]
    turn_cos: [0.982, 0.9844999999999999]
    probe_follow: [null, 0.791]
    probe_peak: [1.1139999999999999, null]
  votes: {moving: 889, still: 111}
  support: 9
- if:
    onset_cos: [null, 0.20950000000000002]
    probe_kept: [null, 0.727]
    turn_cos: [null, 0.9844999999999999]
    probe_follow: [0.791, null]
  votes: {moving: 1000}
  support: 25
- if:
    onset_cos: [0.20950000000000002, 0.9864999999999999]
    probe_kept: [null, 0.727]
    turn_cos: [null, 0.9844999999999999]
    probe_follow: [0.791, null]
    rise: [null, 201.895]
    probe_first: [null, 195.45499999999998]
  votes: {still: 1000}
  support: 35
- if:
    onset_cos: [0.20950000000000002, 0.9864999999999999]
    probe_kept: [null, 0.727]
    turn_cos: [null, 0.9844999999999999]
    probe_follow: [0.791, null]
    rise: [null, 201.895]
    probe_first: [195.45499999999998, null]
  votes: {moving: 1000}
  support: 2
- if:
    onset_cos: [0.20950000000000002, 0.9864999999999999]
    probe_kept: [null, 0.727]
    turn_cos: [null, 0.9844999999999999]
    probe_follow: [0.791, null]
    rise: [201.895, null]
  votes: {moving: 1000}
  support: 4
- if:
    onset_cos: [null, 0.5515]
    probe_kept: [null, 0.727]
    turn_cos: [0.9844999999999999, null]
    probe_hold: [null, 0.15000000000000002]
    axis_cos: [null, 0.9695]
    force: [null, 33.185]
  votes: {still: 1000}
  support: 3
- if:
    onset_cos: [null, 0.5515]
    probe_kept: [null, 0.727]
    turn_cos: [0.9844999999999999, null]
    probe_hold: [null, 0.15000000000000002]
    axis_cos: [null, 0.9695]
    force: [33.185, null]
  votes: {moving: 1000}
  support: 59
- if:
    onset_cos: [null, 0.5515]
    probe_kept: [null, 0.727]
    turn_cos: [0.9844999999999999, null]
    probe_hold: [null, 0.15000000000000002]
    axis_cos: [0.9695, null]
    change: [null, 0.1155]
  votes: {still: 1000}
  support: 8
- if:
    onset_cos: [null, 0.5515]
    probe_kept: [null, 0.727]
    turn_cos: [0.9844999999999999, null]
    probe_hold: [null, 0.15000000000000002]
    axis_cos: [0.9695, null]
    change: [0.1155, null]
  votes: {moving: 1000}
  support: 3
- if:
    onset_cos: [null, 0.5515]
    probe_kept: [null, 0.727]
    turn_cos: [0.9844999999999999, null]
    probe_hold: [0.15000000000000002, null]
    push_kept: [null, 0.983]
  votes: {moving: 1000}
  support: 4
- if:
    onset_cos: [null, 0.5515]
    probe_kept: [null, 0.727]
    turn_cos: [0.9844999999999999, null]
    probe_hold: [0.15000000000000002, null]
    push_kept: [0.983, null]
  votes: {still: 1000}
  support: 9
- if:
    onset_cos: [0.5515, 0.9864999999999999]
    probe_kept: [null, 0.727]
    turn_cos: [0.9844999999999999, null]
    rise: [null, 21.525]
    axis_cos: [null, 0.823]
  votes: {moving: 250, still: 750}
  support: 4
- if:
    onset_cos: [0.5515, 0.9864999999999999]
    probe_kept: [null, 0.727]
    turn_cos: [0.9844999999999999, null]
    rise: [null, 21.525]
    axis_cos: [0.823, null]
  votes: {moving: 1000}
  support: 6
- if:
    onset_cos: [0.5515, 0.9155]
    probe_kept: [null, 0.727]
    turn_cos: [0.9844999999999999, null]
    rise: [21.525, null]
    operation: [null, 1.5]
  votes: {still: 1000}
  support: 106
- if:
    onset_cos: [0.9155, 0.9864999999999999]
    probe_kept: [null, 0.727]
    turn_cos: [0.9844999999999999, null]
    rise: [21.525, null]
    operation: [null, 1.5]
    lateral_share: [null, 0.1545]
  votes: {still: 1000}
  support: 5
- if:
    onset_cos: [0.9155, 0.9864999999999999]
    probe_kept: [null, 0.727]
    turn_cos: [0.9844999999999999, null]
    rise: [21.525, null]
    operation: [null, 1.5]
    lateral_share: [0.1545, null]
    trend: [null, 0.0575]
  votes: {still: 1000}
  support: 3
- if:
    onset_cos: [0.9155, 0.9864999999999999]
    probe_kept: [null, 0.727]
    turn_cos: [0.9844999999999999, null]
    rise: [21.525, null]
    operation: [null, 1.5]
    lateral_share: [0.1545, null]
    trend: [0.0575, null]
  votes: {moving: 1000}
  support: 6
- if:
    onset_cos: [0.5515, 0.9864999999999999]
    probe_kept: [null, 0.727]
    turn_cos: [0.9844999999999999, null]
    rise: [21.525, null]
    operation: [1.5, null]
    peak_cos: [null, 0.9964999999999999]
    force: [null, 278.045]
  votes: {still: 1000}
  support: 1
- if:
    onset_cos: [0.5515, 0.9864999999999999]
    probe_kept: [null, 0.727]
    turn_cos: [0.9844999999999999, null]
    rise: [21.525, null]
    operation: [1.5, null]
    peak_cos: [null, 0.9964999999999999]
    force: [278.045, null]
  votes: {moving: 1000}
  support: 9
- if:
    onset_cos: [0.5515, 0.9864999999999999]
    probe_kept: [null, 0.727]
    turn_cos: [0.9844999999999999, null]
    rise: [21.525, null]
    operation: [1.5, null]
    peak_cos: [0.9964999999999999, null]
  votes: {moving: 83, still: 917}
  support: 12
- if:
    onset_cos: [null, 0.9864999999999999]
    probe_kept: [0.727, null]
    peak_cos: [null, 0.531]
    probe_hold: [null, 2.9610000000000003]
    axis_cos: [null, -0.995]
  votes: {still: 1000}
  support: 2
- if:
    onset_cos: [null, 0.9864999999999999]
    probe_kept: [0.727, null]
    peak_cos: [null, 0.531]
    probe_hold: [null, 2.9610000000000003]
    axis_cos: [-0.995, null]
    push_kept: [null, 0.07150000000000001]
  votes: {moving: 500, still: 500}
  support: 2
- if:
    onset_cos: [null, 0.9864999999999999]
    probe_kept: [0.727, null]
    peak_cos: [null, 0.531]
    probe_hold: [null, 2.9610000000000003]
    axis_cos: [-0.995, null]
    push_kept: [0.07150000000000001, null]
  votes: {moving: 1000}
  support: 315
- if:
    onset_cos: [null, 0.9864999999999999]
    probe_kept: [0.727, null]
    peak_cos: [null, 0.531]
    probe_hold: [2.9610000000000003, null]
  votes: {still: 1000}
  support: 4
- if:
    onset_cos: [null, 0.9864999999999999]
    probe_kept: [0.727, null]
    peak_cos: [0.531, 0.549]
    change: [null, 0.0755]
    stop_force: [null, 98.32499999999999]
  votes: {still: 1000}
  support: 2
- if:
    onset_cos: [null, 0.9864999999999999]
    probe_kept: [0.727, null]
    peak_cos: [0.549, null]
    change: [null, 0.0755]
    stop_force: [null, 98.32499999999999]
  votes: {moving: 1000}
  support: 30
- if:
    onset_cos: [null, 0.9864999999999999]
    probe_kept: [0.727, null]
    peak_cos: [0.531, null]
    change: [null, 0.0755]
    stop_force: [98.32499999999999, null]
    axis_cos: [null, 0.8240000000000001]
  votes: {still: 1000}
  support: 16
- if:
    onset_cos: [null, 0.9864999999999999]
    probe_kept: [0.727, null]
    peak_cos: [0.531, null]
    change: [null, 0.0755]
    stop_force: [98.32499999999999, null]
    axis_cos: [0.8240000000000001, null]
  votes: {moving: 1000}
  support: 2
- if:
    onset_cos: [null, 0.9864999999999999]
    probe_kept: [0.727, null]
    peak_cos: [0.531, null]
    change: [0.0755, null]
    force: [null, 137.67000000000002]
  votes: {moving: 1000}
  support: 60
- if:
    onset_cos: [null, 0.9864999999999999]
    probe_kept: [0.727, null]
    peak_cos: [0.531, null]
    change: [0.0755, null]
    force: [137.67000000000002, null]
    lateral_share: [null, 0.431]
  votes: {moving: 1000}
  support: 26
- if:
    onset_cos: [null, 0.9864999999999999]
    probe_kept: [0.727, null]
    peak_cos: [0.531, null]
    change: [0.0755, 0.174]
    force: [137.67000000000002, null]
    lateral_share: [0.431, null]
  votes: {moving: 250, still: 750}
  support: 4
- if:
    onset_cos: [null, 0.9864999999999999]
    probe_kept: [0.727, null]
    peak_cos: [0.531, null]
    change: [0.174, null]
    force: [137.67000000000002, null]
    lateral_share: [0.431, null]
  votes: {moving: 1000}
  support: 5
- if:
    onset_cos: [0.9864999999999999, null]
    axis_cos: [null, -0.0025000000000000022]
    probe_peak: [null, 1.3545]
    push_kept: [null, 1.2445]
  votes: {still: 1000}
  support: 15
- if:
    onset_cos: [0.9864999999999999, null]
    axis_cos: [-0.0025000000000000022, 0.9535]
    probe_peak: [null, 1.3545]
    push_kept: [null, 1.2445]
  votes: {moving: 1000}
  support: 5
- if:
    onset_cos: [0.9864999999999999, null]
    axis_cos: [0.9535, 0.9944999999999999]
    probe_peak: [null, 1.3545]
    push_kept: [null, 1.2445]
    probe_kept: [null, 0.3005]
    probe_first: [null, 50.2]
    turn_cos: [null, -0.744]
  votes: {moving: 1000}
  support: 1
- if:
    onset_cos: [0.9864999999999999, null]
    axis_cos: [0.9535, 0.9944999999999999]
    probe_peak: [null, 1.3545]
    push_kept: [null, 1.2445]
    probe_kept: [null, 0.3005]
    probe_first: [null, 50.2]
    turn_cos: [-0.744, null]
    probe_hold: [null, 0.0205]
  votes: {still: 1000}
  support: 25
- if:
    onset_cos: [0.9864999999999999, null]
    axis_cos: [0.9535, 0.9944999999999999]
    probe_peak: [null, 1.3545]
    push_kept: [null, 1.2445]
    probe_kept: [null, 0.3005]
    probe_first: [null, 50.2]
    turn_cos: [-0.744, null]
    probe_hold: [0.0205, null]
  votes: {moving: 333, still: 667}
  support: 3
- if:
    onset_cos: [0.9864999999999999, null]
    axis_cos: [0.9535, 0.9944999999999999]
    probe_peak: [null, 1.3545]
    push_kept: [null, 1.2445]
    probe_kept: [null, 0.3005]
    probe_first: [50.2, null]
  votes: {still: 1000}
  support: 106
- if:
    onset_cos: [0.9864999999999999, null]
    axis_cos: [0.9535, 0.9944999999999999]
    probe_peak: [null, 1.3545]
    push_kept: [null, 1.2445]
    probe_kept: [0.3005, null]
  votes: {moving: 1000}
  support: 2
- if:
    onset_cos: [0.9864999999999999, null]
    axis_cos: [null, 0.9944999999999999]
    probe_peak: [null, 1.3545]
    push_kept: [1.2445, null]
  votes: {moving: 1000}
  support: 4
- if:
    onset_cos: [0.9864999999999999, null]
    axis_cos: [null, 0.9944999999999999]
    probe_peak: [1.3545, null]
    push_kept: [null, 0.7204999999999999]
  votes: {still: 1000}
  support: 1
- if:
    onset_cos: [0.9864999999999999, null]
    axis_cos: [null, 0.9944999999999999]
    probe_peak: [1.3545, null]
    push_kept: [0.7204999999999999, null]
  votes: {moving: 1000}
  support: 6
- if:
    onset_cos: [0.9864999999999999, null]
    axis_cos: [0.9944999999999999, null]
    force: [null, 528.81]
  votes: {still: 1000}
  support: 369
- if:
    onset_cos: [0.9864999999999999, null]
    axis_cos: [0.9944999999999999, null]
    force: [528.81, null]
    stop_force: [null, 472.6]
  votes: {moving: 1000}
  support: 2
- if:
    onset_cos: [0.9864999999999999, null]
    axis_cos: [0.9944999999999999, null]
    force: [528.81, null]
    stop_force: [472.6, null]
  votes: {still: 1000}
  support: 20
- if:
    probe_kept: [null, 0.4845]
    change: [null, 0.1185]
    rise: [null, 13.815]
    probe_first: [null, 78.25999999999999]
    stop_force: [null, 98.28]
  votes: {moving: 1000}
  support: 45
- if:
    probe_kept: [null, 0.4845]
    change: [null, 0.1185]
    rise: [null, 13.815]
    probe_first: [null, 78.25999999999999]
    stop_force: [98.28, 187.875]
  votes: {moving: 800, still: 200}
  support: 5
- if:
    probe_kept: [null, 0.4845]
    change: [null, 0.040999999999999995]
    rise: [13.815, 21.405]
    probe_first: [null, 78.25999999999999]
    stop_force: [null, 81.60499999999999]
    lateral_share: [null, 0.658]
  votes: {still: 1000}
  support: 6
- if:
    probe_kept: [null, 0.4845]
    change: [null, 0.040999999999999995]
    rise: [13.815, 21.405]
    probe_first: [null, 78.25999999999999]
    stop_force: [81.60499999999999, 187.875]
    lateral_share: [null, 0.658]
  votes: {moving: 1000}
  support: 1
- if:
    probe_kept: [null, 0.4845]
    change: [null, 0.040999999999999995]
    rise: [13.815, 21.405]
    probe_first: [null, 78.25999999999999]
    stop_force: [null, 187.875]
    lateral_share: [0.658, null]
  votes: {moving: 1000}
  support: 6
- if:
    probe_kept: [null, 0.4845]
    change: [0.040999999999999995, 0.1185]
    rise: [13.815, 21.405]
    probe_first: [null, 78.25999999999999]
    stop_force: [null, 187.875]
  votes: {moving: 1000}
  support: 10
- if:
    probe_kept: [null, 0.4845]
    change: [null, 0.1185]
    rise: [null, 21.405]
    probe_first: [null, 78.25999999999999]
    stop_force: [187.875, null]
  votes: {still: 1000}
  support: 5
- if:
    probe_kept: [null, 0.4845]
    change: [null, 0.1185]
    rise: [null, 21.405]
    probe_first: [78.25999999999999, null]
    push_kept: [null, 0.983]
  votes: {still: 1000}
  support: 6
- if:
    probe_kept: [null, 0.4845]
    change: [null, 0.1185]
    rise: [null, 21.405]
    probe_first: [78.25999999999999, null]
    push_kept: [0.983, null]
  votes: {moving: 1000}
  support: 3
- if:
    probe_kept: [null, 0.4845]
    change: [null, 0.1185]
    rise: [21.405, null]
    probe_peak: [null, 1.3685]
    probe_hold: [null, 0.10350000000000001]
    lateral_share: [null, 0.5355000000000001]
    probe_follow: [null, 0.382]
    peak_cos: [null, 0.9955]
    stop_force: [null, 340.25]
    probe_first: [null, 242.41500000000002]
    probe_mid: [null, 0.091]
  votes: {still: 1000}
  support: 19
- if:
    probe_kept: [null, 0.4845]
    change: [null, 0.1185]
    rise: [21.405, null]
    probe_peak: [null, 1.3685]
    probe_hold: [null, 0.10350000000000001]
    lateral_share: [null, 0.5355000000000001]
    probe_follow: [null, 0.382]
    peak_cos: [null, 0.9955]
    stop_force: [null, 340.25]
    probe_first: [null, 242.41500000000002]
    probe_mid: [0.091, null]
  votes: {moving: 1000}
  support: 1
- if:
    probe_kept: [null, 0.4845]
    change: [null, 0.1185]
    rise: [21.405, null]
    probe_peak: [null, 1.3685]
    probe_hold: [null, 0.10350000000000001]
    lateral_share: [null, 0.5355000000000001]
    probe_follow: [null, 0.382]
    peak_cos: [null, 0.9955]
    stop_force: [null, 340.25]
    probe_first: [242.41500000000002, null]
  votes: {moving: 1000}
  support: 2
- if:
    probe_kept: [null, 0.4845]
    change: [null, 0.1185]
    rise: [21.405, null]
    probe_peak: [null, 1.3685]
    probe_hold: [null, 0.10350000000000001]
    lateral_share: [null, 0.5355000000000001]
    probe_follow: [null, 0.382]
    peak_cos: [null, 0.9955]
    stop_force: [340.25, null]
  votes: {moving: 800, still: 200}
  support: 15
- if:
    probe_kept: [null, 0.4845]
    change: [null, 0.1185]
    rise: [21.405, null]
    probe_peak: [null, 1.3685]
    probe_hold: [null, 0.10350000000000001]
    lateral_share: [null, 0.5355000000000001]
    probe_follow: [null, 0.382]
    peak_cos: [0.9955, null]
    trend: [null, -0.002]
    stop_force: [null, 587.2850000000001]
  votes: {still: 1000}
  support: 103
- if:
    probe_kept: [null, 0.4845]
    change: [null, 0.1185]
    rise: [21.405, null]
    probe_peak: [null, 1.3685]
    probe_hold: [null, 0.10350000000000001]
    lateral_share: [null, 0.5355000000000001]
    probe_follow: [null, 0.382]
    peak_cos: [0.9955, null]
    trend: [null, -0.002]
    stop_force: [587.2850000000001, null]
  votes: {moving: 1000}
  support: 1
- if:
    probe_kept: [null, 0.4845]
    change: [null, 0.1185]
    rise: [21.405, null]
    probe_peak: [null, 1.3685]
    probe_hold: [null, 0.10350000000000001]
    lateral_share: [null, 0.5355000000000001]
    probe_follow: [null, 0.382]
    peak_cos: [0.9955, null]
    trend: [-0.002, null]
    push_kept: [null, 0.88]
  votes: {moving: 750, still: 250}
  support: 4
- if:
    probe_kept: [null, 0.4845]
    change: [null, 0.1185]
    rise: [21.405, null]
    probe_peak: [null, 1.3685]
    probe_hold: [null, 0.10350000000000001]
    lateral_share: [null, 0.5355000000000001]
    probe_follow: [null, 0.382]
    peak_cos: [0.9955, null]
    trend: [-0.002, null]
    push_kept: [0.88, null]
  votes: {still: 1000}
  support: 6
- if:
    probe_kept: [null, 0.4845]
    change: [null, 0.1185]
    rise: [21.405, null]
    probe_peak: [null, 1.3685]
    probe_hold: [null, 0.10350000000000001]
    lateral_share: [null, 0.5355000000000001]
    probe_follow: [0.382, null]
    probe_first: [null, 713.5350000000001]
  votes: {still: 1000}
  support: 338
- if:
    probe_kept: [null, 0.4845]
    change: [null, 0.1185]
    rise: [21.405, null]
    probe_peak: [null, 1.3685]
    probe_hold: [null, 0.10350000000000001]
    lateral_share: [null, 0.5355000000000001]
    probe_follow: [0.382, null]
    probe_first: [713.5350000000001, null]
    stop_force: [null, 739.91]
  votes: {moving: 1000}
  support: 1
- if:
    probe_kept: [null, 0.4845]
    change: [null, 0.1185]
    rise: [21.405, null]
    probe_peak: [null, 1.3685]
    probe_hold: [null, 0.10350000000000001]
    lateral_share: [null, 0.5355000000000001]
    probe_follow: [0.382, null]
    probe_first: [713.5350000000001, null]
    stop_force: [739.91, null]
  votes: {still: 1000}
  support: 15
- if:
    probe_kept: [null, 0.4845]
    change: [null, 0.1185]
    rise: [21.405, null]
    probe_peak: [null, 1.3685]
    probe_hold: [null, 0.10350000000000001]
    lateral_share: [0.5355000000000001, null]
    probe_follow: [null, 0.8685]
  votes: {moving: 933, still: 67}
  support: 15
- if:
    probe_kept: [null, 0.4845]
    change: [null, 0.1185]
    rise: [21.405, null]
    probe_peak: [null, 1.3685]
    probe_hold: [null, 0.10350000000000001]
    lateral_share: [0.5355000000000001, null]
    probe_follow: [0.8685, null]
  votes: {still: 1000}
  support: 1
- if:
    probe_kept: [null, 0.4845]
    change: [null, 0.1185]
    rise: [21.405, null]
    probe_peak: [null, 1.3685]
    probe_hold: [0.10350000000000001, null]
    stop_force: [null, 130.9]
  votes: {moving: 1000}
  support: 11
- if:
    probe_kept: [null, 0.4845]
    change: [null, 0.1185]
    rise: [21.405, null]
    probe_peak: [null, 1.3685]
    probe_hold: [0.10350000000000001, null]
    stop_force: [130.9, null]
    force: [null, 275.61]
  votes: {still: 1000}
  support: 48
- if:
    probe_kept: [null, 0.4845]
    change: [null, 0.1185]
    rise: [21.405, null]
    probe_peak: [null, 1.3685]
    probe_hold: [0.10350000000000001, null]
    stop_force: [130.9, null]
    force: [275.61, null]
    operation: [null, 1.5]
    peak_cos: [null, -0.04500000000000004]
  votes: {moving: 1000}
  support: 2
- if:
    probe_kept: [null, 0.4845]
    change: [null, 0.1185]
    rise: [21.405, null]
    probe_peak: [null, 1.3685]
    probe_hold: [0.10350000000000001, null]
    stop_force: [130.9, null]
    force: [275.61, null]
    operation: [null, 1.5]
    peak_cos: [-0.04500000000000004, null]
  votes: {still: 1000}
  support: 5
- if:
    probe_kept: [null, 0.4845]
    change: [null, 0.1185]
    rise: [21.405, 150.83499999999998]
    probe_peak: [null, 1.3685]
    probe_hold: [0.10350000000000001, null]
    stop_force: [130.9, null]
    force: [275.61, null]
    operation: [1.5, null]
  votes: {moving: 250, still: 750}
  support: 4
- if:
    probe_kept: [null, 0.4845]
    change: [null, 0.1185]
    rise: [150.83499999999998, null]
    probe_peak: [null, 1.3685]
    probe_hold: [0.10350000000000001, null]
    stop_force: [130.9, null]
    force: [275.61, null]
    operation: [1.5, null]
  votes: {moving: 1000}
  support: 13
- if:
    probe_kept: [null, 0.4845]
    change: [null, 0.1185]
    rise: [21.405, null]
    probe_peak: [1.3685, null]
    trend: [null, -0.147]
  votes: {still: 1000}
  support: 2
- if:
    probe_kept: [null, 0.4845]
    change: [null, 0.1185]
    rise: [21.405, null]
    probe_peak: [1.3685, null]
    trend: [-0.147, null]
  votes: {moving: 1000}
  support: 17
- if:
    probe_kept: [null, 0.4845]
    change: [0.1185, null]
    lateral_share: [null, 0.138]
  votes: {still: 1000}
  support: 28
- if:
    probe_kept: [null, 0.4845]
    change: [0.1185, null]
    lateral_share: [0.138, 0.4555]
    stop_force: [null, 166.87]
    push_kept: [null, 0.192]
  votes: {moving: 1000}
  support: 47
- if:
    probe_kept: [null, 0.4845]
    change: [0.1185, null]
    lateral_share: [0.138, 0.4555]
    stop_force: [null, 166.87]
    push_kept: [0.192, null]
    onset_cos: [null, 0.221]
  votes: {moving: 969, still: 31}
  support: 32
- if:
    probe_kept: [null, 0.0035]
    change: [0.1185, null]
    lateral_share: [0.138, 0.4555]
    stop_force: [null, 166.87]
    push_kept: [0.192, null]
    onset_cos: [0.221, null]
  votes: {still: 1000}
  support: 11
- if:
    probe_kept: [0.0035, 0.4845]
    change: [0.1185, null]
    lateral_share: [0.138, 0.4555]
    stop_force: [null, 166.87]
    push_kept: [0.192, null]
    onset_cos: [0.221, 0.983]
  votes: {moving: 778, still: 222}
  support: 9
- if:
    probe_kept: [0.0035, 0.4845]
    change: [0.1185, null]
    lateral_share: [0.138, 0.4555]
    stop_force: [null, 166.87]
    push_kept: [0.192, null]
    onset_cos: [0.983, null]
  votes: {still: 1000}
  support: 4
- if:
    probe_kept: [null, 0.4845]
    change: [0.1185, null]
    lateral_share: [0.138, 0.4555]
    stop_force: [166.87, null]
    onset_cos: [null, 0.987]
    turn_cos: [null, 0.9624999999999999]
  votes: {moving: 1000}
  support: 40
- if:
    probe_kept: [null, 0.4845]
    change: [0.1185, null]
    lateral_share: [0.138, 0.4555]
    stop_force: [166.87, 258.255]
    onset_cos: [null, 0.987]
    turn_cos: [0.9624999999999999, null]
  votes: {still: 1000}
  support: 13
- if:
    probe_kept: [null, 0.4845]
    change: [0.1185, null]
    lateral_share: [0.138, 0.4555]
    stop_force: [258.255, null]
    onset_cos: [null, 0.987]
    turn_cos: [0.9624999999999999, null]
  votes: {moving: 929, still: 71}
  support: 14
- if:
    probe_kept: [null, 0.4845]
    change: [0.1185, null]
    lateral_share: [0.138, 0.4555]
    stop_force: [166.87, 550.74]
    onset_cos: [0.987, null]
  votes: {still: 1000}
  support: 28
- if:
    probe_kept: [null, 0.4845]
    change: [0.1185, null]
    lateral_share: [0.138, 0.4555]
    stop_force: [550.74, null]
    onset_cos: [0.987, null]
  votes: {moving: 1000}
  support: 2
- if:
    probe_kept: [null, 0.4845]
    change: [0.1185, 0.2625]
    lateral_share: [0.4555, null]
    probe_first: [null, 130.66]
    trend: [null, 0.154]
  votes: {moving: 1000}
  support: 16
- if:
    probe_kept: [null, 0.4845]
    change: [0.1185, 0.2625]
    lateral_share: [0.4555, null]
    probe_first: [null, 130.66]
    trend: [0.154, null]
  votes: {moving: 417, still: 583}
  support: 12
- if:
    probe_kept: [null, 0.4845]
    change: [0.1185, 0.2625]
    lateral_share: [0.4555, null]
    probe_first: [130.66, null]
  votes: {moving: 1000}
  support: 36
- if:
    probe_kept: [null, 0.4845]
    change: [0.2625, null]
    lateral_share: [0.4555, null]
  votes: {moving: 1000}
  support: 199
- if:
    probe_kept: [0.4845, null]
    peak_cos: [null, -0.9804999999999999]
    turn_cos: [null, 0.8919999999999999]
  votes: {moving: 1000}
  support: 1
- if:
    probe_kept: [0.4845, null]
    peak_cos: [null, -0.9804999999999999]
    turn_cos: [0.8919999999999999, null]
  votes: {still: 1000}
  support: 14
- if:
    probe_kept: [0.4845, null]
    peak_cos: [-0.9804999999999999, null]
    push_kept: [null, 0.9435]
    lateral_share: [null, 0.1755]
    probe_first: [null, 33.489999999999995]
  votes: {still: 1000}
  support: 8
- if:
    probe_kept: [0.4845, null]
    peak_cos: [-0.9804999999999999, null]
    push_kept: [null, 0.9435]
    lateral_share: [0.1755, 0.9325]
    probe_first: [null, 17.990000000000002]
  votes: {moving: 400, still: 600}
  support: 5
- if:
    probe_kept: [0.4845, null]
    peak_cos: [-0.9804999999999999, null]
    push_kept: [null, 0.9435]
    lateral_share: [0.1755, 0.9325]
    probe_first: [17.990000000000002, 33.489999999999995]
  votes: {moving: 1000}
  support: 20
- if:
    probe_kept: [0.4845, null]
    peak_cos: [-0.9804999999999999, null]
    push_kept: [null, 0.9435]
    lateral_share: [null, 0.1155]
    probe_first: [33.489999999999995, 460.625]
  votes: {moving: 500, still: 500}
  support: 2
- if:
    probe_kept: [0.4845, null]
    peak_cos: [-0.9804999999999999, null]
    push_kept: [null, 0.9435]
    lateral_share: [0.1155, 0.9325]
    probe_first: [33.489999999999995, 460.625]
  votes: {moving: 1000}
  support: 91
- if:
    probe_kept: [0.4845, null]
    peak_cos: [-0.9804999999999999, null]
    push_kept: [null, 0.9435]
    lateral_share: [null, 0.9325]
    probe_first: [460.625, null]
  votes: {still: 1000}
  support: 1
- if:
    probe_kept: [0.4845, null]
    peak_cos: [-0.9804999999999999, null]
    push_kept: [null, 0.9435]
    lateral_share: [0.9325, null]
  votes: {still: 1000}
  support: 8
- if:
    probe_kept: [0.4845, null]
    peak_cos: [-0.9804999999999999, null]
    push_kept: [0.9435, null]
    force: [null, 137.785]
    probe_mid: [null, 2.364]
  votes: {moving: 1000}
  support: 306
- if:
    probe_kept: [0.4845, null]
    peak_cos: [-0.9804999999999999, -0.4435]
    push_kept: [0.9435, null]
    force: [null, 137.785]
    probe_mid: [2.364, null]
  votes: {still: 1000}
  support: 1
- if:
    probe_kept: [0.4845, null]
    peak_cos: [-0.4435, null]
    push_kept: [0.9435, null]
    force: [null, 137.785]
    probe_mid: [2.364, null]
  votes: {moving: 1000}
  support: 5
- if:
    probe_kept: [0.4845, null]
    peak_cos: [-0.9804999999999999, null]
    push_kept: [0.9435, null]
    force: [137.785, null]
    probe_first: [null, 161.185]
  votes: {still: 1000}
  support: 5
- if:
    probe_kept: [0.4845, null]
    peak_cos: [-0.9804999999999999, null]
    push_kept: [0.9435, null]
    force: [137.785, null]
    probe_first: [161.185, null]
    probe_mid: [null, 1.0145]
  votes: {moving: 988, still: 12}
  support: 81
- if:
    probe_kept: [0.4845, null]
    peak_cos: [-0.9804999999999999, 0.7384999999999999]
    push_kept: [0.9435, null]
    force: [137.785, null]
    probe_first: [161.185, null]
    probe_mid: [1.0145, null]
  votes: {moving: 1000}
  support: 11
- if:
    probe_kept: [0.4845, null]
    peak_cos: [0.7384999999999999, null]
    push_kept: [0.9435, null]
    force: [137.785, null]
    probe_first: [161.185, null]
    probe_mid: [1.0145, null]
    axis_cos: [null, 0.7955000000000001]
  votes: {still: 1000}
  support: 6
- if:
    probe_kept: [0.4845, null]
    peak_cos: [0.7384999999999999, null]
    push_kept: [0.9435, null]
    force: [137.785, null]
    probe_first: [161.185, null]
    probe_mid: [1.0145, null]
    axis_cos: [0.7955000000000001, null]
  votes: {moving: 800, still: 200}
  support: 5
- if:
    axis_cos: [null, 0.9764999999999999]
    probe_first: [null, 76.705]
    stop_force: [null, 87.68]
    probe_hold: [null, 3.9305]
    force: [null, 22.64]
    operation: [null, 1.5]
    push_kept: [null, 0.1385]
  votes: {moving: 1000}
  support: 17
- if:
    axis_cos: [null, 0.9764999999999999]
    probe_first: [null, 76.705]
    stop_force: [null, 87.68]
    probe_hold: [null, 3.9305]
    force: [null, 22.64]
    operation: [null, 1.5]
    push_kept: [0.1385, null]
    onset_cos: [null, -0.16849999999999998]
  votes: {moving: 909, still: 91}
  support: 11
- if:
    axis_cos: [null, 0.9764999999999999]
    probe_first: [null, 76.705]
    stop_force: [null, 87.68]
    probe_hold: [null, 3.9305]
    force: [null, 22.64]
    operation: [null, 1.5]
    push_kept: [0.1385, null]
    onset_cos: [-0.16849999999999998, null]
    peak_cos: [null, 0.36050000000000004]
  votes: {moving: 1000}
  support: 9
- if:
    axis_cos: [null, 0.9764999999999999]
    probe_first: [null, 76.705]
    stop_force: [null, 87.68]
    probe_hold: [null, 3.9305]
    force: [null, 22.64]
    operation: [null, 1.5]
    push_kept: [0.1385, null]
    onset_cos: [-0.16849999999999998, null]
    peak_cos: [0.36050000000000004, null]
    trend: [null, 0.47950000000000004]
  votes: {still: 1000}
  support: 23
- if:
    axis_cos: [null, 0.9764999999999999]
    probe_first: [null, 76.705]
    stop_force: [null, 87.68]
    probe_hold: [null, 3.9305]
    force: [null, 22.64]
    operation: [null, 1.5]
    push_kept: [0.1385, null]
    onset_cos: [-0.16849999999999998, null]
    peak_cos: [0.36050000000000004, null]
    trend: [0.47950000000000004, null]
  votes: {moving: 1000}
  support: 2
- if:
    axis_cos: [null, 0.9764999999999999]
    probe_first: [null, 76.705]
    stop_force: [null, 87.68]
    probe_hold: [null, 3.9305]
    force: [null, 22.64]
    operation: [1.5, null]
  votes: {moving: 1000}
  support: 58
- if:
    axis_cos: [null, 0.9764999999999999]
    probe_first: [null, 76.705]
    stop_force: [null, 87.68]
    probe_hold: [null, 3.9305]
    force: [22.64, null]
    lateral_share: [null, 0.133]
  votes: {still: 1000}
  support: 1
- if:
    axis_cos: [null, 0.9764999999999999]
    probe_first: [null, 76.705]
    stop_force: [null, 87.68]
    probe_hold: [null, 3.9305]
    force: [22.64, null]
    lateral_share: [0.133, 0.762]
  votes: {moving: 974, still: 26}
  support: 192
- if:
    axis_cos: [null, 0.9764999999999999]
    probe_first: [null, 76.705]
    stop_force: [null, 87.68]
    probe_hold: [null, 3.9305]
    force: [22.64, null]
    lateral_share: [0.762, null]
  votes: {moving: 1000}
  support: 197
- if:
    axis_cos: [null, 0.9764999999999999]
    probe_first: [null, 76.705]
    stop_force: [null, 87.68]
    probe_hold: [3.9305, null]
  votes: {still: 1000}
  support: 7
- if:
    axis_cos: [null, 0.9764999999999999]
    probe_first: [null, 1.995]
    stop_force: [87.68, null]
    peak_cos: [null, 0.6685000000000001]
    force: [null, 9.495]
  votes: {moving: 1000}
  support: 4
- if:
    axis_cos: [null, 0.9764999999999999]
    probe_first: [1.995, 6.615]
    stop_force: [87.68, null]
    peak_cos: [null, 0.6685000000000001]
    force: [null, 9.495]
  votes: {still: 1000}
  support: 13
- if:
    axis_cos: [null, 0.9764999999999999]
    probe_first: [6.615, 76.705]
    stop_force: [87.68, null]
    peak_cos: [null, 0.6685000000000001]
    force: [null, 9.495]
  votes: {moving: 1000}
  support: 3
- if:
    axis_cos: [null, 0.9764999999999999]
    probe_first: [null, 76.705]
    stop_force: [87.68, null]
    peak_cos: [null, 0.6685000000000001]
    force: [9.495, null]
  votes: {moving: 1000}
  support: 80
- if:
    axis_cos: [null, 0.9764999999999999]
    probe_first: [null, 76.705]
    stop_force: [87.68, null]
    peak_cos: [0.6685000000000001, null]
    rise: [null, 142.995]
    lateral_share: [null, 0.271]
    push_kept: [null, 0.6955]
  votes: {moving: 1000}
  support: 7
- if:
    axis_cos: [null, 0.9764999999999999]
    probe_first: [null, 76.705]
    stop_force: [87.68, null]
    peak_cos: [0.6685000000000001, null]
    rise: [null, 142.995]
    lateral_share: [null, 0.271]
    push_kept: [0.6955, null]
  votes: {still: 1000}
  support: 1
- if:
    axis_cos: [null, 0.9764999999999999]
    probe_first: [null, 76.705]
    stop_force: [87.68, null]
    peak_cos: [0.6685000000000001, null]
    rise: [null, 142.995]
    lateral_share: [0.271, null]
    turn_cos: [null, 0.9544999999999999]
  votes: {moving: 1000}
  support: 5
- if:
    axis_cos: [null, 0.9764999999999999]
    probe_first: [null, 76.705]
    stop_force: [87.68, null]
    peak_cos: [0.6685000000000001, null]
    rise: [null, 142.995]
    lateral_share: [0.271, null]
    turn_cos: [0.9544999999999999, null]
    probe_follow: [null, 0.8220000000000001]
  votes: {still: 1000}
  support: 34
- if:
    axis_cos: [null, 0.9764999999999999]
    probe_first: [null, 76.705]
    stop_force: [87.68, null]
    peak_cos: [0.6685000000000001, null]
    rise: [null, 142.995]
    lateral_share: [0.271, null]
    turn_cos: [0.9544999999999999, null]
    probe_follow: [0.8220000000000001, null]
  votes: {moving: 1000}
  support: 1
- if:
    axis_cos: [null, 0.9764999999999999]
    probe_first: [null, 76.705]
    stop_force: [87.68, null]
    peak_cos: [0.6685000000000001, null]
    rise: [142.995, null]
  votes: {moving: 1000}
  support: 17
- if:
    axis_cos: [null, -0.986]
    probe_first: [76.705, null]
    peak_cos: [null, 0.5645]
  votes: {still: 1000}
  support: 10
- if:
    axis_cos: [-0.986, 0.9764999999999999]
    probe_first: [76.705, null]
    peak_cos: [null, 0.5645]
  votes: {moving: 996, still: 4}
  support: 254
- if:
    axis_cos: [null, 0.9764999999999999]
    probe_first: [76.705, 106.505]
    peak_cos: [0.5645, null]
    trend: [null, 0.226]
    change: [null, 0.151]
    rise: [null, 41.36]
  votes: {moving: 1000}
  support: 20
- if:
    axis_cos: [null, 0.9764999999999999]
    probe_first: [106.505, null]
    peak_cos: [0.5645, null]
    trend: [null, 0.226]
    change: [null, 0.151]
    rise: [null, 41.36]
    stop_force: [null, 473.62]
  votes: {still: 1000}
  support: 11
- if:
    axis_cos: [null, 0.9764999999999999]
    probe_first: [106.505, null]
    peak_cos: [0.5645, null]
    trend: [null, 0.226]
    change: [null, 0.151]
    rise: [null, 41.36]
    stop_force: [473.62, null]
  votes: {moving: 500, still: 500}
  support: 4
- if:
    axis_cos: [null, 0.9764999999999999]
    probe_first: [76.705, null]
    peak_cos: [0.5645, null]
    trend: [null, 0.226]
    change: [null, 0.151]
    rise: [41.36, null]
    probe_follow: [null, 0.222]
  votes: {moving: 1000}
  support: 7
- if:
    axis_cos: [null, 0.9764999999999999]
    probe_first: [76.705, null]
    peak_cos: [0.5645, null]
    trend: [null, 0.226]
    change: [null, 0.151]
    rise: [41.36, null]
    probe_follow: [0.222, null]
    probe_hold: [null, 0.5640000000000001]
    push_kept: [null, 0.375]
  votes: {moving: 1000}
  support: 3
- if:
    axis_cos: [null, 0.9764999999999999]
    probe_first: [76.705, 263.19500000000005]
    peak_cos: [0.5645, null]
    trend: [null, 0.226]
    change: [null, 0.151]
    rise: [41.36, null]
    probe_follow: [0.222, null]
    probe_hold: [null, 0.5640000000000001]
    push_kept: [0.375, null]
  votes: {still: 1000}
  support: 105
- if:
    axis_cos: [null, 0.9764999999999999]
    probe_first: [263.19500000000005, null]
    peak_cos: [0.5645, 0.9410000000000001]
    trend: [null, 0.226]
    change: [null, 0.151]
    rise: [41.36, 256.45500000000004]
    probe_follow: [0.222, null]
    probe_hold: [null, 0.5640000000000001]
    push_kept: [0.375, 1.0114999999999998]
  votes: {moving: 1000}
  support: 4
- if:
    axis_cos: [null, 0.9764999999999999]
    probe_first: [263.19500000000005, null]
    peak_cos: [0.9410000000000001, null]
    trend: [null, 0.226]
    change: [null, 0.151]
    rise: [41.36, 256.45500000000004]
    probe_follow: [0.222, null]
    probe_hold: [null, 0.5640000000000001]
    push_kept: [0.375, 0.982]
  votes: {still: 1000}
  support: 5
- if:
    axis_cos: [null, 0.9764999999999999]
    probe_first: [263.19500000000005, null]
    peak_cos: [0.9410000000000001, null]
    trend: [null, 0.226]
    change: [null, 0.151]
    rise: [41.36, 256.45500000000004]
    probe_follow: [0.222, null]
    probe_hold: [null, 0.5640000000000001]
    push_kept: [0.982, 1.0114999999999998]
  votes: {moving: 1000}
  support: 1
- if:
    axis_cos: [null, 0.9764999999999999]
    probe_first: [263.19500000000005, null]
    peak_cos: [0.5645, null]
    trend: [null, 0.226]
    change: [null, 0.151]
    rise: [41.36, 256.45500000000004]
    probe_follow: [0.222, null]
    probe_hold: [null, 0.5640000000000001]
    push_kept: [1.0114999999999998, null]
  votes: {still: 1000}
  support: 13
- if:
    axis_cos: [null, 0.9764999999999999]
    probe_first: [263.19500000000005, null]
    peak_cos: [0.5645, null]
    trend: [null, 0.226]
    change: [null, 0.151]
    rise: [256.45500000000004, null]
    probe_follow: [0.222, null]
    probe_hold: [null, 0.5640000000000001]
    push_kept: [0.375, null]
  votes: {still: 1000}
  support: 27
- if:
    axis_cos: [null, 0.9764999999999999]
    probe_first: [76.705, null]
    peak_cos: [0.5645, null]
    trend: [null, 0.226]
    change: [null, 0.151]
    rise: [41.36, null]
    probe_follow: [0.222, null]
    probe_hold: [0.5640000000000001, null]
    probe_mid: [null, 0.9955]
    lateral_share: [null, 0.815]
  votes: {moving: 1000}
  support: 11
- if:
    axis_cos: [null, 0.9764999999999999]
    probe_first: [76.705, null]
    peak_cos: [0.5645, null]
    trend: [null, 0.226]
    change: [null, 0.151]
    rise: [41.36, null]
    probe_follow: [0.222, null]
    probe_hold: [0.5640000000000001, null]
    probe_mid: [null, 0.9955]
    lateral_share: [0.815, null]
  votes: {still: 1000}
  support: 3
- if:
    axis_cos: [null, 0.9764999999999999]
    probe_first: [76.705, null]
    peak_cos: [0.5645, null]
    trend: [null, 0.226]
    change: [null, 0.151]
    rise: [41.36, null]
    probe_follow: [0.222, null]
    probe_hold: [0.5640000000000001, null]
    probe_mid: [0.9955, null]
  votes: {moving: 200, still: 800}
  support: 5
- if:
    axis_cos: [null, 0.9764999999999999]
    probe_first: [76.705, 357.395]
    peak_cos: [0.5645, null]
    trend: [null, 0.226]
    change: [0.151, null]
  votes: {moving: 1000}
  support: 15
- if:
    axis_cos: [null, 0.9764999999999999]
    probe_first: [357.395, null]
    peak_cos: [0.5645, null]
    trend: [null, 0.226]
    change: [0.151, null]
  votes: {still: 1000}
  support: 1
- if:
    axis_cos: [null, 0.9764999999999999]
    probe_first: [76.705, null]
    peak_cos: [0.5645, null]
    trend: [0.226, null]
    probe_kept: [null, 0.112]
    turn_cos: [null, 0.9904999999999999]
  votes: {moving: 1000}
  support: 14
- if:
    axis_cos: [null, 0.9764999999999999]
    probe_first: [76.705, null]
    peak_cos: [0.5645, null]
    trend: [0.226, null]
    probe_kept: [0.112, 0.482]
    turn_cos: [null, 0.9904999999999999]
  votes: {still: 1000}
  support: 5
- if:
    axis_cos: [null, 0.9764999999999999]
    probe_first: [76.705, null]
    peak_cos: [0.5645, null]
    trend: [0.226, null]
    probe_kept: [null, 0.482]
    turn_cos: [0.9904999999999999, null]
  votes: {still: 1000}
  support: 7
- if:
    axis_cos: [null, 0.9764999999999999]
    probe_first: [76.705, null]
    peak_cos: [0.5645, null]
    trend: [0.226, null]
    probe_kept: [0.482, null]
  votes: {moving: 1000}
  support: 19
- if:
    axis_cos: [0.9764999999999999, null]
    onset_cos: [null, 0.9844999999999999]
    change: [null, 0.0325]
  votes: {still: 1000}
  support: 16
- if:
    axis_cos: [0.9764999999999999, null]
    onset_cos: [null, 0.9844999999999999]
    change: [0.0325, null]
    turn_cos: [null, 0.9644999999999999]
  votes: {moving: 1000}
  support: 15
- if:
    axis_cos: [0.9764999999999999, null]
    onset_cos: [null, 0.9844999999999999]
    change: [0.0325, null]
    turn_cos: [0.9644999999999999, null]
    probe_hold: [null, 0.2625]
    peak_cos: [null, 0.6625]
  votes: {moving: 1000}
  support: 6
- if:
    axis_cos: [0.9764999999999999, null]
    onset_cos: [null, 0.9844999999999999]
    change: [0.0325, null]
    turn_cos: [0.9644999999999999, null]
    probe_hold: [null, 0.2625]
    peak_cos: [0.6625, null]
    rise: [null, 103.88]
  votes: {moving: 56, still: 944}
  support: 18
- if:
    axis_cos: [0.9764999999999999, null]
    onset_cos: [null, 0.9844999999999999]
    change: [0.0325, null]
    turn_cos: [0.9644999999999999, null]
    probe_hold: [null, 0.2625]
    peak_cos: [0.6625, null]
    rise: [103.88, null]
  votes: {moving: 583, still: 417}
  support: 12
- if:
    axis_cos: [0.9764999999999999, null]
    onset_cos: [null, 0.9844999999999999]
    change: [0.0325, null]
    turn_cos: [0.9644999999999999, null]
    probe_hold: [0.2625, null]
  votes: {moving: 1000}
  support: 8
- if:
    axis_cos: [0.9764999999999999, null]
    onset_cos: [0.9844999999999999, 0.9984999999999999]
    force: [null, 336.005]
  votes: {still: 1000}
  support: 140
- if:
    axis_cos: [0.9764999999999999, null]
    onset_cos: [0.9844999999999999, 0.9984999999999999]
    force: [336.005, null]
    probe_follow: [null, 0.804]
    change: [null, 0.0785]
  votes: {still: 1000}
  support: 57
- if:
    axis_cos: [0.9764999999999999, null]
    onset_cos: [0.9844999999999999, 0.9984999999999999]
    force: [336.005, null]
    probe_follow: [null, 0.804]
    change: [0.0785, null]
    turn_cos: [null, 0.981]
    push_kept: [null, 0.4445]
  votes: {still: 1000}
  support: 1
- if:
    axis_cos: [0.9764999999999999, null]
    onset_cos: [0.9844999999999999, 0.9984999999999999]
    force: [336.005, null]
    probe_follow: [null, 0.804]
    change: [0.0785, null]
    turn_cos: [null, 0.981]
    push_kept: [0.4445, null]
  votes: {moving: 1000}
  support: 6
- if:
    axis_cos: [0.9764999999999999, null]
    onset_cos: [0.9844999999999999, 0.9984999999999999]
    force: [336.005, null]
    probe_follow: [null, 0.804]
    change: [0.0785, null]
    turn_cos: [0.981, null]
  votes: {still: 1000}
  support: 2
- if:
    axis_cos: [0.9764999999999999, null]
    onset_cos: [0.9844999999999999, 0.9984999999999999]
    force: [336.005, null]
    probe_follow: [0.804, null]
  votes: {moving: 1000}
  support: 3
- if:
    axis_cos: [0.9764999999999999, null]
    onset_cos: [0.9984999999999999, null]
  votes: {still: 1000}
  support: 261
- if:
    change: [null, 0.206]
    rise: [null, 23.8]
    probe_kept: [null, 0.692]
    onset_cos: [null, 0.3825]
    force: [null, 33.41]
    stop_force: [null, 83.825]
    axis_cos: [null, -0.009000000000000008]
  votes: {moving: 1000}
  support: 43
- if:
    change: [null, 0.206]
    rise: [null, 23.8]
    probe_kept: [null, 0.692]
    onset_cos: [null, 0.3825]
    force: [null, 33.41]
    stop_force: [null, 83.825]
    axis_cos: [-0.009000000000000008, null]
  votes: {moving: 250, still: 750}
  support: 4
- if:
    change: [null, 0.206]
    rise: [null, 23.8]
    probe_kept: [null, 0.692]
    onset_cos: [null, 0.3825]
    force: [null, 33.41]
    stop_force: [83.825, null]
    probe_first: [null, 2.09]
  votes: {moving: 1000}
  support: 1
- if:
    change: [null, 0.206]
    rise: [null, 23.8]
    probe_kept: [null, 0.692]
    onset_cos: [null, 0.3825]
    force: [null, 33.41]
    stop_force: [83.825, null]
    probe_first: [2.09, null]
  votes: {still: 1000}
  support: 10
- if:
    change: [null, 0.206]
    rise: [null, 23.8]
    probe_kept: [null, 0.692]
    onset_cos: [null, 0.3825]
    force: [33.41, null]
  votes: {moving: 1000}
  support: 34
- if:
    change: [null, 0.206]
    rise: [null, 23.8]
    probe_kept: [null, 0.692]
    onset_cos: [0.3825, null]
    axis_cos: [null, 0.987]
    probe_hold: [null, 0.040999999999999995]
    stop_force: [null, 23.4]
  votes: {still: 1000}
  support: 1
- if:
    change: [null, 0.206]
    rise: [null, 23.8]
    probe_kept: [null, 0.692]
    onset_cos: [0.3825, null]
    axis_cos: [null, 0.987]
    probe_hold: [null, 0.040999999999999995]
    stop_force: [23.4, null]
  votes: {moving: 1000}
  support: 16
- if:
    change: [null, 0.206]
    rise: [null, 23.8]
    probe_kept: [null, 0.692]
    onset_cos: [0.3825, null]
    axis_cos: [null, 0.987]
    probe_hold: [0.040999999999999995, null]
  votes: {moving: 222, still: 778}
  support: 18
- if:
    change: [null, 0.206]
    rise: [null, 23.8]
    probe_kept: [null, 0.692]
    onset_cos: [0.3825, null]
    axis_cos: [0.987, null]
  votes: {still: 1000}
  support: 13
- if:
    change: [null, 0.206]
    rise: [null, 23.8]
    probe_kept: [0.692, 2.5540000000000003]
    axis_cos: [null, -0.988]
  votes: {still: 1000}
  support: 9
- if:
    change: [null, 0.206]
    rise: [null, 23.8]
    probe_kept: [0.692, 2.5540000000000003]
    axis_cos: [-0.988, null]
    peak_cos: [null, 0.43700000000000006]
  votes: {moving: 1000}
  support: 161
- if:
    change: [null, 0.206]
    rise: [null, 23.8]
    probe_kept: [0.692, 2.5540000000000003]
    axis_cos: [-0.988, null]
    peak_cos: [0.43700000000000006, null]
    force: [null, 140.08499999999998]
    stop_force: [null, 16.615000000000002]
  votes: {still: 1000}
  support: 1
- if:
    change: [null, 0.206]
    rise: [null, 23.8]
    probe_kept: [0.692, 2.5540000000000003]
    axis_cos: [-0.988, null]
    peak_cos: [0.43700000000000006, null]
    force: [null, 140.08499999999998]
    stop_force: [16.615000000000002, null]
  votes: {moving: 1000}
  support: 69
- if:
    change: [null, 0.206]
    rise: [null, 23.8]
    probe_kept: [0.692, 2.5540000000000003]
    axis_cos: [-0.988, null]
    peak_cos: [0.43700000000000006, null]
    force: [140.08499999999998, null]
  votes: {still: 1000}
  support: 8
- if:
    change: [null, 0.206]
    rise: [null, 23.8]
    probe_kept: [2.5540000000000003, null]
  votes: {still: 1000}
  support: 9
- if:
    change: [null, 0.206]
    rise: [23.8, null]
    probe_kept: [null, 0.3825]
    onset_cos: [null, 0.6085]
    axis_cos: [null, 0.9695]
    peak_cos: [null, 0.891]
  votes: {moving: 1000}
  support: 50
- if:
    change: [null, 0.206]
    rise: [23.8, null]
    probe_kept: [null, 0.3825]
    onset_cos: [null, 0.6085]
    axis_cos: [null, 0.9695]
    peak_cos: [0.891, null]
    probe_first: [null, 445.38]
  votes: {moving: 1000}
  support: 4
- if:
    change: [null, 0.206]
    rise: [23.8, null]
    probe_kept: [null, 0.3825]
    onset_cos: [null, 0.6085]
    axis_cos: [null, 0.9695]
    peak_cos: [0.891, null]
    probe_first: [445.38, null]
  votes: {still: 1000}
  support: 2
- if:
    change: [null, 0.122]
    rise: [23.8, null]
    probe_kept: [null, 0.3825]
    onset_cos: [null, 0.6085]
    axis_cos: [0.9695, null]
  votes: {still: 1000}
  support: 16
- if:
    change: [0.122, 0.206]
    rise: [23.8, null]
    probe_kept: [null, 0.3825]
    onset_cos: [null, 0.6085]
    axis_cos: [0.9695, null]
  votes: {moving: 1000}
  support: 6
- if:
    change: [null, 0.206]
    rise: [23.8, null]
    probe_kept: [null, 0.3825]
    onset_cos: [0.6085, null]
    lateral_share: [null, 0.0925]
    probe_first: [null, 683.52]
    force: [null, 116.22]
    stop_force: [null, 155.17000000000002]
  votes: {still: 1000}
  support: 30
- if:
    change: [null, 0.206]
    rise: [23.8, null]
    probe_kept: [null, 0.3825]
    onset_cos: [0.6085, null]
    lateral_share: [null, 0.0925]
    probe_first: [null, 683.52]
    force: [null, 116.22]
    stop_force: [155.17000000000002, null]
  votes: {moving: 1000}
  support: 1
- if:
    change: [null, 0.206]
    rise: [23.8, null]
    probe_kept: [null, 0.3825]
    onset_cos: [0.6085, null]
    lateral_share: [null, 0.0925]
    probe_first: [null, 683.52]
    force: [116.22, null]
  votes: {still: 1000}
  support: 227
- if:
    change: [null, 0.206]
    rise: [23.8, null]
    probe_kept: [null, 0.3825]
    onset_cos: [0.6085, null]
    lateral_share: [null, 0.0925]
    probe_first: [683.52, null]
  votes: {moving: 800, still: 200}
  support: 5
- if:
    change: [null, 0.07]
    rise: [23.8, null]
    probe_kept: [null, 0.3825]
    onset_cos: [0.6085, null]
    lateral_share: [0.0925, 0.319]
    probe_peak: [null, 1.1275]
    stop_force: [null, 131.99]
    probe_mid: [null, 0.0535]
  votes: {still: 1000}
  support: 2
- if:
    change: [null, 0.07]
    rise: [23.8, null]
    probe_kept: [null, 0.3825]
    onset_cos: [0.6085, null]
    lateral_share: [0.0925, 0.319]
    probe_peak: [null, 1.1275]
    stop_force: [null, 131.99]
    probe_mid: [0.0535, null]
  votes: {moving: 1000}
  support: 4
- if:
    change: [null, 0.07]
    rise: [23.8, null]
    probe_kept: [null, 0.3825]
    onset_cos: [0.6085, null]
    lateral_share: [0.319, null]
    probe_peak: [null, 1.1275]
    stop_force: [null, 131.99]
  votes: {still: 1000}
  support: 19
- if:
    change: [null, 0.07]
    rise: [23.8, null]
    probe_kept: [null, 0.3825]
    onset_cos: [0.6085, null]
    lateral_share: [0.0925, null]
    probe_peak: [null, 1.1275]
    stop_force: [131.99, null]
    probe_first: [null, 495.95000000000005]
  votes: {still: 1000}
  support: 118
- if:
    change: [null, 0.07]
    rise: [23.8, null]
    probe_kept: [null, 0.3825]
    onset_cos: [0.6085, null]
    lateral_share: [0.0925, null]
    probe_peak: [null, 1.1275]
    stop_force: [131.99, 522.59]
    probe_first: [495.95000000000005, null]
  votes: {moving: 500, still: 500}
  support: 4
- if:
    change: [null, 0.07]
    rise: [23.8, null]
    probe_kept: [null, 0.3825]
    onset_cos: [0.6085, null]
    lateral_share: [0.0925, null]
    probe_peak: [null, 1.1275]
    stop_force: [522.59, null]
    probe_first: [495.95000000000005, null]
  votes: {still: 1000}
  support: 42
- if:
    change: [0.07, 0.206]
    rise: [23.8, null]
    probe_kept: [null, 0.3825]
    onset_cos: [0.6085, null]
    lateral_share: [0.0925, null]
    probe_peak: [null, 1.1275]
    force: [null, 491.275]
    stop_force: [null, 152.22500000000002]
    probe_hold: [null, 0.053]
  votes: {moving: 769, still: 231}
  support: 13
- if:
    change: [0.07, 0.206]
    rise: [23.8, null]
    probe_kept: [null, 0.3825]
    onset_cos: [0.6085, null]
    lateral_share: [0.0925, null]
    probe_peak: [null, 1.1275]
    force: [null, 491.275]
    stop_force: [null, 152.22500000000002]
    probe_hold: [0.053, null]
  votes: {still: 1000}
  support: 8
- if:
    change: [0.07, 0.206]
    rise: [23.8, null]
    probe_kept: [null, 0.3825]
    onset_cos: [0.6085, null]
    lateral_share: [0.0925, null]
    probe_peak: [null, 1.1275]
    force: [null, 363.16499999999996]
    stop_force: [152.22500000000002, null]
    probe_first: [null, 292.57000000000005]
    axis_cos: [null, 0.6865]
  votes: {moving: 200, still: 800}
  support: 5
- if:
    change: [0.07, 0.206]
    rise: [23.8, null]
    probe_kept: [null, 0.3825]
    onset_cos: [0.6085, null]
    lateral_share: [0.0925, null]
    probe_peak: [null, 1.1275]
    force: [null, 363.16499999999996]
    stop_force: [152.22500000000002, null]
    probe_first: [null, 292.57000000000005]
    axis_cos: [0.6865, null]
  votes: {still: 1000}
  support: 72
- if:
    change: [0.07, 0.206]
    rise: [23.8, null]
    probe_kept: [null, 0.3825]
    onset_cos: [0.6085, null]
    lateral_share: [0.0925, null]
    probe_peak: [null, 1.1275]
    force: [363.16499999999996, 491.275]
    stop_force: [152.22500000000002, null]
    probe_first: [null, 292.57000000000005]
    turn_cos: [null, 0.987]
  votes: {still: 1000}
  support: 6
- if:
    change: [0.07, 0.206]
    rise: [23.8, null]
    probe_kept: [null, 0.3825]
    onset_cos: [0.6085, null]
    lateral_share: [0.0925, null]
    probe_peak: [null, 1.1275]
    force: [363.16499999999996, 491.275]
    stop_force: [152.22500000000002, null]
    probe_first: [null, 292.57000000000005]
    turn_cos: [0.987, null]
  votes: {moving: 667, still: 333}
  support: 3
- if:
    change: [0.07, 0.086]
    rise: [23.8, null]
    probe_kept: [null, 0.3825]
    onset_cos: [0.6085, null]
    lateral_share: [0.0925, null]
    probe_peak: [null, 1.1275]
    force: [null, 491.275]
    stop_force: [152.22500000000002, null]
    probe_first: [292.57000000000005, null]
  votes: {moving: 1000}
  support: 2
- if:
    change: [0.086, 0.206]
    rise: [23.8, null]
    probe_kept: [null, 0.3825]
    onset_cos: [0.6085, 0.9875]
    lateral_share: [0.0925, null]
    probe_peak: [null, 1.1275]
    force: [null, 491.275]
    stop_force: [152.22500000000002, null]
    probe_first: [292.57000000000005, null]
  votes: {moving: 1000}
  support: 1
- if:
    change: [0.086, 0.206]
    rise: [23.8, null]
    probe_kept: [null, 0.3825]
    onset_cos: [0.9875, null]
    lateral_share: [0.0925, null]
    probe_peak: [null, 1.1275]
    force: [null, 491.275]
    stop_force: [152.22500000000002, null]
    probe_first: [292.57000000000005, null]
  votes: {still: 1000}
  support: 6
- if:
    change: [0.07, 0.206]
    rise: [23.8, null]
    probe_kept: [null, 0.3825]
    onset_cos: [0.6085, 0.999]
    lateral_share: [0.0925, null]
    probe_peak: [null, 1.1275]
    force: [491.275, null]
    stop_force: [null, 850.8199999999999]
  votes: {moving: 1000}
  support: 15
- if:
    change: [0.07, 0.206]
    rise: [23.8, null]
    probe_kept: [null, 0.3825]
    onset_cos: [0.999, null]
    lateral_share: [0.0925, null]
    probe_peak: [null, 1.1275]
    force: [491.275, null]
    stop_force: [null, 850.8199999999999]
  votes: {still: 1000}
  support: 3
- if:
    change: [0.07, 0.206]
    rise: [23.8, null]
    probe_kept: [null, 0.3825]
    onset_cos: [0.6085, null]
    lateral_share: [0.0925, null]
    probe_peak: [null, 1.1275]
    force: [491.275, null]
    stop_force: [850.8199999999999, null]
  votes: {still: 1000}
  support: 3
- if:
    change: [null, 0.101]
    rise: [23.8, null]
    probe_kept: [null, 0.3825]
    onset_cos: [0.6085, null]
    lateral_share: [0.0925, null]
    probe_peak: [1.1275, null]
    probe_hold: [null, 0.3705]
    peak_cos: [null, 0.9964999999999999]
    axis_cos: [null, 0.7384999999999999]
  votes: {still: 1000}
  support: 2
- if:
    change: [0.101, 0.206]
    rise: [23.8, null]
    probe_kept: [null, 0.3825]
    onset_cos: [0.6085, null]
    lateral_share: [0.0925, null]
    probe_peak: [1.1275, null]
    probe_hold: [null, 0.3705]
    peak_cos: [null, 0.9964999999999999]
    axis_cos: [null, 0.7384999999999999]
  votes: {moving: 1000}
  support: 11
- if:
    change: [null, 0.1175]
    rise: [23.8, null]
    probe_kept: [null, 0.3825]
    onset_cos: [0.6085, null]
    lateral_share: [0.0925, null]
    probe_peak: [1.1275, null]
    probe_hold: [null, 0.016]
    peak_cos: [null, 0.9964999999999999]
    axis_cos: [0.7384999999999999, null]
    turn_cos: [null, 0.9984999999999999]
    stop_force: [null, 770.435]
  votes: {still: 1000}
  support: 4
- if:
    change: [null, 0.1175]
    rise: [23.8, null]
    probe_kept: [null, 0.3825]
    onset_cos: [0.6085, null]
    lateral_share: [0.0925, null]
    probe_peak: [1.1275, null]
    probe_hold: [null, 0.016]
    peak_cos: [null, 0.9964999999999999]
    axis_cos: [0.7384999999999999, null]
    turn_cos: [null, 0.9984999999999999]
    stop_force: [770.435, null]
  votes: {moving: 1000}
  support: 2
- if:
    change: [null, 0.1175]
    rise: [23.8, null]
    probe_kept: [null, 0.3825]
    onset_cos: [0.6085, null]
    lateral_share: [0.0925, null]
    probe_peak: [1.1275, null]
    probe_hold: [0.016, 0.3705]
    peak_cos: [null, 0.9964999999999999]
    axis_cos: [0.7384999999999999, null]
    turn_cos: [null, 0.9984999999999999]
  votes: {moving: 1000}
  support: 9
- if:
    change: [null, 0.1175]
    rise: [23.8, null]
    probe_kept: [null, 0.3825]
    onset_cos: [0.6085, null]
    lateral_share: [0.0925, null]
    probe_peak: [1.1275, null]
    probe_hold: [null, 0.3705]
    peak_cos: [null, 0.9964999999999999]
    axis_cos: [0.7384999999999999, null]
    turn_cos: [0.9984999999999999, null]
  votes: {still: 1000}
  support: 5
- if:
    change: [0.1175, 0.206]
    rise: [23.8, null]
    probe_kept: [null, 0.3825]
    onset_cos: [0.6085, null]
    lateral_share: [0.0925, null]
    probe_peak: [1.1275, null]
    probe_hold: [null, 0.3705]
    peak_cos: [null, 0.9964999999999999]
    axis_cos: [0.7384999999999999, null]
  votes: {still: 1000}
  support: 8
- if:
    change: [null, 0.206]
    rise: [23.8, null]
    probe_kept: [null, 0.3825]
    onset_cos: [0.6085, null]
    lateral_share: [0.0925, null]
    probe_peak: [1.1275, null]
    probe_hold: [null, 0.3705]
    peak_cos: [0.9964999999999999, null]
  votes: {still: 1000}
  support: 9
- if:
    change: [null, 0.206]
    rise: [23.8, null]
    probe_kept: [null, 0.3825]
    onset_cos: [0.6085, null]
    lateral_share: [0.0925, null]
    probe_peak: [1.1275, null]
    probe_hold: [0.3705, null]
  votes: {still: 1000}
  support: 10
- if:
    change: [null, 0.206]
    rise: [23.8, null]
    probe_kept: [0.3825, null]
    probe_first: [null, 89.115]
  votes: {moving: 1000}
  support: 60
- if:
    change: [null, 0.006500000000000001]
    rise: [23.8, null]
    probe_kept: [0.3825, null]
    probe_first: [89.115, null]
  votes: {moving: 1000}
  support: 19
- if:
    change: [0.006500000000000001, 0.206]
    rise: [23.8, null]
    probe_kept: [0.3825, null]
    probe_first: [89.115, null]
    operation: [null, 1.5]
    axis_cos: [null, -0.9724999999999999]
    peak_cos: [null, 0.7215]
    lateral_share: [null, 0.749]
  votes: {still: 1000}
  support: 1
- if:
    change: [0.006500000000000001, 0.206]
    rise: [23.8, null]
    probe_kept: [0.3825, null]
    probe_first: [89.115, null]
    operation: [null, 1.5]
    axis_cos: [-0.9724999999999999, 0.815]
    peak_cos: [null, 0.7215]
    lateral_share: [null, 0.749]
    onset_cos: [null, 0.8320000000000001]
  votes: {moving: 1000}
  support: 14
- if:
    change: [0.006500000000000001, 0.206]
    rise: [23.8, null]
    probe_kept: [0.3825, null]
    probe_first: [89.115, null]
    operation: [null, 1.5]
    axis_cos: [-0.9724999999999999, 0.815]
    peak_cos: [null, 0.7215]
    lateral_share: [null, 0.749]
    onset_cos: [0.8320000000000001, null]
  votes: {still: 1000}
  support: 1
- if:
    change: [0.006500000000000001, 0.206]
    rise: [23.8, null]
    probe_kept: [0.3825, null]
    probe_first: [89.115, null]
    operation: [null, 1.5]
    axis_cos: [null, 0.815]
    peak_cos: [null, 0.7215]
    lateral_share: [0.749, null]
    onset_cos: [null, -0.06]
  votes: {moving: 1000}
  support: 2
- if:
    change: [0.006500000000000001, 0.0095]
    rise: [23.8, null]
    probe_kept: [0.3825, null]
    probe_first: [89.115, null]
    operation: [null, 1.5]
    axis_cos: [null, 0.815]
    peak_cos: [null, 0.7215]
    lateral_share: [0.749, null]
    onset_cos: [-0.06, null]
  votes: {moving: 1000}
  support: 1
- if:
    change: [0.0095, 0.206]
    rise: [23.8, null]
    probe_kept: [0.3825, null]
    probe_first: [89.115, null]
    operation: [null, 1.5]
    axis_cos: [null, 0.815]
    peak_cos: [null, 0.7215]
    lateral_share: [0.749, null]
    onset_cos: [-0.06, null]
  votes: {still: 1000}
  support: 6
- if:
    change: [0.006500000000000001, 0.206]
    rise: [23.8, null]
    probe_kept: [0.3825, null]
    probe_first: [89.115, null]
    operation: [null, 1.5]
    axis_cos: [null, 0.815]
    peak_cos: [0.7215, null]
    lateral_share: [null, 0.39949999999999997]
  votes: {moving: 1000}
  support: 2
- if:
    change: [0.006500000000000001, 0.022]
    rise: [23.8, null]
    probe_kept: [0.3825, null]
    probe_first: [89.115, null]
    operation: [null, 1.5]
    axis_cos: [null, 0.815]
    peak_cos: [0.7215, null]
    lateral_share: [0.39949999999999997, null]
  votes: {moving: 250, still: 750}
  support: 4
- if:
    change: [0.022, 0.206]
    rise: [23.8, null]
    probe_kept: [0.3825, null]
    probe_first: [89.115, null]
    operation: [null, 1.5]
    axis_cos: [null, 0.815]
    peak_cos: [0.7215, null]
    lateral_share: [0.39949999999999997, null]
  votes: {still: 1000}
  support: 39
- if:
    change: [0.006500000000000001, 0.206]
    rise: [23.8, null]
    probe_kept: [0.3825, null]
    probe_first: [89.115, null]
    operation: [null, 1.5]
    axis_cos: [0.815, null]
  votes: {moving: 1000}
  support: 8
- if:
    change: [0.006500000000000001, 0.206]
    rise: [23.8, null]
    probe_kept: [0.3825, null]
    probe_first: [89.115, null]
    operation: [1.5, null]
  votes: {moving: 1000}
  support: 29
- if:
    change: [0.206, 1.24]
    lateral_share: [null, 0.3955]
    peak_cos: [null, 0.99]
    probe_first: [null, 114.735]
    force: [null, 18.9]
    probe_follow: [null, 0.0095]
    turn_cos: [null, -0.2665]
  votes: {still: 1000}
  support: 10
- if:
    change: [1.24, null]
    lateral_share: [null, 0.3955]
    peak_cos: [null, 0.99]
    probe_first: [null, 114.735]
    force: [null, 18.9]
    probe_follow: [null, 0.0095]
    turn_cos: [null, -0.2665]
  votes: {moving: 500, still: 500}
  support: 4
- if:
    change: [0.206, null]
    lateral_share: [null, 0.3955]
    peak_cos: [null, 0.99]
    probe_first: [null, 114.735]
    force: [null, 18.9]
    probe_follow: [null, 0.0095]
    turn_cos: [-0.2665, null]
  votes: {moving: 1000}
  support: 7
- if:
    change: [0.206, null]
    lateral_share: [null, 0.3955]
    peak_cos: [null, 0.99]
    probe_first: [null, 114.735]
    force: [null, 18.9]
    probe_follow: [0.0095, null]
  votes: {moving: 1000}
  support: 6
- if:
    change: [0.206, null]
    lateral_share: [null, 0.3955]
    peak_cos: [null, 0.99]
    probe_first: [null, 114.735]
    force: [18.9, null]
    stop_force: [null, 166.87]
  votes: {moving: 1000}
  support: 36
- if:
    change: [0.206, null]
    lateral_share: [null, 0.3955]
    peak_cos: [null, 0.99]
    probe_first: [null, 114.735]
    force: [18.9, null]
    stop_force: [166.87, 202.09]
    push_kept: [null, 1.0585]
  votes: {still: 1000}
  support: 3
- if:
    change: [0.206, null]
    lateral_share: [null, 0.3955]
    peak_cos: [null, 0.99]
    probe_first: [null, 114.735]
    force: [18.9, null]
    stop_force: [202.09, null]
    push_kept: [null, 1.0585]
  votes: {moving: 1000}
  support: 20
- if:
    change: [0.206, null]
    lateral_share: [null, 0.3955]
    peak_cos: [null, 0.99]
    probe_first: [null, 114.735]
    force: [18.9, null]
    stop_force: [166.87, null]
    push_kept: [1.0585, null]
  votes: {moving: 200, still: 800}
  support: 5
- if:
    change: [0.206, null]
    lateral_share: [null, 0.3955]
    peak_cos: [null, 0.99]
    probe_first: [114.735, null]
  votes: {moving: 1000}
  support: 23
- if:
    change: [0.206, null]
    lateral_share: [null, 0.3955]
    peak_cos: [0.99, null]
  votes: {moving: 40, still: 960}
  support: 25
- if:
    change: [0.206, null]
    lateral_share: [0.3955, null]
    onset_cos: [null, 0.6819999999999999]
  votes: {moving: 1000}
  support: 286
- if:
    change: [0.206, null]
    lateral_share: [0.3955, null]
    onset_cos: [0.6819999999999999, null]
    turn_cos: [null, 0.9884999999999999]
  votes: {moving: 1000}
  support: 33
- if:
    change: [0.206, null]
    lateral_share: [0.3955, null]
    onset_cos: [0.6819999999999999, null]
    turn_cos: [0.9884999999999999, null]
  votes: {moving: 333, still: 667}
  support: 3
- if:
    onset_cos: [null, 0.9895]
    axis_cos: [null, 0.5135000000000001]
    peak_cos: [null, -0.29500000000000004]
    force: [null, 17.36]
    operation: [null, 0.5]
    stop_force: [null, 65.745]
    trend: [null, -0.09100000000000003]
  votes: {moving: 1000}
  support: 4
- if:
    onset_cos: [null, 0.9895]
    axis_cos: [null, 0.5135000000000001]
    peak_cos: [null, -0.29500000000000004]
    force: [null, 17.36]
    operation: [null, 0.5]
    stop_force: [null, 65.745]
    trend: [-0.09100000000000003, null]
  votes: {still: 1000}
  support: 2
- if:
    onset_cos: [null, 0.9895]
    axis_cos: [null, 0.5135000000000001]
    peak_cos: [null, -0.29500000000000004]
    force: [null, 17.36]
    operation: [null, 0.5]
    stop_force: [65.745, null]
  votes: {still: 1000}
  support: 6
- if:
    onset_cos: [null, 0.9895]
    axis_cos: [null, 0.5135000000000001]
    peak_cos: [-0.29500000000000004, 0.5714999999999999]
    force: [null, 17.36]
    operation: [null, 0.5]
  votes: {moving: 1000}
  support: 14
- if:
    onset_cos: [null, 0.6635]
    axis_cos: [null, 0.5135000000000001]
    peak_cos: [null, 0.5714999999999999]
    force: [null, 17.36]
    operation: [0.5, null]
  votes: {moving: 957, still: 43}
  support: 70
- if:
    onset_cos: [0.6635, 0.9895]
    axis_cos: [null, 0.5135000000000001]
    peak_cos: [null, 0.5714999999999999]
    force: [null, 17.36]
    operation: [0.5, null]
  votes: {moving: 333, still: 667}
  support: 3
- if:
    onset_cos: [null, 0.9895]
    axis_cos: [null, 0.5135000000000001]
    peak_cos: [null, -0.9895]
    force: [17.36, null]
    probe_kept: [null, 8.859]
  votes: {still: 1000}
  support: 1
- if:
    onset_cos: [null, 0.9895]
    axis_cos: [null, -0.0915]
    peak_cos: [-0.9895, 0.5714999999999999]
    force: [17.36, null]
    probe_kept: [null, 8.859]
  votes: {moving: 1000}
  support: 313
- if:
    onset_cos: [null, 0.9895]
    axis_cos: [-0.0915, 0.5135000000000001]
    peak_cos: [-0.9895, 0.5714999999999999]
    force: [17.36, null]
    probe_kept: [null, 8.859]
  votes: {moving: 980, still: 20}
  support: 245
- if:
    onset_cos: [null, 0.9895]
    axis_cos: [null, 0.5135000000000001]
    peak_cos: [null, 0.5714999999999999]
    force: [17.36, null]
    probe_kept: [8.859, null]
  votes: {still: 1000}
  support: 1
- if:
    onset_cos: [null, 0.9895]
    axis_cos: [null, 0.5135000000000001]
    peak_cos: [0.5714999999999999, null]
    lateral_share: [null, 0.3455]
  votes: {still: 1000}
  support: 14
- if:
    onset_cos: [null, 0.9895]
    axis_cos: [null, 0.5135000000000001]
    peak_cos: [0.5714999999999999, null]
    lateral_share: [0.3455, null]
    change: [null, 0.04]
  votes: {still: 1000}
  support: 5
- if:
    onset_cos: [null, 0.9895]
    axis_cos: [null, 0.5135000000000001]
    peak_cos: [0.5714999999999999, null]
    lateral_share: [0.3455, null]
    change: [0.04, null]
  votes: {moving: 824, still: 176}
  support: 51
- if:
    onset_cos: [null, 0.9895]
    axis_cos: [0.5135000000000001, null]
    stop_force: [null, 89.94]
    lateral_share: [null, 0.123]
    turn_cos: [null, 0.9795]
  votes: {moving: 1000}
  support: 2
- if:
    onset_cos: [null, 0.9895]
    axis_cos: [0.5135000000000001, null]
    stop_force: [null, 89.94]
    lateral_share: [null, 0.123]
    turn_cos: [0.9795, null]
  votes: {still: 1000}
  support: 10
- if:
    onset_cos: [null, 0.9895]
    axis_cos: [0.5135000000000001, null]
    stop_force: [null, 89.94]
    lateral_share: [0.123, null]
    force: [null, 31.66]
    probe_follow: [null, 0.9455]
    change: [null, 0.1085]
  votes: {still: 1000}
  support: 7
- if:
    onset_cos: [null, 0.9895]
    axis_cos: [0.5135000000000001, null]
    stop_force: [null, 89.94]
    lateral_share: [0.123, null]
    force: [null, 31.66]
    probe_follow: [null, 0.9455]
    change: [0.1085, null]
    turn_cos: [null, 0.986]
  votes: {moving: 1000}
  support: 8
- if:
    onset_cos: [null, 0.9895]
    axis_cos: [0.5135000000000001, null]
    stop_force: [null, 89.94]
    lateral_share: [0.123, null]
    force: [null, 31.66]
    probe_follow: [null, 0.9455]
    change: [0.1085, null]
    turn_cos: [0.986, null]
  votes: {moving: 333, still: 667}
  support: 6
- if:
    onset_cos: [null, 0.9895]
    axis_cos: [0.5135000000000001, null]
    stop_force: [null, 89.94]
    lateral_share: [0.123, null]
    force: [null, 31.66]
    probe_follow: [0.9455, null]
  votes: {moving: 1000}
  support: 16
- if:
    onset_cos: [null, 0.9895]
    axis_cos: [0.5135000000000001, null]
    stop_force: [null, 89.94]
    lateral_share: [0.123, null]
    force: [31.66, null]
    probe_follow: [null, 0.45199999999999996]
    probe_mid: [null, 0.0395]
  votes: {moving: 1000}
  support: 40
- if:
    onset_cos: [null, 0.9895]
    axis_cos: [0.5135000000000001, null]
    stop_force: [null, 89.94]
    lateral_share: [0.123, null]
    force: [31.66, null]
    probe_follow: [null, 0.45199999999999996]
    probe_mid: [0.0395, null]
  votes: {moving: 571, still: 429}
  support: 14
- if:
    onset_cos: [null, 0.9895]
    axis_cos: [0.5135000000000001, null]
    stop_force: [null, 89.94]
    lateral_share: [0.123, null]
    force: [31.66, null]
    probe_follow: [0.45199999999999996, null]
  votes: {moving: 1000}
  support: 86
- if:
    onset_cos: [null, 0.9895]
    axis_cos: [0.5135000000000001, null]
    stop_force: [89.94, null]
    turn_cos: [null, 0.8454999999999999]
  votes: {moving: 1000}
  support: 57
- if:
    onset_cos: [null, 0.9895]
    axis_cos: [0.5135000000000001, null]
    stop_force: [89.94, null]
    turn_cos: [0.8454999999999999, null]
    probe_peak: [null, 1.171]
    probe_hold: [null, 0.4645]
    peak_cos: [null, 0.893]
    push_kept: [null, 0.8005]
  votes: {moving: 667, still: 333}
  support: 3
- if:
    onset_cos: [null, 0.9895]
    axis_cos: [0.5135000000000001, null]
    stop_force: [89.94, null]
    turn_cos: [0.8454999999999999, null]
    probe_peak: [null, 1.171]
    probe_hold: [null, 0.4645]
    peak_cos: [null, 0.893]
    push_kept: [0.8005, null]
    probe_follow: [null, 0.3055]
  votes: {moving: 1000}
  support: 2
- if:
    onset_cos: [null, 0.9895]
    axis_cos: [0.5135000000000001, null]
    stop_force: [89.94, null]
    turn_cos: [0.8454999999999999, null]
    probe_peak: [null, 1.171]
    probe_hold: [null, 0.4645]
    peak_cos: [null, 0.893]
    push_kept: [0.8005, null]
    probe_follow: [0.3055, null]
  votes: {still: 1000}
  support: 120
- if:
    onset_cos: [null, 0.9895]
    axis_cos: [0.5135000000000001, null]
    stop_force: [89.94, null]
    turn_cos: [0.8454999999999999, null]
    probe_peak: [null, 1.171]
    probe_hold: [null, 0.4645]
    peak_cos: [0.893, null]
    rise: [null, 98.985]
    trend: [null, 0.14550000000000002]
  votes: {still: 1000}
  support: 30
- if:
    onset_cos: [null, 0.9895]
    axis_cos: [0.5135000000000001, null]
    stop_force: [89.94, null]
    turn_cos: [0.8454999999999999, null]
    probe_peak: [null, 1.171]
    probe_hold: [null, 0.4645]
    peak_cos: [0.893, null]
    rise: [null, 98.985]
    trend: [0.14550000000000002, null]
  votes: {moving: 1000}
  support: 2
- if:
    onset_cos: [null, 0.9895]
    axis_cos: [0.5135000000000001, null]
    stop_force: [89.94, null]
    turn_cos: [0.8454999999999999, null]
    probe_peak: [null, 1.171]
    probe_hold: [null, 0.4645]
    peak_cos: [0.893, null]
    rise: [98.985, null]
    probe_first: [null, 269.995]
  votes: {moving: 1000}
  support: 18
- if:
    onset_cos: [null, 0.9895]
    axis_cos: [0.5135000000000001, null]
    stop_force: [89.94, null]
    turn_cos: [0.8454999999999999, null]
    probe_peak: [null, 1.171]
    probe_hold: [null, 0.4645]
    peak_cos: [0.893, null]
    rise: [98.985, null]
    probe_first: [269.995, null]
  votes: {moving: 562, still: 438}
  support: 16
- if:
    onset_cos: [null, 0.9895]
    axis_cos: [0.5135000000000001, null]
    stop_force: [89.94, null]
    turn_cos: [0.8454999999999999, null]
    probe_peak: [null, 1.171]
    probe_hold: [0.4645, null]
    probe_mid: [null, 0.9964999999999999]
  votes: {moving: 1000}
  support: 18
- if:
    onset_cos: [null, 0.9895]
    axis_cos: [0.5135000000000001, null]
    stop_force: [89.94, null]
    turn_cos: [0.8454999999999999, null]
    probe_peak: [null, 1.171]
    probe_hold: [0.4645, null]
    probe_mid: [0.9964999999999999, null]
    lateral_share: [null, 0.431]
    force: [null, 552.69]
  votes: {moving: 1000}
  support: 13
- if:
    onset_cos: [null, 0.9895]
    axis_cos: [0.5135000000000001, null]
    stop_force: [89.94, null]
    turn_cos: [0.8454999999999999, null]
    probe_peak: [null, 1.171]
    probe_hold: [0.4645, null]
    probe_mid: [0.9964999999999999, null]
    lateral_share: [null, 0.431]
    force: [552.69, null]
  votes: {still: 1000}
  support: 1
- if:
    onset_cos: [null, 0.9895]
    axis_cos: [0.5135000000000001, null]
    stop_force: [89.94, null]
    turn_cos: [0.8454999999999999, null]
    probe_peak: [null, 1.171]
    probe_hold: [0.4645, null]
    probe_mid: [0.9964999999999999, null]
    lateral_share: [0.431, null]
    peak_cos: [null, 0.7645]
  votes: {still: 1000}
  support: 13
- if:
    onset_cos: [null, 0.9895]
    axis_cos: [0.5135000000000001, null]
    stop_force: [89.94, null]
    turn_cos: [0.8454999999999999, 0.987]
    probe_peak: [null, 1.171]
    probe_hold: [0.4645, null]
    probe_mid: [0.9964999999999999, null]
    lateral_share: [0.431, null]
    peak_cos: [0.7645, null]
  votes: {moving: 1000}
  support: 3
- if:
    onset_cos: [null, 0.9895]
    axis_cos: [0.5135000000000001, null]
    stop_force: [89.94, null]
    turn_cos: [0.987, null]
    probe_peak: [null, 1.171]
    probe_hold: [0.4645, null]
    probe_mid: [0.9964999999999999, null]
    lateral_share: [0.431, null]
    peak_cos: [0.7645, null]
  votes: {still: 1000}
  support: 4
- if:
    onset_cos: [null, 0.9895]
    axis_cos: [0.5135000000000001, 0.7184999999999999]
    stop_force: [89.94, null]
    turn_cos: [0.8454999999999999, null]
    probe_peak: [1.171, null]
  votes: {still: 1000}
  support: 4
- if:
    onset_cos: [null, 0.9895]
    axis_cos: [0.7184999999999999, null]
    stop_force: [89.94, null]
    turn_cos: [0.8454999999999999, null]
    probe_peak: [1.171, null]
    rise: [null, 102.58500000000001]
    operation: [null, 0.5]
  votes: {still: 1000}
  support: 3
- if:
    onset_cos: [null, 0.9895]
    axis_cos: [0.7184999999999999, null]
    stop_force: [89.94, null]
    turn_cos: [0.8454999999999999, null]
    probe_peak: [1.171, 1.297]
    rise: [null, 102.58500000000001]
    operation: [0.5, null]
  votes: {still: 1000}
  support: 2
- if:
    onset_cos: [null, 0.9895]
    axis_cos: [0.7184999999999999, null]
    stop_force: [89.94, null]
    turn_cos: [0.8454999999999999, null]
    probe_peak: [1.297, null]
    rise: [null, 102.58500000000001]
    operation: [0.5, null]
  votes: {moving: 1000}
  support: 9
- if:
    onset_cos: [null, 0.9895]
    axis_cos: [0.7184999999999999, null]
    stop_force: [89.94, null]
    turn_cos: [0.8454999999999999, null]
    probe_peak: [1.171, null]
    rise: [102.58500000000001, null]
  votes: {moving: 1000}
  support: 17
- if:
    onset_cos: [0.9895, null]
    change: [null, 0.0325]
  votes: {still: 1000}
  support: 273
- if:
    onset_cos: [0.9895, null]
    change: [0.0325, null]
    rise: [null, 159.96499999999997]
    axis_cos: [null, 0.9535]
  votes: {moving: 818, still: 182}
  support: 11
- if:
    onset_cos: [0.9895, null]
    change: [0.0325, null]
    rise: [null, 159.96499999999997]
    axis_cos: [0.9535, null]
    probe_first: [null, 2.54]
  votes: {moving: 1000}
  support: 1
- if:
    onset_cos: [0.9895, null]
    change: [0.0325, null]
    rise: [null, 159.96499999999997]
    axis_cos: [0.9535, 0.9824999999999999]
    probe_first: [2.54, null]
  votes: {still: 1000}
  support: 32
- if:
    onset_cos: [0.9895, null]
    change: [0.0325, null]
    rise: [null, 159.96499999999997]
    axis_cos: [0.9824999999999999, 0.9855]
    probe_first: [2.54, null]
    trend: [null, -0.073]
  votes: {still: 1000}
  support: 5
- if:
    onset_cos: [0.9895, null]
    change: [0.0325, null]
    rise: [null, 159.96499999999997]
    axis_cos: [0.9824999999999999, 0.9855]
    probe_first: [2.54, null]
    trend: [-0.073, null]
  votes: {moving: 1000}
  support: 2
- if:
    onset_cos: [0.9895, null]
    change: [0.0325, null]
    rise: [null, 159.96499999999997]
    axis_cos: [0.9855, null]
    probe_first: [2.54, null]
  votes: {still: 1000}
  support: 163
- if:
    onset_cos: [0.9895, null]
    change: [0.0325, null]
    rise: [159.96499999999997, null]
    probe_follow: [null, 0.848]
    lateral_share: [null, 0.16949999999999998]
  votes: {still: 1000}
  support: 13
- if:
    onset_cos: [0.9895, null]
    change: [0.0325, null]
    rise: [159.96499999999997, null]
    probe_follow: [null, 0.848]
    lateral_share: [0.16949999999999998, null]
    turn_cos: [null, 0.9764999999999999]
  votes: {moving: 1000}
  support: 5
- if:
    onset_cos: [0.9895, null]
    change: [0.0325, null]
    rise: [159.96499999999997, null]
    probe_follow: [null, 0.848]
    lateral_share: [0.16949999999999998, null]
    turn_cos: [0.9764999999999999, null]
  votes: {still: 1000}
  support: 1
- if:
    onset_cos: [0.9895, null]
    change: [0.0325, null]
    rise: [159.96499999999997, null]
    probe_follow: [0.848, null]
  votes: {moving: 1000}
  support: 12
- if:
    probe_kept: [null, 0.525]
    peak_cos: [null, 0.6705000000000001]
    change: [null, -0.4985]
    stop_force: [null, 80.565]
  votes: {moving: 1000}
  support: 44
- if:
    probe_kept: [null, 0.525]
    peak_cos: [null, 0.6705000000000001]
    change: [null, -0.4985]
    stop_force: [80.565, 96.805]
  votes: {moving: 167, still: 833}
  support: 6
- if:
    probe_kept: [null, 0.525]
    peak_cos: [null, 0.6705000000000001]
    change: [null, -0.4985]
    stop_force: [96.805, 131.51500000000001]
  votes: {moving: 1000}
  support: 6
- if:
    probe_kept: [null, 0.525]
    peak_cos: [null, 0.6705000000000001]
    change: [null, -0.4985]
    stop_force: [131.51500000000001, null]
    probe_first: [null, 2.21]
  votes: {moving: 1000}
  support: 1
- if:
    probe_kept: [null, 0.525]
    peak_cos: [null, 0.6705000000000001]
    change: [null, -0.4985]
    stop_force: [131.51500000000001, null]
    probe_first: [2.21, null]
  votes: {still: 1000}
  support: 10
- if:
    probe_kept: [null, 0.525]
    peak_cos: [null, 0.6705000000000001]
    change: [-0.4985, null]
  votes: {moving: 980, still: 20}
  support: 344
- if:
    probe_kept: [null, 0.525]
    peak_cos: [0.6705000000000001, null]
    lateral_share: [null, 0.136]
    probe_hold: [null, 0.1535]
    axis_cos: [null, 0.9815]
  votes: {moving: 600, still: 400}
  support: 5
- if:
    probe_kept: [null, 0.525]
    peak_cos: [0.6705000000000001, null]
    lateral_share: [null, 0.136]
    probe_hold: [null, 0.1535]
    axis_cos: [0.9815, null]
  votes: {moving: 11, still: 989}
  support: 374
- if:
    probe_kept: [null, 0.525]
    peak_cos: [0.6705000000000001, null]
    lateral_share: [null, 0.136]
    probe_hold: [0.1535, null]
  votes: {moving: 750, still: 250}
  support: 12
- if:
    probe_kept: [null, 0.525]
    peak_cos: [0.6705000000000001, null]
    lateral_share: [0.136, null]
    onset_cos: [null, 0.9964999999999999]
    probe_follow: [null, 0.3865]
    trend: [null, -0.9410000000000001]
  votes: {moving: 1000}
  support: 28
- if:
    probe_kept: [null, 0.525]
    peak_cos: [0.6705000000000001, null]
    lateral_share: [0.136, null]
    onset_cos: [null, 0.9964999999999999]
    probe_follow: [null, 0.3865]
    trend: [-0.9410000000000001, null]
    axis_cos: [null, -0.30000000000000004]
  votes: {still: 1000}
  support: 10
- if:
    probe_kept: [null, 0.525]
    peak_cos: [0.6705000000000001, null]
    lateral_share: [0.136, null]
    onset_cos: [null, 0.979]
    probe_follow: [null, 0.011]
    trend: [-0.9410000000000001, null]
    axis_cos: [-0.30000000000000004, null]
    probe_first: [null, 293.14]
  votes: {moving: 1000}
  support: 20
- if:
    probe_kept: [null, 0.525]
    peak_cos: [0.6705000000000001, null]
    lateral_share: [0.136, 0.5245]
    onset_cos: [null, 0.979]
    probe_follow: [0.011, 0.3865]
    trend: [-0.9410000000000001, null]
    axis_cos: [-0.30000000000000004, null]
    probe_first: [null, 293.14]
  votes: {moving: 400, still: 600}
  support: 35
- if:
    probe_kept: [null, 0.525]
    peak_cos: [0.6705000000000001, null]
    lateral_share: [0.5245, null]
    onset_cos: [null, 0.979]
    probe_follow: [0.011, 0.3865]
    trend: [-0.9410000000000001, null]
    axis_cos: [-0.30000000000000004, null]
    probe_first: [null, 293.14]
  votes: {moving: 1000}
  support: 7
- if:
    probe_kept: [null, 0.525]
    peak_cos: [0.6705000000000001, null]
    lateral_share: [0.136, null]
    onset_cos: [0.979, 0.9964999999999999]
    probe_follow: [null, 0.3865]
    trend: [-0.9410000000000001, null]
    axis_cos: [-0.30000000000000004, null]
    probe_first: [null, 293.14]
  votes: {moving: 100, still: 900}
  support: 30
- if:
    probe_kept: [null, 0.525]
    peak_cos: [0.6705000000000001, null]
    lateral_share: [0.136, null]
    onset_cos: [null, 0.9964999999999999]
    probe_follow: [null, 0.3865]
    trend: [-0.9410000000000001, null]
    axis_cos: [-0.30000000000000004, null]
    probe_first: [293.14, null]
  votes: {moving: 1000}
  support: 29
- if:
    probe_kept: [null, 0.525]
    peak_cos: [0.6705000000000001, null]
    lateral_share: [0.136, null]
    onset_cos: [null, 0.9964999999999999]
    probe_follow: [0.3865, null]
    probe_peak: [null, 1.3765]
    operation: [null, 1.5]
    rise: [null, 33.14]
  votes: {moving: 1000}
  support: 2
- if:
    probe_kept: [null, 0.525]
    peak_cos: [0.6705000000000001, 0.853]
    lateral_share: [0.136, null]
    onset_cos: [null, 0.9964999999999999]
    probe_follow: [0.3865, null]
    probe_peak: [null, 1.3765]
    operation: [null, 1.5]
    rise: [33.14, null]
    axis_cos: [null, 0.9904999999999999]
    turn_cos: [null, 0.963]
    trend: [null, -0.0485]
  votes: {moving: 500, still: 500}
  support: 2
- if:
    probe_kept: [null, 0.525]
    peak_cos: [0.6705000000000001, 0.853]
    lateral_share: [0.136, null]
    onset_cos: [null, 0.9964999999999999]
    probe_follow: [0.3865, null]
    probe_peak: [null, 1.3765]
    operation: [null, 1.5]
    rise: [33.14, null]
    axis_cos: [null, 0.9904999999999999]
    turn_cos: [null, 0.963]
    trend: [-0.0485, null]
  votes: {still: 1000}
  support: 18
- if:
    probe_kept: [null, 0.525]
    peak_cos: [0.853, null]
    lateral_share: [0.136, null]
    onset_cos: [null, 0.9964999999999999]
    probe_follow: [0.3865, null]
    probe_peak: [null, 1.3765]
    operation: [null, 1.5]
    rise: [33.14, null]
    axis_cos: [null, 0.9904999999999999]
    turn_cos: [null, 0.963]
  votes: {moving: 1000}
  support: 3
- if:
    probe_kept: [null, 0.525]
    peak_cos: [0.6705000000000001, null]
    lateral_share: [0.136, null]
    onset_cos: [null, 0.9964999999999999]
    probe_follow: [0.3865, 0.455]
    probe_peak: [null, 1.3765]
    operation: [null, 1.5]
    rise: [33.14, null]
    axis_cos: [null, 0.9904999999999999]
    turn_cos: [0.963, null]
  votes: {moving: 333, still: 667}
  support: 3
- if:
    probe_kept: [null, 0.525]
    peak_cos: [0.6705000000000001, null]
    lateral_share: [0.136, null]
    onset_cos: [null, 0.9964999999999999]
    probe_follow: [0.455, null]
    probe_peak: [null, 1.3765]
    operation: [null, 1.5]
    rise: [33.14, null]
    axis_cos: [null, 0.9904999999999999]
    turn_cos: [0.963, null]
  votes: {still: 1000}
  support: 134
- if:
    probe_kept: [null, 0.525]
    peak_cos: [0.6705000000000001, null]
    lateral_share: [0.136, null]
    onset_cos: [null, 0.9964999999999999]
    probe_follow: [0.3865, null]
    probe_peak: [null, 1.3765]
    operation: [null, 1.5]
    rise: [33.14, null]
    axis_cos: [0.9904999999999999, null]
  votes: {moving: 1000}
  support: 4
- if:
    probe_kept: [null, 0.525]
    peak_cos: [0.6705000000000001, null]
    lateral_share: [0.136, null]
    onset_cos: [null, 0.9964999999999999]
    probe_follow: [0.3865, null]
    probe_peak: [null, 1.3765]
    operation: [1.5, null]
    probe_mid: [null, 0.3345]
  votes: {moving: 167, still: 833}
  support: 6
- if:
    probe_kept: [null, 0.525]
    peak_cos: [0.6705000000000001, null]
    lateral_share: [0.136, null]
    onset_cos: [null, 0.9964999999999999]
    probe_follow: [0.3865, null]
    probe_peak: [null, 1.3765]
    operation: [1.5, null]
    probe_mid: [0.3345, null]
  votes: {moving: 1000}
  support: 5
- if:
    probe_kept: [null, 0.525]
    peak_cos: [0.6705000000000001, null]
    lateral_share: [0.136, null]
    onset_cos: [null, 0.9964999999999999]
    probe_follow: [0.3865, null]
    probe_peak: [1.3765, null]
    operation: [null, 0.5]
  votes: {moving: 333, still: 667}
  support: 3
- if:
    probe_kept: [null, 0.525]
    peak_cos: [0.6705000000000001, null]
    lateral_share: [0.136, null]
    onset_cos: [null, 0.9964999999999999]
    probe_follow: [0.3865, null]
    probe_peak: [1.3765, null]
    operation: [0.5, null]
  votes: {moving: 1000}
  support: 12
- if:
    probe_kept: [null, 0.525]
    peak_cos: [0.6705000000000001, null]
    lateral_share: [0.136, null]
    onset_cos: [0.9964999999999999, null]
    probe_peak: [null, 1.3199999999999998]
    probe_follow: [null, 0.0215]
    trend: [null, -0.0785]
  votes: {still: 1000}
  support: 29
- if:
    probe_kept: [null, 0.525]
    peak_cos: [0.6705000000000001, null]
    lateral_share: [0.136, null]
    onset_cos: [0.9964999999999999, null]
    probe_peak: [null, 1.3199999999999998]
    probe_follow: [null, 0.0215]
    trend: [-0.0785, null]
  votes: {moving: 1000}
  support: 3
- if:
    probe_kept: [null, 0.525]
    peak_cos: [0.6705000000000001, null]
    lateral_share: [0.136, null]
    onset_cos: [0.9964999999999999, null]
    probe_peak: [null, 1.3199999999999998]
    probe_follow: [0.0215, null]
  votes: {still: 1000}
  support: 79
- if:
    probe_kept: [null, 0.525]
    peak_cos: [0.6705000000000001, null]
    lateral_share: [0.136, null]
    onset_cos: [0.9964999999999999, null]
    probe_peak: [1.3199999999999998, null]
  votes: {moving: 600, still: 400}
  support: 5
- if:
    probe_kept: [0.525, null]
    probe_hold: [null, 0.8474999999999999]
    onset_cos: [null, 0.5315000000000001]
    turn_cos: [null, 0.9975]
  votes: {moving: 1000}
  support: 31
- if:
    probe_kept: [0.525, null]
    probe_hold: [null, 0.8474999999999999]
    onset_cos: [0.5315000000000001, 0.7235]
    turn_cos: [null, 0.9975]
  votes: {moving: 750, still: 250}
  support: 4
- if:
    probe_kept: [0.525, null]
    probe_hold: [null, 0.8474999999999999]
    onset_cos: [null, 0.7235]
    turn_cos: [0.9975, null]
    force: [null, 139.10999999999999]
  votes: {moving: 1000}
  support: 7
- if:
    probe_kept: [0.525, null]
    probe_hold: [null, 0.8474999999999999]
    onset_cos: [null, 0.7235]
    turn_cos: [0.9975, null]
    force: [139.10999999999999, null]
  votes: {still: 1000}
  support: 5
- if:
    probe_kept: [0.525, null]
    probe_hold: [0.8474999999999999, 2.9610000000000003]
    onset_cos: [null, 0.7235]
    rise: [null, 93.035]
  votes: {moving: 1000}
  support: 272
- if:
    probe_kept: [0.525, null]
    probe_hold: [0.8474999999999999, 2.9610000000000003]
    onset_cos: [null, 0.7235]
    rise: [93.035, null]
  votes: {moving: 976, still: 24}
  support: 41
- if:
    probe_kept: [0.525, null]
    probe_hold: [null, 2.9610000000000003]
    onset_cos: [0.7235, null]
    lateral_share: [null, 0.157]
    operation: [null, 1.0]
  votes: {still: 1000}
  support: 15
- if:
    probe_kept: [0.525, null]
    probe_hold: [null, 2.9610000000000003]
    onset_cos: [0.7235, null]
    lateral_share: [null, 0.157]
    operation: [1.0, null]
  votes: {moving: 1000}
  support: 4
- if:
    probe_kept: [0.525, null]
    probe_hold: [null, 2.9610000000000003]
    onset_cos: [0.7235, null]
    lateral_share: [0.157, null]
    stop_force: [null, 210.975]
    force: [null, 19.26]
  votes: {still: 1000}
  support: 1
- if:
    probe_kept: [0.525, null]
    probe_hold: [null, 2.9610000000000003]
    onset_cos: [0.7235, null]
    lateral_share: [0.157, null]
    stop_force: [null, 210.975]
    force: [19.26, null]
    rise: [null, 106.21000000000001]
  votes: {moving: 1000}
  support: 58
- if:
    probe_kept: [0.525, null]
    probe_hold: [null, 2.9610000000000003]
    onset_cos: [0.7235, null]
    lateral_share: [0.157, null]
    stop_force: [null, 172.46]
    force: [19.26, null]
    rise: [106.21000000000001, null]
  votes: {still: 1000}
  support: 1
- if:
    probe_kept: [0.525, null]
    probe_hold: [null, 2.9610000000000003]
    onset_cos: [0.7235, null]
    lateral_share: [0.157, null]
    stop_force: [172.46, 210.975]
    force: [19.26, null]
    rise: [106.21000000000001, null]
  votes: {moving: 1000}
  support: 9
- if:
    probe_kept: [0.525, null]
    probe_hold: [null, 2.9610000000000003]
    onset_cos: [0.7235, null]
    lateral_share: [0.157, null]
    stop_force: [210.975, null]
    rise: [null, 18.72]
  votes: {still: 1000}
  support: 9
- if:
    probe_kept: [0.525, null]
    probe_hold: [null, 0.8265]
    onset_cos: [0.7235, null]
    lateral_share: [0.157, null]
    stop_force: [210.975, null]
    rise: [18.72, null]
    axis_cos: [null, 0.8015]
  votes: {still: 1000}
  support: 5
- if:
    probe_kept: [0.525, 1.036]
    probe_hold: [0.8265, 0.9465]
    onset_cos: [0.7235, null]
    lateral_share: [0.157, null]
    stop_force: [210.975, null]
    rise: [18.72, null]
    axis_cos: [null, 0.8015]
  votes: {moving: 1000}
  support: 4
- if:
    probe_kept: [0.525, 1.036]
    probe_hold: [0.9465, 2.9610000000000003]
    onset_cos: [0.7235, null]
    lateral_share: [0.157, null]
    stop_force: [210.975, null]
    rise: [18.72, null]
    axis_cos: [null, 0.8015]
  votes: {still: 1000}
  support: 4
- if:
    probe_kept: [1.036, null]
    probe_hold: [0.8265, 2.9610000000000003]
    onset_cos: [0.7235, null]
    lateral_share: [0.157, null]
    stop_force: [210.975, null]
    rise: [18.72, null]
    axis_cos: [null, 0.8015]
  votes: {moving: 1000}
  support: 8
- if:
    probe_kept: [0.525, null]
    probe_hold: [null, 2.9610000000000003]
    onset_cos: [0.7235, null]
    lateral_share: [0.157, null]
    stop_force: [210.975, null]
    rise: [18.72, null]
    axis_cos: [0.8015, null]
  votes: {moving: 1000}
  support: 14
- if:
    probe_kept: [0.525, null]
    probe_hold: [2.9610000000000003, null]
  votes: {still: 1000}
  support: 10
- if:
    rise: [null, 28.545]
    peak_cos: [null, 0.9975]
    stop_force: [null, 123.66499999999999]
    probe_follow: [null, 0.424]
    probe_first: [null, 4.755]
  votes: {moving: 1000}
  support: 92
- if:
    rise: [null, 28.545]
    peak_cos: [null, -0.9564999999999999]
    stop_force: [null, 123.66499999999999]
    probe_follow: [null, 0.424]
    probe_first: [4.755, null]
    push_kept: [null, 1.0605]
  votes: {moving: 882, still: 118}
  support: 17
- if:
    rise: [null, 28.545]
    peak_cos: [-0.9564999999999999, -0.838]
    stop_force: [null, 123.66499999999999]
    probe_follow: [null, 0.424]
    probe_first: [4.755, null]
    push_kept: [null, 1.0605]
  votes: {still: 1000}
  support: 1
- if:
    rise: [null, 28.545]
    peak_cos: [-0.838, 0.672]
    stop_force: [null, 12.785]
    probe_follow: [null, 0.424]
    probe_first: [4.755, null]
    push_kept: [null, 1.0605]
  votes: {still: 1000}
  support: 1
- if:
    rise: [null, 28.545]
    peak_cos: [-0.838, 0.672]
    stop_force: [12.785, 123.66499999999999]
    probe_follow: [null, 0.424]
    probe_first: [4.755, null]
    push_kept: [null, 1.0605]
  votes: {moving: 1000}
  support: 57
- if:
    rise: [null, 28.545]
    peak_cos: [0.672, 0.9975]
    stop_force: [null, 123.66499999999999]
    probe_follow: [null, 0.424]
    probe_first: [4.755, null]
    push_kept: [null, 1.0605]
    axis_cos: [null, 0.969]
    force: [null, 65.36500000000001]
  votes: {moving: 36, still: 964}
  support: 28
- if:
    rise: [null, 28.545]
    peak_cos: [0.672, 0.9975]
    stop_force: [null, 123.66499999999999]
    probe_follow: [null, 0.424]
    probe_first: [4.755, null]
    push_kept: [null, 1.0605]
    axis_cos: [null, 0.969]
    force: [65.36500000000001, null]
  votes: {moving: 1000}
  support: 1
- if:
    rise: [null, 28.545]
    peak_cos: [0.672, 0.9975]
    stop_force: [null, 123.66499999999999]
    probe_follow: [null, 0.424]
    probe_first: [4.755, null]
    push_kept: [null, 1.0605]
    axis_cos: [0.969, null]
  votes: {moving: 714, still: 286}
  support: 7
- if:
    rise: [null, 28.545]
    peak_cos: [null, 0.9975]
    stop_force: [null, 123.66499999999999]
    probe_follow: [null, 0.424]
    probe_first: [4.755, null]
    push_kept: [1.0605, null]
  votes: {moving: 1000}
  support: 31
- if:
    rise: [null, 28.545]
    peak_cos: [null, 0.9975]
    stop_force: [null, 123.66499999999999]
    probe_follow: [0.424, null]
    push_kept: [null, 0.9475]
    axis_cos: [null, -0.993]
  votes: {still: 1000}
  support: 3
- if:
    rise: [null, 28.545]
    peak_cos: [null, 0.9975]
    stop_force: [null, 123.66499999999999]
    probe_follow: [0.424, 0.9359999999999999]
    push_kept: [null, 0.9475]
    axis_cos: [-0.993, null]
    probe_peak: [null, 4.04]
  votes: {moving: 909, still: 91}
  support: 11
- if:
    rise: [null, 28.545]
    peak_cos: [null, 0.9975]
    stop_force: [null, 123.66499999999999]
    probe_follow: [0.9359999999999999, null]
    push_kept: [null, 0.9475]
    axis_cos: [-0.993, null]
    probe_peak: [null, 4.04]
  votes: {moving: 1000}
  support: 57
- if:
    rise: [null, 28.545]
    peak_cos: [null, 0.9975]
    stop_force: [null, 123.66499999999999]
    probe_follow: [0.424, null]
    push_kept: [null, 0.9475]
    axis_cos: [-0.993, null]
    probe_peak: [4.04, null]
  votes: {still: 1000}
  support: 2
- if:
    rise: [null, 28.545]
    peak_cos: [null, 0.9975]
    stop_force: [null, 123.66499999999999]
    probe_follow: [0.424, null]
    push_kept: [0.9475, null]
    probe_mid: [null, 2.3015]
  votes: {moving: 1000}
  support: 229
- if:
    rise: [null, 28.545]
    peak_cos: [null, 0.9975]
    stop_force: [null, 123.66499999999999]
    probe_follow: [0.424, null]
    push_kept: [0.9475, null]
    probe_mid: [2.3015, null]
    force: [null, 47.095]
  votes: {still: 1000}
  support: 1
- if:
    rise: [null, 28.545]
    peak_cos: [null, 0.9975]
    stop_force: [null, 123.66499999999999]
    probe_follow: [0.424, null]
    push_kept: [0.9475, null]
    probe_mid: [2.3015, null]
    force: [47.095, null]
  votes: {moving: 1000}
  support: 8
- if:
    rise: [null, 28.545]
    peak_cos: [null, 0.9975]
    stop_force: [123.66499999999999, null]
    probe_first: [null, 6.615]
    change: [null, 0.23850000000000005]
  votes: {still: 1000}
  support: 8
- if:
    rise: [null, 28.545]
    peak_cos: [null, 0.9975]
    stop_force: [123.66499999999999, null]
    probe_first: [null, 6.615]
    change: [0.23850000000000005, null]
  votes: {moving: 1000}
  support: 1
- if:
    rise: [null, 28.545]
    peak_cos: [null, 0.9975]
    stop_force: [123.66499999999999, null]
    probe_first: [6.615, null]
    lateral_share: [null, 0.69]
    push_kept: [null, 0.9764999999999999]
  votes: {moving: 1000}
  support: 9
- if:
    rise: [null, 21.755000000000003]
    peak_cos: [null, 0.9975]
    stop_force: [123.66499999999999, null]
    probe_first: [6.615, null]
    lateral_share: [null, 0.69]
    push_kept: [0.9764999999999999, null]
  votes: {still: 1000}
  support: 14
- if:
    rise: [21.755000000000003, 28.545]
    peak_cos: [null, 0.9975]
    stop_force: [123.66499999999999, null]
    probe_first: [6.615, null]
    lateral_share: [null, 0.69]
    push_kept: [0.9764999999999999, null]
  votes: {moving: 1000}
  support: 1
- if:
    rise: [null, 28.545]
    peak_cos: [null, 0.9975]
    stop_force: [123.66499999999999, null]
    probe_first: [6.615, null]
    lateral_share: [0.69, null]
  votes: {moving: 1000}
  support: 27
- if:
    rise: [null, 28.545]
    peak_cos: [0.9975, null]
  votes: {still: 1000}
  support: 26
- if:
    rise: [28.545, null]
    peak_cos: [null, 0.564]
    probe_hold: [null, 0.1805]
  votes: {moving: 1000}
  support: 127
- if:
    rise: [28.545, 88.065]
    peak_cos: [null, 0.564]
    probe_hold: [0.1805, null]
  votes: {moving: 1000}
  support: 65
- if:
    rise: [88.065, null]
    peak_cos: [null, 0.564]
    probe_hold: [0.1805, null]
    stop_force: [null, 239.005]
    change: [null, 0.055999999999999994]
    force: [null, 292.95000000000005]
  votes: {still: 1000}
  support: 2
- if:
    rise: [88.065, null]
    peak_cos: [null, 0.564]
    probe_hold: [0.1805, null]
    stop_force: [239.005, 386.885]
    change: [null, 0.055999999999999994]
    force: [null, 292.95000000000005]
  votes: {moving: 1000}
  support: 7
- if:
    rise: [88.065, null]
    peak_cos: [null, 0.564]
    probe_hold: [0.1805, null]
    stop_force: [null, 386.885]
    change: [null, 0.055999999999999994]
    force: [292.95000000000005, null]
  votes: {still: 1000}
  support: 5
- if:
    rise: [88.065, null]
    peak_cos: [null, 0.564]
    probe_hold: [0.1805, null]
    stop_force: [null, 386.885]
    change: [0.055999999999999994, null]
  votes: {moving: 1000}
  support: 15
- if:
    rise: [88.065, null]
    peak_cos: [null, 0.564]
    probe_hold: [0.1805, null]
    stop_force: [386.885, null]
  votes: {moving: 1000}
  support: 40
- if:
    rise: [28.545, null]
    peak_cos: [0.564, null]
    change: [null, 0.0995]
    probe_peak: [null, 1.0785]
    probe_hold: [null, 0.23399999999999999]
    onset_cos: [null, 0.8214999999999999]
    trend: [null, 0.0875]
  votes: {still: 1000}
  support: 85
- if:
    rise: [28.545, null]
    peak_cos: [0.564, null]
    change: [null, 0.0995]
    probe_peak: [null, 1.0785]
    probe_hold: [null, 0.23399999999999999]
    onset_cos: [null, 0.8214999999999999]
    trend: [0.0875, null]
  votes: {moving: 333, still: 667}
  support: 3
- if:
    rise: [28.545, null]
    peak_cos: [0.564, null]
    change: [null, 0.0995]
    probe_peak: [null, 1.0785]
    probe_hold: [null, 0.23399999999999999]
    onset_cos: [0.8214999999999999, 0.978]
    trend: [null, -0.035]
  votes: {still: 1000}
  support: 6
- if:
    rise: [28.545, null]
    peak_cos: [0.564, null]
    change: [null, 0.0995]
    probe_peak: [null, 1.0785]
    probe_hold: [null, 0.23399999999999999]
    onset_cos: [0.8214999999999999, 0.978]
    trend: [-0.035, null]
    push_kept: [null, 0.4845]
  votes: {still: 1000}
  support: 3
- if:
    rise: [28.545, null]
    peak_cos: [0.564, null]
    change: [null, 0.0995]
    probe_peak: [null, 1.0785]
    probe_hold: [null, 0.23399999999999999]
    onset_cos: [0.8214999999999999, 0.978]
    trend: [-0.035, null]
    push_kept: [0.4845, null]
  votes: {moving: 727, still: 273}
  support: 11
- if:
    rise: [28.545, null]
    peak_cos: [0.564, null]
    change: [null, 0.0995]
    probe_peak: [null, 1.0785]
    probe_hold: [null, 0.23399999999999999]
    onset_cos: [0.978, null]
    probe_mid: [null, 0.0085]
    probe_first: [null, 6.175]
  votes: {moving: 1000}
  support: 1
- if:
    rise: [28.545, null]
    peak_cos: [0.564, null]
    change: [null, 0.0995]
    probe_peak: [null, 1.0785]
    probe_hold: [null, 0.23399999999999999]
    onset_cos: [0.978, null]
    probe_mid: [null, 0.0085]
    probe_first: [6.175, null]
  votes: {moving: 18, still: 982}
  support: 55
- if:
    rise: [28.545, null]
    peak_cos: [0.564, null]
    change: [null, 0.0995]
    probe_peak: [null, 1.0785]
    probe_hold: [null, 0.23399999999999999]
    onset_cos: [0.978, null]
    probe_mid: [0.0085, null]
  votes: {still: 1000}
  support: 306
- if:
    rise: [28.545, null]
    peak_cos: [0.564, null]
    change: [null, 0.0995]
    probe_peak: [null, 1.0785]
    probe_hold: [0.23399999999999999, null]
    trend: [null, -0.008]
    stop_force: [null, 666.57]
  votes: {moving: 1000}
  support: 9
- if:
    rise: [28.545, null]
    peak_cos: [0.564, null]
    change: [null, 0.0995]
    probe_peak: [null, 1.0785]
    probe_hold: [0.23399999999999999, null]
    trend: [null, -0.008]
    stop_force: [666.57, null]
  votes: {still: 1000}
  support: 1
- if:
    rise: [28.545, null]
    peak_cos: [0.564, null]
    change: [null, 0.0115]
    probe_peak: [null, 1.0785]
    probe_hold: [0.23399999999999999, null]
    trend: [-0.008, null]
    lateral_share: [null, 0.4445]
  votes: {still: 1000}
  support: 1
- if:
    rise: [28.545, null]
    peak_cos: [0.564, null]
    change: [0.0115, 0.0995]
    probe_peak: [null, 1.0785]
    probe_hold: [0.23399999999999999, null]
    trend: [-0.008, null]
    lateral_share: [null, 0.4445]
  votes: {moving: 1000}
  support: 8
- if:
    rise: [28.545, null]
    peak_cos: [0.564, null]
    change: [null, 0.0995]
    probe_peak: [null, 1.0785]
    probe_hold: [0.23399999999999999, null]
    trend: [-0.008, null]
    lateral_share: [0.4445, null]
  votes: {still: 1000}
  support: 18
- if:
    rise: [28.545, null]
    peak_cos: [0.564, null]
    change: [null, 0.031]
    probe_peak: [1.0785, null]
    stop_force: [null, 340.36]
  votes: {still: 1000}
  support: 25
- if:
    rise: [28.545, null]
    peak_cos: [0.564, null]
    change: [0.031, 0.034]
    probe_peak: [1.0785, null]
    stop_force: [null, 340.36]
  votes: {moving: 1000}
  support: 4
- if:
    rise: [28.545, null]
    peak_cos: [0.564, null]
    change: [0.034, 0.0995]
    probe_peak: [1.0785, null]
    stop_force: [null, 118.14500000000001]
    trend: [null, -0.006]
    onset_cos: [null, 0.3405]
  votes: {moving: 1000}
  support: 2
- if:
    rise: [28.545, null]
    peak_cos: [0.564, null]
    change: [0.034, 0.0995]
    probe_peak: [1.0785, null]
    stop_force: [null, 118.14500000000001]
    trend: [null, -0.006]
    onset_cos: [0.3405, null]
  votes: {still: 1000}
  support: 4
- if:
    rise: [28.545, null]
    peak_cos: [0.564, null]
    change: [0.034, 0.0995]
    probe_peak: [1.0785, null]
    stop_force: [null, 118.14500000000001]
    trend: [-0.006, null]
  votes: {moving: 1000}
  support: 7
- if:
    rise: [28.545, null]
    peak_cos: [0.564, 0.7495]
    change: [0.034, 0.0995]
    probe_peak: [1.0785, null]
    stop_force: [118.14500000000001, 340.36]
  votes: {still: 1000}
  support: 19
- if:
    rise: [28.545, null]
    peak_cos: [0.7495, null]
    change: [0.034, 0.0995]
    probe_peak: [1.0785, null]
    stop_force: [118.14500000000001, 340.36]
    probe_mid: [null, 0.7785]
  votes: {still: 1000}
  support: 13
- if:
    rise: [28.545, null]
    peak_cos: [0.7495, null]
    change: [0.034, 0.0995]
    probe_peak: [1.0785, null]
    stop_force: [118.14500000000001, 340.36]
    probe_mid: [0.7785, null]
  votes: {moving: 1000}
  support: 4
- if:
    rise: [28.545, null]
    peak_cos: [0.564, null]
    change: [null, 0.0995]
    probe_peak: [1.0785, null]
    stop_force: [340.36, null]
    probe_mid: [null, 0.34199999999999997]
  votes: {moving: 933, still: 67}
  support: 15
- if:
    rise: [28.545, null]
    peak_cos: [0.564, null]
    change: [null, 0.0995]
    probe_peak: [1.0785, null]
    stop_force: [340.36, null]
    probe_mid: [0.34199999999999997, null]
    lateral_share: [null, 0.138]
  votes: {moving: 1000}
  support: 3
- if:
    rise: [28.545, null]
    peak_cos: [0.564, null]
    change: [null, 0.0995]
    probe_peak: [1.0785, null]
    stop_force: [340.36, null]
    probe_mid: [0.34199999999999997, null]
    lateral_share: [0.138, null]
  votes: {still: 1000}
  support: 7
- if:
    rise: [28.545, null]
    peak_cos: [0.564, null]
    change: [0.0995, null]
    probe_hold: [null, 0.45699999999999996]
    onset_cos: [null, 0.9844999999999999]
    probe_mid: [null, 0.0175]
  votes: {moving: 1000}
  support: 65
- if:
    rise: [28.545, null]
    peak_cos: [0.564, null]
    change: [0.0995, null]
    probe_hold: [null, 0.45699999999999996]
    onset_cos: [null, 0.9844999999999999]
    probe_mid: [0.0175, null]
    probe_peak: [null, 1.1284999999999998]
    probe_follow: [null, 0.1635]
  votes: {moving: 1000}
  support: 3
- if:
    rise: [28.545, null]
    peak_cos: [0.564, null]
    change: [0.0995, null]
    probe_hold: [null, 0.45699999999999996]
    onset_cos: [null, 0.9844999999999999]
    probe_mid: [0.0175, null]
    probe_peak: [null, 1.1284999999999998]
    probe_follow: [0.1635, null]
    turn_cos: [null, 0.3545]
  votes: {moving: 1000}
  support: 1
- if:
    rise: [28.545, null]
    peak_cos: [0.564, null]
    change: [0.0995, null]
    probe_hold: [null, 0.45699999999999996]
    onset_cos: [null, 0.9844999999999999]
    probe_mid: [0.0175, null]
    probe_peak: [null, 1.1284999999999998]
    probe_follow: [0.1635, null]
    turn_cos: [0.3545, null]
  votes: {still: 1000}
  support: 22
- if:
    rise: [28.545, null]
    peak_cos: [0.564, null]
    change: [0.0995, null]
    probe_hold: [null, 0.1365]
    onset_cos: [null, 0.9844999999999999]
    probe_mid: [0.0175, null]
    probe_peak: [1.1284999999999998, null]
  votes: {moving: 926, still: 74}
  support: 27
- if:
    rise: [28.545, null]
    peak_cos: [0.564, 0.8325]
    change: [0.0995, null]
    probe_hold: [0.1365, 0.45699999999999996]
    onset_cos: [null, 0.9844999999999999]
    probe_mid: [0.0175, null]
    probe_peak: [1.1284999999999998, null]
  votes: {still: 1000}
  support: 5
- if:
    rise: [28.545, null]
    peak_cos: [0.8325, null]
    change: [0.0995, null]
    probe_hold: [0.1365, 0.45699999999999996]
    onset_cos: [null, 0.9844999999999999]
    probe_mid: [0.0175, null]
    probe_peak: [1.1284999999999998, null]
  votes: {moving: 1000}
  support: 2
- if:
    rise: [28.545, null]
    peak_cos: [0.564, null]
    change: [0.0995, null]
    probe_hold: [null, 0.45699999999999996]
    onset_cos: [0.9844999999999999, null]
    force: [null, 347.53499999999997]
  votes: {still: 1000}
  support: 81
- if:
    rise: [28.545, null]
    peak_cos: [0.564, null]
    change: [0.0995, null]
    probe_hold: [null, 0.45699999999999996]
    onset_cos: [0.9844999999999999, null]
    force: [347.53499999999997, null]
    stop_force: [null, 600.715]
    trend: [null, -0.0475]
    axis_cos: [null, 0.9535]
  votes: {moving: 1000}
  support: 2
- if:
    rise: [28.545, null]
    peak_cos: [0.564, null]
    change: [0.0995, null]
    probe_hold: [null, 0.45699999999999996]
    onset_cos: [0.9844999999999999, null]
    force: [347.53499999999997, null]
    stop_force: [null, 600.715]
    trend: [null, -0.0475]
    axis_cos: [0.9535, null]
  votes: {still: 1000}
  support: 12
- if:
    rise: [28.545, null]
    peak_cos: [0.564, null]
    change: [0.0995, null]
    probe_hold: [null, 0.45699999999999996]
    onset_cos: [0.9844999999999999, null]
    force: [347.53499999999997, null]
    stop_force: [null, 600.715]
    trend: [-0.0475, null]
  votes: {moving: 1000}
  support: 4
- if:
    rise: [28.545, null]
    peak_cos: [0.564, null]
    change: [0.0995, null]
    probe_hold: [null, 0.45699999999999996]
    onset_cos: [0.9844999999999999, null]
    force: [347.53499999999997, null]
    stop_force: [600.715, null]
  votes: {moving: 1000}
  support: 9
- if:
    rise: [28.545, 240.61]
    peak_cos: [0.564, null]
    change: [0.0995, null]
    probe_hold: [0.45699999999999996, null]
  votes: {moving: 1000}
  support: 31
- if:
    rise: [240.61, null]
    peak_cos: [0.564, null]
    change: [0.0995, null]
    probe_hold: [0.45699999999999996, null]
  votes: {moving: 750, still: 250}
  support: 4
trained:
  examples: 1771
  classes: {moving: 1007, still: 764}
  members: 25
  accuracy: 0.9904
  out_of_bag_accuracy: 0.9447
