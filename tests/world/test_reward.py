"""The vector reward (eqs. 13-19) and scalarisation (eq. 20), case by case by hand."""

from __future__ import annotations

import math

import numpy as np
import pytest

from sesn.reward import (
    RewardParams,
    angular_smoothness_reward,
    collision_reward,
    continuous_smoothness_reward,
    footprint_range,
    goal_progress_reward,
    linear_smoothness_reward,
    living_reward,
    people_speed_reward,
    proximity_range,
    proximity_reward,
    scalarise,
    slow_reward,
    speed_limit_reward,
    vector_reward,
)

P = RewardParams(d_c=0.4, d_s=1.0, v_min=0.1, v_c=0.2, phi_c=0.4, gamma_g=20.0)


def test_proximity_term_measures_comfort_apart_from_contact() -> None:
    # comfort = l_min is eq. 14 exactly
    for l_min in (0.3, 0.55, 0.7, 1.0, 2.0):
        assert proximity_reward(l_min, l_min, P.d_c, P.d_s, 0.0) == collision_reward(
            l_min, P.d_c, P.d_s)
    # a wall at 0.7 m and nobody near: no comfort penalty; a person at 0.7 m: eq. 14's value
    assert proximity_reward(0.7, np.inf, P.d_c, P.d_s, 0.0) == 0.0
    assert proximity_reward(0.7, 0.7, P.d_c, P.d_s, 0.0) == pytest.approx(-2.5)
    # contact (l_min <= d_c) costs -10 whatever the comfort distance
    assert proximity_reward(0.3, np.inf, P.d_c, P.d_s, 0.0) == -10.0
    # a shorter comfort distance d_w for anything: a wall at 0.5 m costs -10 ((0.6-0.5)/0.2)^2,
    # one at 0.7 m nothing; the worse of the two terms applies
    assert proximity_reward(0.5, np.inf, P.d_c, P.d_s, 0.6) == pytest.approx(-2.5)
    assert proximity_reward(0.7, np.inf, P.d_c, P.d_s, 0.6) == 0.0
    assert proximity_reward(0.5, 0.9, P.d_c, P.d_s, 0.6) == pytest.approx(-2.5)
    assert proximity_reward(0.5, 0.5, P.d_c, P.d_s, 0.6) == pytest.approx(-10 * (0.5 / 0.6) ** 2)
    with pytest.raises(ValueError, match="d_w"):
        RewardParams(d_w=1.5)
    with pytest.raises(ValueError, match="comfort must be one of"):
        RewardParams(comfort="walls")


def test_collision_term_eq14() -> None:
    assert collision_reward(0.3, P.d_c, P.d_s) == -10.0
    assert collision_reward(0.4, P.d_c, P.d_s) == -10.0  # l_min <= d_c
    # halfway between d_c and d_s: -10 * 0.5^2
    assert collision_reward(0.7, P.d_c, P.d_s) == pytest.approx(-2.5)
    assert collision_reward(1.0, P.d_c, P.d_s) == pytest.approx(0.0)  # d_s itself
    assert collision_reward(1.5, P.d_c, P.d_s) == 0.0
    # batched
    np.testing.assert_allclose(collision_reward(np.array([0.1, 0.85, 3.0]), P.d_c, P.d_s),
                               [-10.0, -10 * 0.25**2, 0.0])


def test_speed_limit_term_eq15() -> None:
    assert speed_limit_reward(0.5, 0.5) == 0.0
    assert speed_limit_reward(0.51, 0.5) == -10.0
    np.testing.assert_array_equal(speed_limit_reward(np.array([0.2, 0.9]), np.array([1.0, 0.5])),
                                  [0.0, -10.0])


def test_efficiency_terms_eq16_eq17() -> None:
    assert living_reward(0.3) == -1.0
    assert goal_progress_reward(10.0, 9.9, 20.0) == pytest.approx(2.0)
    assert goal_progress_reward(10.0, 10.05, 20.0) == pytest.approx(-1.0)
    assert slow_reward(0.1, 0.1) == -5.0
    assert slow_reward(0.0, 0.1) == -5.0
    assert slow_reward(0.11, 0.1) == 0.0


def test_smoothness_terms_eq18_eq19() -> None:
    assert linear_smoothness_reward(0.5, 0.3, 0.2) == 0.0  # |dv| = v_c is allowed
    assert linear_smoothness_reward(0.5, 0.25, 0.2) == -2.0
    assert angular_smoothness_reward(-0.3, 0.1, 0.4) == 0.0
    assert angular_smoothness_reward(-0.3, 0.2, 0.4) == -2.0


def test_continuous_smoothness_term_by_hand() -> None:
    # k = 0.5: |dv| 0.1 of v_c 0.2, |dphi| 0.2 of phi_c 0.4, |phi| 0.3 of PHI_MAX 1 ->
    # -0.5 (0.5 + 0.5 + 0.3) = -0.65, whatever the sign of the turn
    assert continuous_smoothness_reward(0.6, 0.5, 0.3, 0.1, 0.2, 0.4, 0.5) == pytest.approx(-0.65)
    assert continuous_smoothness_reward(0.5, 0.6, -0.3, -0.1, 0.2, 0.4, 0.5) == pytest.approx(
        -0.65)
    assert continuous_smoothness_reward(0.6, 0.5, 0.3, 0.1, 0.2, 0.4, 0.0) == 0.0  # the paper
    assert continuous_smoothness_reward(0.5, 0.5, 0.0, 0.0, 0.2, 0.4, 0.5) == 0.0  # straight on
    # in the vector reward it adds to eqs. 18-19's thresholded terms (here |dv| 0.3 > v_c: -2)
    smooth = RewardParams(d_c=0.4, d_s=1.0, v_c=0.2, phi_c=0.4, gamma_g=20.0, smooth_cost=0.5)
    r = vector_reward(3.5, 0.8, 0.2, 0.5, 0.2, 5.0, 4.92, 1.0, smooth)
    assert r[2] == pytest.approx(-2.0 - 0.5 * (0.3 / 0.2 + 0.0 + 0.2))
    np.testing.assert_allclose(r[:2], vector_reward(3.5, 0.8, 0.2, 0.5, 0.2, 5.0, 4.92, 1.0,
                                                    P)[:2])
    with pytest.raises(ValueError, match="smooth_cost"):
        RewardParams(smooth_cost=-1.0)
    with pytest.raises(ValueError, match="smooth_cost > 0 needs"):
        RewardParams(smooth_cost=0.5, v_c=0.0)


def test_people_speed_term_by_hand() -> None:
    # k = 2, d_c 0.35, d_p 2.0: a person 1.175 m away is half way in (f = 0.5);
    # at v = 0.6 -> -2 * 0.36 * 0.5 = -0.36; at v = 0.3 a quarter of that
    assert people_speed_reward(0.6, 1.175, 0.35, 2.0, 2.0) == pytest.approx(-0.36)
    assert people_speed_reward(0.3, 1.175, 0.35, 2.0, 2.0) == pytest.approx(-0.09)
    assert people_speed_reward(1.0, 0.2, 0.35, 2.0, 2.0) == pytest.approx(-2.0)  # f capped at 1
    assert people_speed_reward(1.0, 2.0, 0.35, 2.0, 2.0) == 0.0  # at d_p and beyond: none
    assert people_speed_reward(1.0, math.inf, 0.35, 2.0, 2.0) == 0.0  # no person
    assert people_speed_reward(1.0, 0.5, 0.35, 2.0, 0.0) == 0.0  # k = 0: the paper
    # in the vector reward it adds to r_s only, measured to people (comfort), not to l_min
    social = RewardParams(comfort="people", d_w=0.6, people_speed_cost=2.0)
    plain = RewardParams(comfort="people", d_w=0.6)
    args = (3.5, 0.6, 0.0, 0.6, 0.0, 5.0, 4.94, 1.0)
    r, r0 = vector_reward(*args, social, comfort=1.175), vector_reward(*args, plain, comfort=1.175)
    assert r[0] == pytest.approx(r0[0] - 0.36)
    np.testing.assert_allclose(r[1:], r0[1:])
    with pytest.raises(ValueError, match="needs comfort: people"):
        RewardParams(people_speed_cost=1.0)
    with pytest.raises(ValueError, match="people_speed_cost must not be negative"):
        RewardParams(comfort="people", people_speed_cost=-1.0)
    with pytest.raises(ValueError, match="d_p > d_c"):
        RewardParams(comfort="people", d_p=0.3)


def test_vector_reward_by_hand() -> None:
    # l_min 0.7 -> r_c = -2.5; v 0.8 in a 0.5 zone -> r_vl = -10; r_s = -12.5
    # r_e = -1 + 20 (5.0 - 4.92) + 0 = 0.6; |dv| = 0.5 > 0.2 and |dphi| = 0.5 > 0.4 -> r_m = -4
    r = vector_reward(0.7, 0.8, 0.5, 0.3, 0.0, 5.0, 4.92, 0.5, P)
    np.testing.assert_allclose(r, [-12.5, 0.6, -4.0], atol=1e-12)
    # a quiet step: far from everything, creeping (v <= v_min), no change
    r = vector_reward(3.5, 0.05, 0.0, 0.05, 0.0, 5.0, 4.995, 1.0, P)
    np.testing.assert_allclose(r, [0.0, -1.0 + 0.1 - 5.0, 0.0], atol=1e-12)


def test_vector_reward_batched_shape() -> None:
    n = 5
    r = vector_reward(np.full(n, 2.0), np.full(n, 0.5), np.zeros(n), np.full(n, 0.5),
                      np.zeros(n), np.full(n, 3.0), np.full(n, 2.95), np.ones(n), P)
    assert r.shape == (n, 3)
    np.testing.assert_allclose(r[:, 1], -1.0 + 20 * 0.05, atol=1e-12)


def test_scalarise_eq20() -> None:
    w = np.array([0.5, 0.4, 0.1])
    r = np.array([-10.0, 1.0, -2.0])
    assert scalarise(w, r) == pytest.approx(-5.0 + 0.4 - 0.2)
    ws = np.array([[1.0, 0.0, 0.0], [0.0, 0.5, 0.5]])
    rs = np.array([[-1.0, 2.0, 3.0], [-1.0, 2.0, 3.0]])
    np.testing.assert_allclose(scalarise(ws, rs), [-1.0, 2.5])


def test_params_validation() -> None:
    with pytest.raises(ValueError, match="d_c < d_s"):
        RewardParams(d_c=1.0, d_s=0.5)
    with pytest.raises(ValueError, match="circumradius"):
        RewardParams(d_c=0.1)
    defaults = RewardParams()
    assert defaults.gamma_g == pytest.approx(20.0)


def _one_return(angle: float, r: float) -> np.ndarray:
    """A 360-degree scan with one return at ``angle`` (robot frame) and nothing else in range."""
    from sesn.world.lidar import BEAM_ANGLES, LIDAR_RANGE

    ranges = np.full(BEAM_ANGLES.size, LIDAR_RANGE)
    ranges[int(np.argmin(np.abs(np.angle(np.exp(1j * (BEAM_ANGLES - angle))))))] = r
    return ranges


def test_footprint_range_measures_returns_to_the_rectangle() -> None:
    from sesn.world.lidar import BEAM_ANGLES
    from sesn.world.robot import CIRCUMRADIUS, FOOTPRINT_HALF

    half_l, half_w = FOOTPRINT_HALF
    # beside the robot (90 deg): 0.5 m from the centre is 0.3 m from the 0.2 m half-width side
    assert footprint_range(_one_return(math.pi / 2, 0.5)) == pytest.approx(
        0.3 + CIRCUMRADIUS, abs=1e-9)
    # ahead: 0.5 m from the centre is 0.25 m from the front
    assert footprint_range(_one_return(0.0, 0.5)) == pytest.approx(0.25 + CIRCUMRADIUS, abs=1e-9)
    # behind counts as well as ahead (the LiDAR sees all round)
    assert footprint_range(_one_return(-math.pi, 0.5)) == pytest.approx(
        0.25 + CIRCUMRADIUS, abs=1e-9)
    # at a corner direction the distance to the rectangle is range - circumradius (plus the
    # 2-degree beam's offset), so l equals the range there: the paper's measure
    k = int(np.argmin(np.abs(BEAM_ANGLES - math.atan2(half_w, half_l))))
    r = 0.45
    x, y = r * math.cos(BEAM_ANGLES[k]), r * math.sin(BEAM_ANGLES[k])
    expected = math.hypot(max(abs(x) - half_l, 0.0), max(abs(y) - half_w, 0.0)) + CIRCUMRADIUS
    assert footprint_range(_one_return(float(BEAM_ANGLES[k]), r)) == pytest.approx(expected)
    assert expected == pytest.approx(r, abs=0.01)
    # never less than the centre range's measure, the nearest return decides
    ranges = np.minimum(_one_return(math.pi / 2, 0.5), _one_return(0.3, 1.2))
    assert footprint_range(ranges) >= ranges.min() - 1e-9
    assert footprint_range(ranges) == pytest.approx(0.3 + CIRCUMRADIUS, abs=1e-9)


def test_proximity_range_follows_the_params() -> None:
    side = _one_return(math.pi / 2, 0.5)
    assert proximity_range(side, RewardParams()) == pytest.approx(0.5)
    assert proximity_range(side, RewardParams(proximity="footprint")) == pytest.approx(
        footprint_range(side))
    with pytest.raises(ValueError, match="proximity must be one of"):
        RewardParams(proximity="bumper")
