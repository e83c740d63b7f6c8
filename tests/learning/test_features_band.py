"""Features read force profiles as people do; the nominal band says which channel left it, when, by how much."""
from __future__ import annotations

import numpy as np
import pytest

from learning.band import NominalBand
from learning.features import FeatureExtractor


def test_feature_names_and_values_on_a_known_profile():
    fx = FeatureExtractor()
    assert len(fx.names_) == 30
    assert fx.names_[:5] == ["mean_Fx_1of3", "mean_Fx_2of3", "mean_Fx_3of3", "slope_Fx", "mono_Fx"]
    t = np.zeros((2, 15, 6))
    t[0, :, 2] = np.arange(15) * 2.0          # Fz rises by 2 per sample
    t[1, :, 3] = -np.arange(15) ** 2 / 10.0   # Tx falls, faster and faster
    X = fx.transform(t)
    f0 = dict(zip(fx.names_, X[0]))
    f1 = dict(zip(fx.names_, X[1]))
    assert f0["mean_Fz_1of3"] == pytest.approx(4.0) and f0["mean_Fz_3of3"] == pytest.approx(24.0)
    assert f0["slope_Fz"] == pytest.approx(2.0)
    assert f0["mono_Fz"] == 1.0 and f1["mono_Tx"] == -1.0 and f0["mono_Tx"] == 0.0
    assert f1["slope_Tx"] < 0


def test_paper_feature_set_has_seven_per_profile():
    fx = FeatureExtractor(window_slopes=True, slopes=False)
    assert len(fx.names_) == 42
    X = fx.transform(np.tile(np.arange(15.0)[:, None], (1, 6))[None])
    f = dict(zip(fx.names_, X[0]))
    assert f["slope_Ty_2of3"] == pytest.approx(1.0) and f["mean_Ty_2of3"] == pytest.approx(7.0)


def test_transform_rejects_wrong_shapes():
    with pytest.raises(ValueError):
        FeatureExtractor().transform(np.zeros((3, 15, 5)))
    with pytest.raises(ValueError):
        FeatureExtractor(n_windows=4).transform(np.zeros((1, 3, 6)))


def test_band_reports_channel_sample_and_amount():
    rng = np.random.default_rng(3)
    nominal = rng.normal(0.0, 1.0, size=(50, 15, 6))
    nominal[:, :, 2] += 60.0
    band = NominalBand.fit(nominal, k=3.0)
    assert band.low.shape == band.high.shape == (15, 6)
    quiet = band.mean.copy()
    assert band.check(quiet) == []
    hit = quiet.copy()
    hit[7, 2] = band.high[7, 2] + 12.5       # Fz, 12.5 above the band at sample 7
    hit[11, 4] = band.low[11, 4] - 2.0        # Ty, 2 below at sample 11
    breaches = band.check(hit)
    assert [(b.channel, b.sample) for b in breaches] == [("Fz", 7), ("Ty", 11)]
    assert breaches[0].amount == pytest.approx(12.5) and breaches[1].amount == pytest.approx(-2.0)
    b = band.check_sample(7, hit[7])
    assert b.channel == "Fz" and b.amount == pytest.approx(12.5)
    assert band.check_sample(3, quiet[3]) is None


def test_check_sample_agrees_with_the_whole_trace_check_sample_by_sample():
    # The per-sample check (the one run on every sample of a guarded move) and
    # the trace check must see the same breaches: none, or the worst one in std.
    rng = np.random.default_rng(11)
    band = NominalBand.fit(rng.normal(0.0, 1.0, size=(20, 40, 6)), k=2.0)
    for _ in range(30):
        trace = rng.normal(0.0, 1.6, size=(40, 6))
        trace[rng.integers(0, 40), rng.integers(0, 6)] = np.nan      # a NaN compares inside
        by_sample: dict[int, list] = {}
        for br in band.check(trace):
            by_sample.setdefault(br.sample, []).append(br)
        for i in range(40):
            for sample in (trace[i], list(trace[i]), trace[i:i + 1]):    # array, list, (1, 6)
                got = band.check_sample(i, sample)
                if i not in by_sample:
                    assert got is None
                else:
                    worst = max(by_sample[i], key=lambda b: abs(b.amount) / band.std[i][band.channels.index(b.channel)])
                    assert got == worst


def test_constant_nominal_channel_gets_a_floor_not_a_zero_width_band():
    nominal = np.zeros((10, 15, 6))
    nominal[:, :, 2] = 60.0 + np.random.default_rng(0).normal(0, 2, size=(10, 15))
    band = NominalBand.fit(nominal)
    assert np.all(band.std[:, 5] > 0)           # Tz never moved in training
    trace = band.mean.copy()
    trace[:, 5] = 0.3                           # sensor noise of a fraction of a count
    assert band.check(trace) == []
    trace[4, 5] = 5.0
    assert [(b.channel, b.sample) for b in band.check(trace)] == [("Tz", 4)]


def test_band_round_trips_as_plain_data():
    band = NominalBand.fit(np.random.default_rng(1).normal(size=(5, 15, 6)), k=2.0)
    again = NominalBand.from_dict(band.to_dict())
    np.testing.assert_array_equal(again.high, band.high)
    assert again.k == 2.0
