"""Cell: the frame system (the paper's abstract machine) and the simulated cell."""
