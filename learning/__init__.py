"""Learning: features, signals to symbols, CONDIS, SKIL, evaluation, rule export, example store."""
