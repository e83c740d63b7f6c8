"""Engine: the CLIPS engine, the causal graph, the supervisor, the journal and the CLI."""
