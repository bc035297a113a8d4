import numpy as np
import pytest

from wallfollow import datasets
from wallfollow.robustness import MAX_RANGE, add_noise, fail_sensors, robustness_curves


def test_simplify_recomputes_the_datasets_simplified_distances():
    raw, _ = datasets.load(24)
    four, _ = datasets.load(4)
    two, _ = datasets.load(2)
    assert np.array_equal(datasets.simplify(raw, 4), four.to_numpy())
    assert np.array_equal(datasets.simplify(raw, 2), two.to_numpy())
    arcs = datasets.find_simplified_arcs(raw, four)
    assert {c: arcs.loc[c, "sensors"] for c in arcs.index} == datasets.SIMPLIFIED_ARCS


def test_simplify_refuses_the_wrong_shape():
    with pytest.raises(ValueError, match=r"shape \(3, 4\).*US1"):
        datasets.simplify(np.zeros((3, 4)), 2)


def test_a_failed_front_sensor_at_zero_reads_as_an_obstacle_in_front():
    readings = np.full((2, 24), 3.0)
    failed = fail_sensors(readings, [12], mode="zero")  # US13, in the front arc
    assert datasets.simplify(failed, 2)[:, 0].tolist() == [0.0, 0.0]
    assert datasets.simplify(fail_sensors(readings, [12], "max"), 2)[:, 0].tolist() == [3.0, 3.0]
    assert readings[0, 12] == 3.0  # the input is not changed
    with pytest.raises(ValueError, match="mode='broken'"):
        fail_sensors(readings, [0], "broken")


def test_noise_stays_in_the_sonars_range_and_is_seeded():
    readings = np.full((200, 24), 4.9)
    noisy = add_noise(readings, 0.5, random_state=1)
    assert noisy.max() <= MAX_RANGE and noisy.min() >= 0
    assert np.array_equal(noisy, add_noise(readings, 0.5, random_state=1))
    assert np.array_equal(add_noise(readings, 0.0), readings)


def test_robustness_curves_degrade_with_noise_and_failures(tmp_path):
    curves = robustness_curves(["DT"], 2, noise_levels=(0.0, 0.3), failed_counts=(0, 6),
                               n_draws=3, cache_dir=tmp_path)
    mean = curves.groupby(["corruption", "level"]).accuracy.mean()
    assert mean["noise", 0.0] == 1.0
    assert mean["noise", 0.3] < 0.8
    assert mean["failed-zero", 6] < mean["failed-max", 6] < 1.0
    again = robustness_curves(["DT"], 2, noise_levels=(0.0, 0.3), failed_counts=(0, 6),
                              n_draws=3, cache_dir=tmp_path)
    assert again.equals(curves)
    assert len(list(tmp_path.glob("robustness-*.csv"))) == 1
