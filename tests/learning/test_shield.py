"""The safety filter (sesn.agents.shield): it keeps safe actions, stops a robot driven at a
wall in a real env, steps out of an oncoming person's way, and travels with the policy file."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
import torch
from test_training import tiny_config

from sesn.agents import load_policy
from sesn.agents.checkpoint import CheckpointError, load_checkpoint, save_checkpoint
from sesn.agents.shield import STEER_SLACK, Shield, ShieldConfig, style_base, style_excess
from sesn.env import VectorFactoryNav, action_to_command
from sesn.observation import PREF_START, make_observation
from sesn.preferences import DEFAULT_PREFERENCE
from sesn.world.lidar import BEAM_ANGLES, N_BEAMS
from sesn.world.robot import CIRCUMRADIUS, DT, FOOTPRINT_HALF
from sesn.world.sim import WorldOptions

W = np.array([0.55, 0.35, 0.1])
FULL_AHEAD = np.array([[1.0, 0.0]], np.float32)


def wall_ahead(distance: float, max_range: float = 10.0) -> np.ndarray:
    """Ranges of a LiDAR facing a straight wall ``distance`` metres ahead."""
    cos = np.cos(BEAM_ANGLES)
    r = np.where(cos > 1e-6, distance / np.maximum(cos, 1e-6), max_range)
    return np.minimum(r, max_range)


def observation(ranges: np.ndarray, people: np.ndarray | None = None) -> np.ndarray:
    return make_observation(ranges, None, 0.0, 0.0, 0.0, 0.0, 0.0, (5.0, 0.0), W,
                            max_range=10.0, people=people, people_radius=0.25)[None]


def rollout(action: np.ndarray, steps: int) -> list[tuple[float, float, float]]:
    """The poses (x, y, heading) after each of ``steps`` steps of the command ``action`` from
    the origin, with the filter's own unicycle model (the heading's midpoint per step)."""
    v, phi = action_to_command(action)
    x = y = th = 0.0
    out = []
    for _ in range(steps):
        mid = th + 0.5 * phi * DT
        x, y, th = x + v * DT * math.cos(mid), y + v * DT * math.sin(mid), th + phi * DT
        out.append((x, y, th))
    return out


def test_a_safe_action_passes_unchanged():
    shield = Shield(ShieldConfig(), 10.0)
    obs = observation(np.full(N_BEAMS, 10.0))
    actions = np.array([[0.3, -0.2]], np.float32)
    np.testing.assert_array_equal(shield.filter(obs, actions), actions)
    assert shield.changed == 0 and shield.steps == 1


def test_full_speed_at_a_near_wall_is_slowed_to_what_keeps_the_clearance():
    cfg = ShieldConfig()
    shield = Shield(cfg, 10.0)
    out = shield.filter(observation(wall_ahead(0.6)), FULL_AHEAD)
    v, phi = action_to_command(out[0])
    assert shield.changed == 1
    # the centre may come no nearer than the clearance within the horizon
    reach = 0.6 - cfg.clearance
    for k in range(1, cfg.horizon + 1):
        heading = phi * DT * (k - 0.5)
        assert v * DT * k * math.cos(heading) <= reach + 1e-6


def test_a_robot_driven_at_a_wall_in_a_real_env_stops_without_touching_it():
    """Always full speed ahead towards the east wall of the empty room: the bare command
    collides, the filtered one never does and stops within a few cm of the clearance."""
    def drive(shielded: bool) -> tuple[str | None, float]:
        venv = VectorFactoryNav(1, "empty", seed=0, world_options=WorldOptions(lidar_range=10.0))
        venv.set_task(0, start=(7.0, 8.0, 0.0), goal=(2.0, 2.0))
        shield = Shield(ShieldConfig(), 10.0)
        obs, _ = venv.reset(seed=0)
        for _ in range(100):
            a = shield.filter(obs, FULL_AHEAD) if shielded else FULL_AHEAD
            obs, _, _, _, info = venv.step(a)
            if info["episodes"][0] is not None:
                return info["episodes"][0].outcome, math.nan
        return None, float(venv.world.pose[0, 0])

    assert drive(False)[0] == "collision"
    outcome, x = drive(True)
    assert outcome is None
    assert 10.0 - ShieldConfig().clearance - 0.12 <= x <= 10.0 - ShieldConfig().clearance


def test_a_stopped_robot_moves_out_of_the_way_of_a_person_walking_at_it():
    """A person 2 m ahead and 0.5 m to the left walking at the robot at 1 m/s: standing still,
    their body would pass 0.2 m from the robot centre within the people horizon, so the
    filter sends a command that is not standing still, and along its rollout the person's
    body keeps the clearance."""
    cfg = ShieldConfig()
    people = np.array([[2.0, 0.5, -1.0, 0.0]])  # map frame = robot frame here
    obs = observation(np.full(N_BEAMS, 10.0), people)
    stand = np.array([[-1.0, 0.0]], np.float32)
    shield = Shield(cfg, 10.0)
    out = shield.filter(obs, stand)
    assert shield.changed == 1
    for k, (x, y, _) in enumerate(rollout(out[0], cfg.people_horizon), start=1):
        gap = math.hypot(x - (2.0 - 1.0 * DT * k), y - 0.5) - cfg.person_radius
        assert gap >= cfg.people_clearance - 1e-6, k


def test_a_robot_creeping_along_a_wall_inside_the_margin_never_touches_it():
    """A slow straight command at 0.15 rad towards the room's north wall, in a real env: left
    bare until the footprint is 3 cm from the wall (inside the box margin), then either bare
    (it collides) or filtered: the filter may not let it close in at all (it once could by
    1 cm per horizon, so a slow creep reached the shelves in aisles at the smoothness corner;
    docs/learning.md What was tried 47)."""
    cfg = ShieldConfig(shape="box")
    creep = np.array([[2.0 * 0.06 - 1.0, 0.0]], np.float32)  # 0.06 m/s, straight on

    def wall_gap(venv: VectorFactoryNav) -> float:
        _, y, th = venv.world.pose[0, :3]
        return float(10.0 - y - FOOTPRINT_HALF[0] * abs(math.sin(th))
                     - FOOTPRINT_HALF[1] * math.cos(th))

    def drive(shielded: bool) -> tuple[str | None, float]:
        venv = VectorFactoryNav(1, "empty", seed=0, world_options=WorldOptions(lidar_range=10.0))
        venv.set_task(0, start=(3.0, 10.0 - CIRCUMRADIUS - 0.01, 0.15), goal=(2.0, 2.0))
        shield = Shield(cfg, 10.0)
        obs, _ = venv.reset(seed=0)
        while wall_gap(venv) > 0.03:
            obs, _, _, _, info = venv.step(creep)
            assert info["episodes"][0] is None
        closest = wall_gap(venv)
        for _ in range(150):
            a = shield.filter(obs, creep) if shielded else creep
            obs, _, _, _, info = venv.step(a)
            if info["episodes"][0] is not None:
                return info["episodes"][0].outcome, closest
            closest = min(closest, wall_gap(venv))
        return None, closest

    assert drive(False)[0] == "collision"
    outcome, closest = drive(True)
    assert outcome is None
    assert closest > 0.025  # it closed in by no more than the unicycle model's error


def test_a_robot_already_too_close_may_move_away():
    """Inside the clearance (a person stepped up to it) the limit is the distance it has, so
    backing off is allowed and closing in is not."""
    shield = Shield(ShieldConfig(), 10.0)
    obs = observation(wall_ahead(0.3))
    out = shield.filter(obs, FULL_AHEAD)
    v, _ = action_to_command(out[0])
    assert v == 0.0  # no speed towards the wall is safe; turning on the spot is


def styled(ranges: np.ndarray, w: tuple[float, float, float], people: np.ndarray | None = None,
           v: float = 0.0, phi: float = 0.0,
           goal: tuple[float, float] = (5.0, 0.0)) -> np.ndarray:
    return make_observation(ranges, None, 0.0, 0.0, 0.0, v, phi, goal, np.array(w),
                            max_range=10.0, people=people, people_radius=0.25)[None]


def test_the_excess_styles_are_neutral_at_the_default_preference_and_full_at_the_corners():
    """Everything but the steering margin (``style_people_base``, off here) scales with how
    far w lies above the default, so none of it acts there."""
    np.testing.assert_array_equal(style_excess(np.array(DEFAULT_PREFERENCE)), 0.0)
    np.testing.assert_array_equal(
        style_excess(np.array(DEFAULT_PREFERENCE, dtype=np.float32)), 0.0)  # as in obs
    np.testing.assert_allclose(style_excess(np.eye(3)), np.eye(3))
    np.testing.assert_allclose(style_excess(np.array([0.8, 0.1, 0.1])), [5 / 9, 0.0, 0.0])
    free = np.full(N_BEAMS, 10.0)
    person = np.array([(1.5, 0.45, -0.3, 0.0)])
    ask = np.array([[0.7, 0.4]], np.float32)
    off = ShieldConfig(style_people_margin=0.0, style_people_base=0.0, style_smoothing=0.0)
    plain = Shield(off, 10.0).filter(styled(free, DEFAULT_PREFERENCE, person), ask)
    style = Shield(ShieldConfig(style_people_margin=1.0, style_people_base=0.0,
                                style_smoothing=0.9), 10.0)
    np.testing.assert_array_equal(style.filter(styled(free, DEFAULT_PREFERENCE, person), ask),
                                  plain)


def closest_approach(cfg: ShieldConfig, action: np.ndarray, person: tuple[float, ...]) -> float:
    """Least distance from the robot centre to the body of a person (x, y, vx, vy) walking
    on, along the rollout of ``action`` over the people horizon."""
    return min(math.hypot(x - person[0] - person[2] * DT * k, y - person[1] - person[3] * DT * k)
               for k, (x, y, _) in enumerate(rollout(action, cfg.people_horizon), start=1)
               ) - cfg.person_radius


def test_a_safety_heavy_w_keeps_further_from_people():
    """A person standing 2.2 m ahead and 0.8 m to the left, the policy driving straight at
    full speed: with no style margin the command passes; with a style margin of 0.8 m a
    safety-heavy w (0.8: 5/9 of the way from the default's 0.55 to 1, so 0.44 m) is steered
    or slowed so that the person's body keeps the larger margin, and an efficiency-heavy w
    (below the default: no margin) still passes."""
    person = (2.2, 0.8, 0.0, 0.0)
    free = np.full(N_BEAMS, 10.0)
    plain = ShieldConfig(style_people_margin=0.0, style_people_base=0.0)
    styled_cfg = ShieldConfig(style_people_margin=0.8, style_people_base=0.0)
    assert closest_approach(plain, FULL_AHEAD[0], person) >= plain.people_clearance
    for w, margin, kept in (((0.8, 0.1, 0.1), 0.8 * 5 / 9, False), ((0.1, 0.8, 0.1), 0.0, True)):
        shield = Shield(styled_cfg, 10.0)
        out = shield.filter(styled(free, w, np.array([person])), FULL_AHEAD)
        assert (shield.changed == 0) == kept, w
        assert closest_approach(styled_cfg, out[0], person) >= (
            styled_cfg.people_clearance + margin - 1e-6), w


def test_the_steering_margin_grows_with_the_safety_weight_up_to_the_default():
    np.testing.assert_allclose(style_base(np.array([[0.0, 1.0, 0.0], [0.275, 0.5, 0.225],
                                                    DEFAULT_PREFERENCE, [1.0, 0.0, 0.0]])),
                               [0.0, 0.5, 1.0, 1.0])


def test_up_to_the_default_w_the_margin_from_people_steers_but_never_brakes():
    """Default w, the policy driving straight at full speed, a person standing ahead and to
    the left. 2.5 m ahead, 0.75 m left: the straight path passes 0.45 m from the body, inside
    the steering margin (0.37 + 0.6 m), and a turn at nearly full speed keeps it, so the
    robot turns away and keeps it. 1.2 m ahead, 0.7 m left: only slowing down would keep
    it, so the command passes as it is, where the braking margin of a safety-heavy w (as
    large) slows the robot. A command that is unsafe by itself (the person 2.5 m straight
    ahead) is filtered as without the margin. Beside a shelf (a return 0.6 m to the right)
    the margin is left out: the straight command passes."""
    free = np.full(N_BEAMS, 10.0)
    cfg = ShieldConfig()
    margin = cfg.people_clearance + cfg.style_people_base
    far = (2.5, 0.75, 0.0, 0.0)
    shield = Shield(cfg, 10.0)
    out = shield.filter(styled(free, DEFAULT_PREFERENCE, np.array([far])), FULL_AHEAD)
    v, phi = action_to_command(out[0])
    assert shield.changed == 1 and phi < 0.0 and v >= 1.0 - STEER_SLACK - 1e-6
    assert closest_approach(cfg, out[0], far) >= margin - 1e-6
    assert closest_approach(cfg, FULL_AHEAD[0], far) < margin  # it had to turn
    off = Shield(ShieldConfig(style_people_base=0.0), 10.0)
    np.testing.assert_array_equal(
        off.filter(styled(free, DEFAULT_PREFERENCE, np.array([far])), FULL_AHEAD), FULL_AHEAD)
    near = (1.2, 0.7, 0.0, 0.0)
    shield = Shield(cfg, 10.0)
    out = shield.filter(styled(free, DEFAULT_PREFERENCE, np.array([near])), FULL_AHEAD)
    np.testing.assert_array_equal(out, FULL_AHEAD)
    assert shield.changed == 0
    braking = ShieldConfig(style_people_base=0.0,
                           style_people_margin=cfg.style_people_base / (5 / 9))
    slowed = Shield(braking, 10.0).filter(styled(free, (0.8, 0.1, 0.1), np.array([near])),
                                          FULL_AHEAD)
    assert action_to_command(slowed[0])[0] < 0.5
    # a command that is itself unsafe is filtered as without the margin (it may brake)
    ahead = (2.5, 0.0, 0.0, 0.0)
    np.testing.assert_array_equal(
        Shield(cfg, 10.0).filter(styled(free, DEFAULT_PREFERENCE, np.array([ahead])),
                                 FULL_AHEAD),
        off.filter(styled(free, DEFAULT_PREFERENCE, np.array([ahead])), FULL_AHEAD))
    # above the default the margin rises on from 0.6 m to 1.4 m at the corner: at w_s 0.8
    # (5/9 of the way) 0.6 + 0.8 x 5/9 m, the same as a braking margin of that size alone
    heavy = styled(free, (0.8, 0.1, 0.1), np.array([far]))
    same = ShieldConfig(style_people_base=0.0, style_people_margin=(0.6 + 0.8 * 5 / 9) * 9 / 5)
    np.testing.assert_allclose(Shield(cfg, 10.0).filter(heavy, FULL_AHEAD),
                               Shield(same, 10.0).filter(heavy, FULL_AHEAD), atol=1e-6)
    corner = styled(free, (1.0, 0.0, 0.0), np.array([far]))
    np.testing.assert_array_equal(Shield(cfg, 10.0).filter(corner, FULL_AHEAD),
                                  Shield(ShieldConfig(style_people_base=0.0),
                                         10.0).filter(corner, FULL_AHEAD))
    shelf = free.copy()
    shelf[np.argmin(np.abs(BEAM_ANGLES + math.pi / 2))] = 0.6
    np.testing.assert_array_equal(
        Shield(cfg, 10.0).filter(styled(shelf, DEFAULT_PREFERENCE, np.array([far])),
                                 FULL_AHEAD), FULL_AHEAD)


def test_the_style_margin_never_buys_distance_from_a_person_with_a_wall_hit():
    """A wall 0.55 m ahead and a person 0.9 m behind walking after the robot at 0.5 m/s,
    already inside a 1 m style margin: only outrunning the person (0.5 m/s or more) keeps
    that margin, and that breaches the wall clearance within the static horizon. Breaching
    the style margin ranks after any hard breach, so the command chosen keeps the wall
    clearance (ranked by first breach alone, 0.5 m/s would win)."""
    ranges = wall_ahead(0.55)
    cfg = ShieldConfig(style_people_margin=1.0)
    person = (-0.9, 0.0, 0.5, 0.0)
    out = Shield(cfg, 10.0).filter(styled(ranges, (1.0, 0.0, 0.0), np.array([person])),
                                   FULL_AHEAD)
    for x, _, _ in rollout(out[0], cfg.horizon):
        assert 0.55 - x >= cfg.clearance - 1e-6


def test_a_breach_of_the_braking_margin_is_ranked_by_how_deep_it_goes():
    """A person 2.5 m ahead, 0.6 m left of the robot's lane, walking at it at 1 m/s; a
    safety-only w with a 1 m style margin that no command keeps. Ranked by how late the breach
    comes, the standing robot won (the person walks past 0.48 m from it); ranked by how deep,
    the robot drives out of the way and keeps the most distance any command of the grid keeps
    (up to the 2.5 cm that closeness to the policy's command may tip)."""
    cfg = ShieldConfig(style_people_margin=1.0, style_people_base=0.0)
    person = (2.5, 0.6, -1.0, 0.0)
    out = Shield(cfg, 10.0).filter(styled(np.full(N_BEAMS, 10.0), (1.0, 0.0, 0.0),
                                          np.array([person])), FULL_AHEAD)
    grid = [np.array([a, b]) for a in np.linspace(-1, 1, cfg.speeds)
            for b in np.linspace(-1, 1, cfg.turns)]
    kept = [closest_approach(cfg, g, person) for g in grid]
    assert max(kept) < cfg.people_clearance + 1.0  # every command breaches the margin
    got = closest_approach(cfg, out[0], person)
    assert got >= max(kept) - 0.025
    assert got > closest_approach(cfg, np.array([-1.0, 0.0]), person) + 0.3  # not standing


def test_escaping_a_person_above_the_default_w_keeps_the_room_to_turn_from_a_wall():
    """A wall 0.7 m ahead, a person behind and to the left walking after the robot, a
    safety-only w, box shape: driving on towards the wall keeps the person furthest, but the
    robot would then stand where it can no longer turn on the spot (the box lets its centre
    come to 0.3 m of the wall; turning on the spot needs ``clearance``, 0.37 m) and, unable
    to reverse, stay there. With the turn room ranked in, the command chosen turns away and
    keeps more of it."""
    cfg = ShieldConfig(style_people_margin=1.0, style_people_base=0.0, shape="box")
    obs = styled(wall_ahead(0.7), (1.0, 0.0, 0.0), np.array([(-1.0, 0.6, 0.6, -0.2)]))

    def least_to_wall(action: np.ndarray) -> float:
        return min(0.7 - x for x, _, _ in rollout(action, cfg.horizon))

    with_room = Shield(cfg, 10.0).filter(obs, FULL_AHEAD)
    without = Shield(dataclasses.replace(cfg, turn_room=0.0), 10.0).filter(obs, FULL_AHEAD)
    assert least_to_wall(with_room[0]) > least_to_wall(without[0]) + 0.03
    assert action_to_command(with_room[0])[1] != 0.0  # it turns


def test_a_smoothness_heavy_w_blends_the_command_with_the_last_one():
    """Last command: stopped, straight. The policy asks for full speed and a hard left turn;
    with a style smoothing of 0.5, w's smoothness 0.8 (7/9 of the way from the default's 0.1
    to 1) keeps 0.5 x 7/9 of the last command and 0.0 none; with no style setting the command
    passes whatever w is."""
    free = np.full(N_BEAMS, 10.0)
    ask = np.array([[1.0, 1.0]], np.float32)
    cfg = ShieldConfig(style_smoothing=0.5, style_deadband=0.0, style_pursuit=0.0)
    smooth = Shield(cfg, 10.0).filter(styled(free, (0.1, 0.1, 0.8)), ask)
    b = 0.5 * 7 / 9
    np.testing.assert_allclose(smooth, [[(1 - b) * 1.0 + b * -1.0, (1 - b) * 1.0]], atol=1e-6)
    np.testing.assert_array_equal(Shield(cfg, 10.0).filter(styled(free, (0.5, 0.5, 0.0)), ask),
                                  ask)
    off = ShieldConfig(style_people_margin=0.0, style_smoothing=0.0, style_deadband=0.0,
                       style_pursuit=0.0)
    np.testing.assert_array_equal(Shield(off, 10.0).filter(styled(free, (0.1, 0.1, 0.8)), ask),
                                  ask)


def test_a_smoothness_heavy_w_drives_straight_through_small_turn_commands():
    """A deadband of 0.3 at w's smoothness 0.8 (7/9 of the way from the default's 0.1 to 1):
    d = 0.3 x 7/9. A small correction (below d) becomes straight driving, one between d and
    2 d ramps (0.3 -> 2 (0.3 - d)), a hard turn (above 2 d) passes whole; at the default w
    all three pass."""
    free = np.full(N_BEAMS, 10.0)
    cfg = ShieldConfig(style_smoothing=0.0, style_deadband=0.3, style_pursuit=0.0)
    d = 0.3 * 7 / 9
    ask = np.array([[0.5, 0.2], [0.5, -0.3], [0.5, -0.9]], np.float32)
    obs = np.repeat(styled(free, (0.1, 0.1, 0.8)), 3, axis=0)
    np.testing.assert_allclose(Shield(cfg, 10.0).filter(obs, ask),
                               [[0.5, 0.0], [0.5, -2 * (0.3 - d)], [0.5, -0.9]], atol=1e-6)
    default = np.repeat(styled(free, (0.55, 0.35, 0.1)), 3, axis=0)
    np.testing.assert_array_equal(Shield(cfg, 10.0).filter(default, ask), ask)


def post_ranges(px: float, py: float, radius: float = 0.1, max_range: float = 10.0):
    """Ranges of a LiDAR that sees one round post of ``radius`` centred at (px, py)."""
    c, s = np.cos(BEAM_ANGLES), np.sin(BEAM_ANGLES)
    b = px * c + py * s
    disc = b * b - (px * px + py * py - radius * radius)
    hit = (disc >= 0.0) & (b > 0.0)
    return np.where(hit, np.minimum(b - np.sqrt(np.maximum(disc, 0.0)), max_range), max_range)


def test_a_smoothed_command_the_filter_must_change_gives_way_to_the_policys_own():
    """A post 0.8 m ahead and 0.35 m to the right: the policy's full-speed left turn (0.32)
    clears it; the deadband (0.3 at a smoothness-only w) leaves a turn of 2 (0.32 - 0.3) =
    0.04, which would graze it. The filter then filters the policy's own command, which is
    safe and passes (the closest replacement of the smoothed one was to slow down and keep on
    at the post)."""
    obs = styled(post_ranges(0.8, -0.35), (0.0, 0.0, 1.0))
    ask = np.array([[1.0, 0.32]], np.float32)
    shield = Shield(ShieldConfig(style_smoothing=0.0, style_deadband=0.3, style_pursuit=0.0),
                    10.0)
    smoothed = shield._smoothed(obs.astype(np.float64), ask.astype(np.float64), np.ones(1))
    np.testing.assert_allclose(smoothed, [[1.0, 0.04]], atol=1e-6)
    replaced, changed = shield._check(obs.astype(np.float64), smoothed, np.zeros(1),
                                          np.zeros(1, dtype=bool))
    assert changed[0] and replaced[0, 0] < 1.0  # slowed down, still heading at the post
    _, raw_changed = shield._check(obs.astype(np.float64), ask.astype(np.float64), np.zeros(1),
                                   np.zeros(1, dtype=bool))
    assert not raw_changed[0]
    np.testing.assert_array_equal(shield.filter(obs, ask), ask)
    assert shield.changed == 0 and shield.steps == 1  # the policy's own command was sent
    # with nothing in the way the smoothed command is what is sent
    free = styled(np.full(N_BEAMS, 10.0), (0.0, 0.0, 1.0))
    np.testing.assert_allclose(shield.filter(free, ask), [[1.0, 0.04]], atol=1e-6)


def test_a_smoothness_heavy_w_in_the_open_steers_at_the_goal():
    """The pursuit alone (no deadband, no blend), share b = 7/9 (w's smoothness 0.8): in the
    open the turn command -0.5 is blended towards the goal's bearing over 1 s (pi/4 for a
    goal ahead-left, clipped to 1 for one behind); a post within 0.7 m switches it off; the
    LiDAR returns of a tracked person do not; at the default w (share 0) nothing changes."""
    cfg = ShieldConfig(style_smoothing=0.0, style_deadband=0.0, style_pursuit=1.0)
    shield = Shield(cfg, 10.0)
    free = np.full(N_BEAMS, 10.0)
    person = np.array([[0.6, 0.0, 0.0, 0.0]])
    w = (0.1, 0.1, 0.8)
    obs = np.concatenate([styled(free, w, goal=(5.0, 5.0)),
                          styled(free, w, goal=(-5.0, 0.1)),
                          styled(post_ranges(0.0, 0.6), w, goal=(5.0, 5.0)),
                          styled(post_ranges(0.6, 0.0, radius=0.25), w, people=person,
                                 goal=(5.0, 5.0)),
                          styled(free, DEFAULT_PREFERENCE, goal=(5.0, 5.0))]).astype(np.float64)
    ask = np.tile([[0.5, -0.5]], (5, 1))
    b = 7 / 9
    out = shield._smoothed(obs, ask, style_excess(obs[:, PREF_START:PREF_START + 3])[:, 2])
    blended = (1 - b) * -0.5 + b * math.pi / 4
    np.testing.assert_allclose(out[:, 1], [blended, (1 - b) * -0.5 + b * 1.0, -0.5, blended,
                                           -0.5], atol=1e-5)
    np.testing.assert_array_equal(out[:, 0], 0.5)
    # the time to face the goal: twice as long halves the controller's turn
    slow = Shield(dataclasses.replace(cfg, style_pursuit_time=2.0), 10.0)
    np.testing.assert_allclose(slow._smoothed(obs[:1], ask[:1], np.array([b]))[0, 1],
                               (1 - b) * -0.5 + b * math.pi / 8, atol=1e-5)
    # in the open the proposal is what the filter sends
    np.testing.assert_allclose(shield.filter(obs[:1].astype(np.float32),
                                             ask[:1].astype(np.float32))[0, 1], blended,
                               atol=1e-5)


def test_near_the_smoothness_corner_the_pursuit_follows_an_arc():
    """At the corner (arc share 1) the controller's turn rate is v 2 sin(bearing) / L, so its
    heading change per metre is the same at full and at half speed; a goal beyond 3 m counts
    as 3 m away, one behind gets a full turn; below ``style_arc_speed`` the arc gives way to
    the controller (at rest all of it); at w's smoothness 0.8 (excess 7/9, below
    ``style_arc_from`` 0.8) and with ``style_arc_from`` 1 the controller is as before."""
    cfg = ShieldConfig(style_smoothing=0.0, style_deadband=0.0, style_pursuit=1.0)
    shield = Shield(cfg, 10.0)
    free = np.full(N_BEAMS, 10.0)
    b = 0.3

    def turn(w, goal, speed, config=cfg):
        obs = styled(free, w, goal=goal).astype(np.float64)
        ask = np.array([[2.0 * speed - 1.0, -0.5]])
        excess = style_excess(obs[:, PREF_START:PREF_START + 3])[:, 2]
        return Shield(config, 10.0)._smoothed(obs, ask, excess)[0, 1]

    near, far = (2 * math.cos(b), 2 * math.sin(b)), (10 * math.cos(b), 10 * math.sin(b))
    corner = (0.0, 0.0, 1.0)
    assert turn(corner, near, 1.0) == pytest.approx(2 * math.sin(b) / 2, abs=1e-5)
    assert turn(corner, near, 0.5) == pytest.approx(0.5 * turn(corner, near, 1.0), abs=1e-5)
    assert turn(corner, far, 1.0) == pytest.approx(2 * math.sin(b) / 3, abs=1e-5)
    assert turn(corner, (-3.0, 0.5), 0.5) == pytest.approx(1.0)
    assert turn(corner, near, 0.0) == pytest.approx(b, abs=1e-5)  # at rest: the controller
    arc_at = 0.1 * 2 * math.sin(b) / 2
    assert turn(corner, near, 0.1) == pytest.approx(0.5 * b + 0.5 * arc_at, abs=1e-5)
    off = dataclasses.replace(cfg, style_arc_from=1.0)
    for speed in (1.0, 0.5):
        assert turn(corner, near, speed, off) == pytest.approx(b, abs=1e-5)
    share = 7 / 9
    assert turn((0.1, 0.1, 0.8), near, 0.5) == pytest.approx(
        (1 - share) * -0.5 + share * b, abs=1e-5)
    assert shield.config.style_arc_from == 0.8


def test_near_the_smoothness_corner_the_deadband_acts_before_the_arc():
    """A gentle arc (turn 0.1 at full speed, a goal 2 m away 0.1 rad to the left) is smaller
    than the corner's deadband (0.3): taken after the pursuit, as below ``style_arc_from``,
    the deadband would drop it; near the corner it acts on the policy's own turn first."""
    cfg = ShieldConfig(style_smoothing=0.0, style_deadband=0.3, style_pursuit=1.0)
    obs = styled(np.full(N_BEAMS, 10.0), (0.0, 0.0, 1.0),
                 goal=(2 * math.cos(0.1), 2 * math.sin(0.1))).astype(np.float64)
    ask = np.array([[1.0, 0.0]])
    arc = Shield(cfg, 10.0)._smoothed(obs, ask, np.ones(1))[0, 1]
    assert arc == pytest.approx(2 * math.sin(0.1) / 2, abs=1e-5)
    off = Shield(dataclasses.replace(cfg, style_arc_from=1.0), 10.0)
    assert off._smoothed(obs, ask, np.ones(1))[0, 1] == 0.0


def test_near_the_efficiency_corner_the_proposal_speeds_up_where_it_is_safe():
    """style_speed 0.5 from an efficiency excess of 0.8: at [0, 1, 0] the speed command goes
    half way to full speed and the turn stays; at [0.05, 0.9, 0.05] (excess 0.846) a share
    0.5 x 0.23; at the style target [0.1, 0.8, 0.1] (excess 0.69), at the default w and with
    style_speed 0 nothing changes. With a wall 0.5 m ahead the faster proposal would breach
    the clearance, so the policy's own slow command is what is sent."""
    cfg = ShieldConfig(style_smoothing=0.0, style_deadband=0.0, style_pursuit=0.0)
    free = np.full(N_BEAMS, 10.0)
    ask = np.array([[-0.8, 0.2]], np.float32)  # 0.1 m/s

    def sent(w, ranges=free, config=cfg):
        return Shield(config, 10.0).filter(styled(ranges, w), ask)[0]

    np.testing.assert_allclose(sent((0.0, 1.0, 0.0)), [0.5 * -0.8 + 0.5, 0.2], atol=1e-6)
    share = 0.5 * ((0.9 - 0.35) / 0.65 - 0.8) / 0.2
    np.testing.assert_allclose(sent((0.05, 0.9, 0.05)), [(1 - share) * -0.8 + share, 0.2],
                               atol=1e-5)
    for w in ((0.1, 0.8, 0.1), DEFAULT_PREFERENCE):
        np.testing.assert_array_equal(sent(w), ask[0])
    np.testing.assert_array_equal(
        sent((0.0, 1.0, 0.0), config=dataclasses.replace(cfg, style_speed=0.0)), ask[0])
    shield = Shield(cfg, 10.0)
    walled = styled(wall_ahead(0.5), (0.0, 1.0, 0.0))
    proposal = shield._hastened(ask.astype(np.float64), np.ones(1))
    _, breach = shield._check(walled.astype(np.float64), proposal, np.zeros(1),
                              np.zeros(1, dtype=bool))
    assert breach[0]  # the faster proposal would have to be changed
    np.testing.assert_array_equal(shield.filter(walled, ask), ask)
    assert shield.changed == 0


def test_near_the_safety_and_smoothness_corners_the_proposal_keeps_a_slow_floor():
    """style_floor 0.2 m/s from a safety or smoothness excess of 0.8: at [1, 0, 0] and
    [0, 0, 1] a crawl of 0.05 m/s is proposed at 0.2 m/s and the turn stays; at
    [0.05, 0.05, 0.9] (smoothness excess 0.889) the floor is 0.2 x 0.44; a faster command,
    [0.9, 0.05, 0.05] (safety excess 0.78), the efficiency corner (its own speed style off
    here), the default w and style_floor 0 change nothing. With a wall 5 cm beyond the
    clearance ahead the floor would breach it within the horizon, so the policy's own stop is
    what is sent."""
    cfg = ShieldConfig(style_smoothing=0.0, style_deadband=0.0, style_pursuit=0.0,
                       style_speed=0.0, style_people_base=0.0, style_people_margin=0.0)
    free = np.full(N_BEAMS, 10.0)
    crawl = np.array([[-0.9, 0.3]], np.float32)  # 0.05 m/s

    def sent(w, ask=crawl, ranges=free, config=cfg):
        return Shield(config, 10.0).filter(styled(ranges, w), ask)[0]

    for corner in ((1.0, 0.0, 0.0), (0.0, 0.0, 1.0)):
        np.testing.assert_allclose(sent(corner), [2.0 * 0.2 - 1.0, 0.3], atol=1e-6)
    share = ((0.9 - 0.1) / 0.9 - 0.8) / 0.2
    np.testing.assert_allclose(sent((0.05, 0.05, 0.9)), [2.0 * 0.2 * share - 1.0, 0.3],
                               atol=1e-5)
    fast = np.array([[0.0, 0.3]], np.float32)  # 0.5 m/s
    np.testing.assert_array_equal(sent((1.0, 0.0, 0.0), ask=fast), fast[0])
    for w in ((0.9, 0.05, 0.05), (0.0, 1.0, 0.0), DEFAULT_PREFERENCE):
        np.testing.assert_array_equal(sent(w), crawl[0])
    np.testing.assert_array_equal(
        sent((1.0, 0.0, 0.0), config=dataclasses.replace(cfg, style_floor=0.0)), crawl[0])
    stop = np.array([[-1.0, 0.0]], np.float32)
    shield = Shield(cfg, 10.0)
    walled = styled(wall_ahead(cfg.clearance + 0.05), (1.0, 0.0, 0.0))
    proposal = shield._floored(stop.astype(np.float64), np.array([[1.0, 0.0, 0.0]]))
    assert proposal[0, 0] == pytest.approx(2.0 * 0.2 - 1.0)
    _, breach = shield._check(walled.astype(np.float64), proposal, np.zeros(1),
                              np.zeros(1, dtype=bool))
    assert breach[0]  # 0.2 m/s for the 5 steps of the horizon closes in by 0.1 m
    np.testing.assert_array_equal(shield.filter(walled, stop), stop)
    assert shield.changed == 0


@pytest.mark.parametrize("field,value", [("clearance", -0.1), ("clearance", math.nan),
                                         ("horizon", 0), ("speeds", 1), ("turns", 2.5),
                                         ("people_horizon", True),
                                         ("style_people_margin", -0.5),
                                         ("style_smoothing", 1.0),
                                         ("style_smoothing", math.inf),
                                         ("style_deadband", 1.0),
                                         ("style_deadband", -0.1),
                                         ("style_pursuit", 1.5),
                                         ("style_pursuit", -0.1),
                                         ("style_pursuit_time", 0.0),
                                         ("style_pursuit_open", math.nan),
                                         ("style_arc_from", 1.5),
                                         ("style_arc_from", -0.1),
                                         ("style_arc_speed", 0.0),
                                         ("style_speed", 1.5),
                                         ("style_speed", -0.5),
                                         ("style_speed_from", 1.0),
                                         ("style_floor", 1.5), ("style_floor", -0.1),
                                         ("style_floor_from", 1.0),
                                         ("style_depth_cost", -1.0), ("turn_room", math.nan),
                                         ("turn_room_weight", -2.0),
                                         ("escape_margin", -0.01)])
def test_bad_settings_name_the_field(field, value):
    with pytest.raises(ValueError, match=f"shield.{field}"):
        ShieldConfig(**{field: value})


def test_the_clearance_lets_the_robot_turn_on_the_spot():
    assert ShieldConfig().clearance > CIRCUMRADIUS > max(FOOTPRINT_HALF)


def test_a_run_trained_through_the_filter_records_it_and_its_policy_loads_with_it(tmp_path):
    from sesn.training.trainer import Trainer

    trainer = Trainer(tiny_config(total_env_steps=200, shield=True), "sesn", 0, tmp_path,
                      progress=False)
    trainer.train()
    assert trainer.shield is not None and trainer.shield.steps >= 200
    for name in ("final.pt", "policy.pt"):
        assert load_policy(tmp_path / name).shield is not None, name
        assert load_policy(tmp_path / name, shield=False).shield is None
    # a file without the entry (every policy before the filter) loads without it, unless asked
    bare = load_checkpoint(tmp_path / "policy.pt")
    bare.pop("shield")
    save_checkpoint(tmp_path / "bare.pt", bare)
    assert load_policy(tmp_path / "bare.pt").shield is None
    assert load_policy(tmp_path / "bare.pt", shield=True).shield.config == ShieldConfig()
    # a file recorded before the style settings takes their defaults; one that names them
    # keeps its own
    old = load_checkpoint(tmp_path / "policy.pt")
    for name in ("style_people_margin", "style_smoothing", "style_deadband"):
        old["shield"].pop(name)
    save_checkpoint(tmp_path / "old.pt", old)
    assert load_policy(tmp_path / "old.pt").shield.config == ShieldConfig()
    old["shield"].update(style_people_margin=0.0, style_smoothing=0.0, style_deadband=0.0)
    save_checkpoint(tmp_path / "off.pt", old)
    off = load_policy(tmp_path / "off.pt").shield.config
    assert (off.style_people_margin, off.style_smoothing, off.style_deadband) == (0.0, 0.0, 0.0)
    # the filter runs inside act: a full-speed actor stops short of a near wall
    policy = load_policy(tmp_path / "policy.pt")
    with torch.no_grad():
        for p in policy.actor.parameters():
            p.zero_()
    obs = observation(wall_ahead(0.5))
    assert action_to_command(policy.actor(torch.from_numpy(obs)).detach().numpy()[0])[0] == 0.5
    assert action_to_command(policy.act(obs[0]))[0] <= 0.3


def test_a_malformed_shield_entry_is_a_clear_error(tmp_path):
    from sesn.training.trainer import Trainer

    Trainer(tiny_config(total_env_steps=100, shield=True), "sesn", 0, tmp_path,
            progress=False).train()
    data = load_checkpoint(tmp_path / "policy.pt")
    for entry, message in (({"clearance": "wide"}, "shield.clearance"),
                           ({"radius": 1.0}, "unknown shield setting"), ([0.37], "mapping")):
        data["shield"] = entry
        save_checkpoint(tmp_path / "bad.pt", data)
        with pytest.raises(CheckpointError, match=message):
            load_policy(tmp_path / "bad.pt")


def corridor(half_width: float, x0: float, x1: float, max_range: float = 10.0) -> np.ndarray:
    """Ranges of a LiDAR in front of a corridor: walls y = +-half_width for x in [x0, x1]."""
    sin, cos = np.sin(BEAM_ANGLES), np.cos(BEAM_ANGLES)
    t = half_width / np.maximum(np.abs(sin), 1e-9)
    x = t * cos
    return np.where((x >= x0) & (x <= x1), np.minimum(t, max_range), max_range)


def test_the_box_shape_lets_the_footprint_into_a_passage_the_circle_refuses():
    """A 0.7 m passage starts 0.3 m ahead: 0.35 m from the centre line is under the circle's
    clearance (0.37 m), but the 0.4 m wide footprint keeps 0.15 m per side."""
    obs = observation(corridor(0.35, 0.3, 1.0))
    circle, box = Shield(ShieldConfig(), 10.0), Shield(ShieldConfig(shape="box"), 10.0)
    slow = np.array([[-0.4, 0.0]], np.float32)  # 0.3 m/s straight ahead
    assert action_to_command(circle.filter(obs, slow)[0])[0] < 0.3
    np.testing.assert_array_equal(box.filter(obs, slow), slow)
    with pytest.raises(ValueError, match="shield.shape"):
        ShieldConfig(shape="triangle")


def test_the_box_shape_keeps_people_from_the_footprint_so_a_person_may_pass_beside():
    """A robot standing in an aisle, a person walking past it 0.58 m to its left at 1 m/s:
    the body (0.3 m) keeps 0.08 m from the 0.4 m wide footprint, more than
    ``box_people_margin``, so the box keeps the command; the circle (0.37 m from the centre)
    moves the robot. A person walking at it in its lane still moves it with the box."""
    stand = np.array([[-1.0, 0.0]], np.float32)
    beside = observation(np.full(N_BEAMS, 10.0), np.array([[2.0, 0.58, -1.0, 0.0]]))
    box_cfg = ShieldConfig(shape="box")
    assert FOOTPRINT_HALF[1] + box_cfg.person_radius + box_cfg.box_people_margin < 0.58
    box, circle = Shield(box_cfg, 10.0), Shield(ShieldConfig(), 10.0)
    np.testing.assert_array_equal(box.filter(beside, stand), stand)
    circle.filter(beside, stand)
    assert box.changed == 0 and circle.changed == 1
    in_lane = observation(np.full(N_BEAMS, 10.0), np.array([[2.0, 0.3, -1.0, 0.0]]))
    box.filter(in_lane, stand)
    assert box.changed == 1


def test_a_box_robot_at_rest_before_a_wall_turns_on_the_spot_at_the_escape_margin():
    """Centre 0.345 m from a wall ahead, a turn on the spot commanded step after step: a full
    quarter turn swings a corner of the 0.5 x 0.4 m footprint (circumradius 0.32 m) within
    0.025 m of the wall, inside ``box_margin`` (0.05 m). The box filter used to stop the turn
    there, and the robot, unable to reverse, could neither drive nor turn. A turn on the spot
    now keeps ``escape_margin`` instead, and a drive at the wall is still refused."""
    d = 0.345
    turn = np.array([[-1.0, 1.0]], np.float32)

    def heading_after(cfg: ShieldConfig, steps: int) -> float:
        shield, th = Shield(cfg, 10.0), 0.0
        for _ in range(steps):
            cos = np.cos(BEAM_ANGLES + th)  # the wall x = d seen from the turned robot
            ranges = np.minimum(np.where(cos > 1e-6, d / np.maximum(cos, 1e-6), 10.0), 10.0)
            v, phi = action_to_command(shield.filter(observation(ranges), turn)[0])
            assert v == 0.0
            th += phi * DT
            gap = d - max(sx * FOOTPRINT_HALF[0] * math.cos(th) - sy * FOOTPRINT_HALF[1]
                          * math.sin(th) for sx in (-1, 1) for sy in (-1, 1))
            assert gap >= cfg.escape_margin - 1e-6
        return th

    cfg = ShieldConfig(shape="box")
    assert heading_after(cfg, 20) > math.pi / 2
    assert heading_after(dataclasses.replace(cfg, escape_margin=0.0), 20) < 0.6
    ahead = Shield(cfg, 10.0).filter(observation(wall_ahead(d)), np.array([[-0.8, 0.0]],
                                                                           np.float32))
    assert action_to_command(ahead[0])[0] == 0.0


def test_a_box_robot_driven_at_a_wall_in_a_real_env_stops_where_it_can_still_turn_away():
    """Full speed at the east wall of the empty room, then a turn on the spot commanded for
    4 s: the box filter stops the robot where it can still turn (its centre at least the
    circumradius + ``escape_margin`` from the wall), and it turns round; with the escape off
    it stopped closer, turned a little and then could neither drive nor turn."""
    def drive(cfg: ShieldConfig) -> tuple[float, float]:
        venv = VectorFactoryNav(1, "empty", seed=0, world_options=WorldOptions(lidar_range=10.0))
        venv.set_task(0, start=(7.0, 8.0, 0.0), goal=(2.0, 2.0))
        shield = Shield(cfg, 10.0)
        obs, _ = venv.reset(seed=0)
        for k in range(100):
            a = FULL_AHEAD if k < 60 else np.array([[-1.0, 1.0]], np.float32)
            obs, _, _, _, info = venv.step(shield.filter(obs, a))
            assert info["episodes"][0] is None
            if k == 59:
                gap = 10.0 - float(venv.world.pose[0, 0])
        return gap, float(venv.world.pose[0, 2])

    cfg = ShieldConfig(shape="box")
    gap, heading = drive(cfg)
    assert gap >= CIRCUMRADIUS + cfg.escape_margin
    assert abs(heading) > 1.0  # 4 rad turned, wrapped to (-pi, pi]
    old_gap, old_heading = drive(dataclasses.replace(cfg, escape_margin=0.0))
    assert old_gap < gap and abs(old_heading) < 0.6
