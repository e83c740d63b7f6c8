"""Signals to symbols: turning a continuous feature into qualitative values (§IV-A-1, §V-B-2).

Both transformations of the paper's rule R5 are here. Each takes the feature
values of the examples at a node and returns *cut points*: the qualitative
values are the intervals ``]-inf, c1[``, ``[c1, c2[``, ..., ``[ck, +inf[``.

R5.1, "blind" discretisation (:func:`equal_width_cuts`)
    ``sturges(N) = 1 + ceil(log2 N)`` intervals of equal width between the
    smallest and largest value (the same count as ``numpy.histogram(bins="sturges")``).
R5.2, the paper's method (:func:`class_interval_cuts`, Fig. 12)
    For each class: a histogram of the class's values with ``sturges(N_class)``
    intervals; normal, exponential and uniform distributions fitted to the
    values and compared by the chi-square statistic
    ``Σ (N_i − N·q_i)² / (N·q_i)``; the best fit (lowest χ²) gives the interval
    where the class really occurs, the central ``1 − significance`` of the
    fitted distribution, which drops the values the class takes only rarely;
    that interval is clipped to the values seen. The default significance
    rate is 0.02 (the central 98 %): with the few dozen examples per class of
    the paper's data, 95 % intervals drop values the class does take (measured
    in ``bench/bench_learning.py`` on LP1, LP4 and synthetic traces). The
    qualitative values of the feature are the pieces into which all class
    intervals cut the line (their intersections); neighbouring pieces where
    the same classes occur are merged, and a gap where no class occurs is
    split at its middle between its neighbours.

Everything is vectorised over features: one call handles all columns of the
examples at a node.

>>> import numpy as np
>>> sturges(117), sturges(88), sturges(1)
(8, 8, 1)
>>> x = np.r_[np.linspace(0, 1, 20), np.linspace(5, 6, 20)][:, None]
>>> y = np.r_[np.zeros(20, int), np.ones(20, int)]
>>> cuts = class_interval_cuts(x, y, 2)[0]
>>> [float(c) for c in cuts]      # one boundary, in the gap between the two classes
[3.0]
>>> [str(v) for v in qualitative_values("mean_Fz_2of3", cuts)]
['mean_Fz_2of3 in ]-inf, 3[', 'mean_Fz_2of3 in [3, +inf[']
"""
from learning.discretize.blind import MAX_MIDPOINTS, equal_width_cut_matrix, equal_width_cuts, midpoint_cut_matrix, midpoint_cuts
from learning.discretize.class_intervals import class_interval_cut_matrix, class_interval_cuts, unit_cut_matrices
from learning.discretize.fit import (DEFAULT_SIGNIFICANCE, DISTRIBUTIONS, DistributionFit, class_intervals,
                                     fit_distributions)
from learning.discretize.values import QualitativeValue, pad_cuts, qualitative_values, sturges, unpad_cuts

__all__ = ["DEFAULT_SIGNIFICANCE", "DISTRIBUTIONS", "MAX_MIDPOINTS", "DistributionFit", "QualitativeValue",
           "class_interval_cut_matrix", "class_interval_cuts", "class_intervals", "equal_width_cut_matrix",
           "equal_width_cuts", "fit_distributions", "midpoint_cut_matrix", "midpoint_cuts", "pad_cuts",
           "qualitative_values", "sturges", "unit_cut_matrices", "unpad_cuts"]
