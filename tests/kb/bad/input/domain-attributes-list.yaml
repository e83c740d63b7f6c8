# expect: KB101 3
name: broken
attributes: [behavior, failure_type]
top_level: [behavior]
