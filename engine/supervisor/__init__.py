"""Supervisor: dispatch, monitoring, diagnosis, recovery, training (paper section II)."""
