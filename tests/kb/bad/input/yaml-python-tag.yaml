# expect: KB101 2
nodes: !!python/object/apply:os.system ["touch pwned"]
