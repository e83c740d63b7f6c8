name: schema
attributes:
  behavior: normal
top_level: behavior
enabling:
  - [behavior, normal]
features:
  n_windows: three
  smoothing: true
label_map: [normal]
