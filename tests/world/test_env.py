"""The Gymnasium environments: contract, episode ends, determinism, vector auto-reset."""

from __future__ import annotations

import math
from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest
import yaml
from gymnasium.utils.env_checker import check_env

import sesn  # noqa: F401  (registers the env)
from sesn.env import (
    GOAL,
    OBS_DIM,
    PREF,
    SCAN,
    SCAN_DIFF,
    VEL,
    FactoryNavEnv,
    VectorFactoryNav,
    action_to_command,
    command_to_action,
)
from sesn.reward import RewardParams, scalarise
from sesn.world.lidar import LIDAR_RANGE
from sesn.world.scenario import load_scenario, scenario_path


def _toward_goal(obs: np.ndarray, speed: float = 1.0) -> np.ndarray:
    """A proportional heading controller on the observation (for the empty room)."""
    angle = obs[GOAL.start + 1] * math.pi
    return command_to_action(speed, float(np.clip(2.0 * angle, -1.0, 1.0)))


def test_check_env_passes_unwrapped() -> None:
    check_env(FactoryNavEnv("difficult"))


def test_gymnasium_make_and_spaces() -> None:
    env = gym.make("sesn/FactoryNav-v0", scenario="difficult")
    obs, info = env.reset(seed=0)
    assert obs.shape == (OBS_DIM,) and obs.dtype == np.float32
    assert env.observation_space.contains(obs)
    assert info["outcome"] == "running"
    np.testing.assert_allclose(obs[SCAN_DIFF], 0.0)
    np.testing.assert_allclose(obs[VEL], 0.0)
    np.testing.assert_allclose(obs[PREF].sum(), 1.0, atol=1e-6)
    obs, r, term, trunc, info = env.step(env.action_space.sample())
    assert set(info) >= {"vector_reward", "outcome"}
    assert info["vector_reward"].shape == (3,)
    env.close()


def test_action_mapping_round_trip() -> None:
    v, phi = action_to_command(np.array([[-1.0, -1.0], [1.0, 1.0], [0.0, 0.5]]))
    np.testing.assert_allclose(v, [0.0, 1.0, 0.5])
    np.testing.assert_allclose(phi, [-1.0, 1.0, 0.5])
    np.testing.assert_allclose(command_to_action(v, phi), [[-1, -1], [1, 1], [0, 0.5]])


def test_two_seeded_rollouts_are_identical() -> None:
    actions = np.random.default_rng(0).uniform(-1, 1, size=(200, 2)).astype(np.float32)

    def rollout() -> list[np.ndarray]:
        env = FactoryNavEnv("difficult")
        out = [env.reset(seed=11, options={"start": (12.0, 10.0, 1.0)})[0]]
        for a in actions:
            obs, r, term, trunc, info = env.step(a)
            out.append(np.concatenate([obs, [r], info["vector_reward"],
                                       env.world.people_pos.ravel()]))
            if term or trunc:
                break
        return out

    a, b = rollout(), rollout()
    assert len(a) == len(b) > 10
    for x, y in zip(a, b, strict=True):
        np.testing.assert_array_equal(x, y)


def test_arrival_terminates_with_success_and_metrics() -> None:
    env = FactoryNavEnv("empty", preference=(0.5, 0.4, 0.1))
    obs, _ = env.reset(seed=0)
    total = 0.0
    for _ in range(300):
        obs, r, term, trunc, info = env.step(_toward_goal(obs))
        total += r
        if term or trunc:
            break
    assert term and not trunc and info["outcome"] == "success"
    ep = info["episode"]
    assert ep.outcome == "success"
    start = np.array(env.scenario.start[:2])
    goal = np.array(env.scenario.goal)
    assert ep.path_length >= np.linalg.norm(goal - start) - 0.5 - 1e-6
    assert ep.path_length < np.linalg.norm(goal - start) + 1.0
    assert ep.time == pytest.approx(ep.steps * 0.1)
    assert ep.trajectory.shape == (ep.steps + 1, 2)
    assert scalarise(ep.preference, ep.vector_return) == pytest.approx(total, rel=1e-5)
    with pytest.raises(RuntimeError):
        env.step(np.zeros(2, np.float32))


def test_collision_with_a_wall_terminates() -> None:
    env = FactoryNavEnv("empty")
    env.reset(seed=0, options={"start": (8.0, 5.0, 0.0)})  # 2 m from the east wall
    for _ in range(40):
        obs, r, term, trunc, info = env.step(np.array([1.0, 0.0], np.float32))
        if term:
            break
    assert term and info["outcome"] == "collision"
    # the footprint's front (0.25 m) touched the wall at x = 10
    assert env.world.pose[0, 0] + 0.25 >= 10.0 - 1e-9
    assert info["vector_reward"][0] <= -10.0  # l_min <= d_c
    assert obs[SCAN].min() * LIDAR_RANGE <= 0.25 + 1e-6


def test_step_limit_truncates(tmp_path: Path) -> None:
    data = yaml.safe_load(scenario_path("empty").read_text())
    data["robot"]["step_limit"] = 7
    path = tmp_path / "short.yaml"
    path.write_text(yaml.safe_dump(data))
    env = FactoryNavEnv(path)
    env.reset(seed=0)
    for k in range(7):
        _, _, term, trunc, info = env.step(np.array([-1.0, 0.0], np.float32))
        assert not term
        assert trunc == (k == 6)
    assert info["outcome"] == "timeout" and info["episode"].steps == 7


def test_speed_zone_penalty_and_reset_options() -> None:
    scn = load_scenario("difficult")
    zone = scn.zones[0]
    cx = sum(p[0] for p in zone.polygon) / 4
    cy = sum(p[1] for p in zone.polygon) / 4
    env = FactoryNavEnv(scn, reward_params=RewardParams())
    obs, info = env.reset(seed=0, options={"start": (cx, cy, 0.0), "goal": (cx + 3, cy),
                                           "preference": (1.0, 0.0, 0.0)})
    np.testing.assert_allclose(obs[PREF], [1.0, 0.0, 0.0])
    assert obs[GOAL.start] == pytest.approx(3.0 / 40.0)
    assert obs[GOAL.start + 1] == pytest.approx(0.0, abs=1e-6)
    _, _, _, _, info = env.step(command_to_action(0.9, 0.0))  # 0.9 m/s in a 0.5 m/s zone
    r_fast = info["vector_reward"][0]
    env.reset(seed=0, options={"start": (cx, cy, 0.0), "goal": (cx + 3, cy)})
    _, _, _, _, info = env.step(command_to_action(0.4, 0.0))
    assert r_fast - info["vector_reward"][0] == pytest.approx(-10.0, abs=0.5)
    with pytest.raises(ValueError, match="outside the map"):
        env.reset(options={"goal": (100.0, 0.0)})
    with pytest.raises(ValueError, match="unknown reset option"):
        env.reset(options={"gaol": (1.0, 1.0)})
    with pytest.raises(ValueError, match="sum to 1"):
        env.reset(options={"preference": (0.5, 0.5, 0.5)})


def test_vector_env_auto_reset_and_replay() -> None:
    n = 4
    venv = VectorFactoryNav(n, "empty", seed=5)
    venv.set_task(1, preference=(0.2, 0.7, 0.1))
    obs, _ = venv.reset()
    assert obs.shape == (n, OBS_DIM)
    np.testing.assert_allclose(venv.preferences[1], [0.2, 0.7, 0.1])
    first_obs = obs.copy()
    finished = None
    actions_log: list[np.ndarray] = []
    for _ in range(300):
        acts = np.stack([_toward_goal(o, 0.8) for o in obs])
        actions_log.append(acts)
        obs, r, term, trunc, info = venv.step(acts)
        assert r.shape == (n, 3) and r.dtype == np.float32
        ended = term | trunc
        if ended.any():
            i = int(np.nonzero(ended)[0][0])
            finished = (i, info["episodes"][i], info["final_obs"][i].copy(), obs[i].copy())
            assert all((e is None) != ended[k] for k, e in enumerate(info["episodes"]))
            break
    assert finished is not None
    i, ep, final, new_first = finished
    assert ep.outcome == "success"
    # the row of obs is the next episode's first observation (at the start, no motion yet)
    np.testing.assert_allclose(new_first[SCAN_DIFF], 0.0)
    np.testing.assert_allclose(new_first[VEL], 0.0)
    assert final[GOAL.start] * 40 <= 0.5 + 1e-5
    # replay world i's episode in the single env from its seed
    env = FactoryNavEnv("empty")
    o, _ = env.reset(seed=ep.seed, options={"preference": ep.preference})
    np.testing.assert_allclose(o, first_obs[i], atol=1e-7)
    for acts in actions_log:
        o, _, term, trunc, info1 = env.step(acts[i])
        if term or trunc:
            break
    assert info1["episode"].steps == ep.steps
    np.testing.assert_allclose(info1["episode"].vector_return, ep.vector_return, rtol=1e-6)


def test_vector_env_is_seeded() -> None:
    def run(seed: int) -> np.ndarray:
        venv = VectorFactoryNav(3, "simple", seed=seed)
        venv.reset()
        acts = np.tile(np.array([0.0, 0.3], np.float32), (3, 1))
        out = [venv.step(acts)[0] for _ in range(30)]
        return np.stack(out)

    np.testing.assert_array_equal(run(1), run(1))
    assert not np.array_equal(run(1), run(2))


def test_lidar_noise_option() -> None:
    env = FactoryNavEnv("difficult", lidar_noise_std=0.02, lidar_dropout=0.05)
    obs, _ = env.reset(seed=0)
    clean = env.world.scans[0] / LIDAR_RANGE
    assert env.observation_space.contains(obs)
    assert not np.allclose(obs[SCAN], clean)


def test_env_reward_equals_the_numpy_reward_functions() -> None:
    from sesn.reward import vector_reward

    env = FactoryNavEnv("difficult", preference=(0.4, 0.4, 0.2))
    env.reset(seed=2, options={"start": (12.0, 14.0, 0.5)})
    rng = np.random.default_rng(0)
    w = env.world
    dist_prev = float(np.hypot(*(np.array(env.scenario.goal) - w.pose[0, :2])))
    checked = 0
    for _ in range(60):
        cmd_prev = w.cmd[0].copy()
        obs, r, term, trunc, info = env.step(rng.uniform(-1, 1, 2).astype(np.float32))
        dist = float(np.hypot(*(np.array(env.scenario.goal) - w.pose[0, :2])))
        expect = vector_reward(w.scans[0].min(), w.cmd[0, 0], w.cmd[0, 1], cmd_prev[0],
                               cmd_prev[1], dist_prev, dist, w.speed_limit[0], RewardParams())
        np.testing.assert_allclose(info["vector_reward"], expect, rtol=1e-6, atol=1e-5)
        assert r == pytest.approx(float(np.dot([0.4, 0.4, 0.2], expect)), abs=1e-4)
        dist_prev = dist
        checked += 1
        if term or trunc:
            break
    assert checked > 5


def test_render_command_writes_a_png(tmp_path: Path) -> None:
    from sesn.cli import main

    traj = tmp_path / "path.csv"
    traj.write_text("3,1.5\n5,10\n20,30\n22,38.5\n")
    out = tmp_path / "map.png"
    assert main(["render", "difficult", "--out", str(out), "--trajectory", str(traj)]) == 0
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and out.stat().st_size > 20_000
    assert main(["render", "no-such-map", "--out", str(out)]) == 2


def test_set_goal_mid_episode() -> None:
    env = FactoryNavEnv("empty")
    env.reset(seed=0)
    env.step(command_to_action(0.0, 0.0))
    x, y, _ = env.world.pose[0]
    env.set_goal((x + 0.3, y))  # right next to the robot
    obs, _, term, _, info = env.step(command_to_action(0.0, 0.0))
    assert term and info["outcome"] == "success"
    assert info["episode"].goal == pytest.approx((x + 0.3, y))
    with pytest.raises(ValueError, match="outside the map"):
        env.set_goal((-5.0, 0.0))


def test_bench_command_runs(capsys: pytest.CaptureFixture[str]) -> None:
    from sesn.cli import main

    code = main(["bench", "sim", "--scenario", "simple", "--worlds", "1", "2", "--steps", "20",
                 "--repeat", "1",
                 "--lidar-seconds", "0.02", "--expert-episodes", "2"])
    out = capsys.readouterr().out
    assert code == 0
    for heading in ("env-steps per second", "LiDAR scans per second", "reference driver"):
        assert heading in out


def test_bad_actions_are_rejected_clearly() -> None:
    env = FactoryNavEnv("empty")
    env.reset(seed=0)
    with pytest.raises(ValueError, match=r"shape \(1, 2\)"):
        env.step(np.zeros(3, np.float32))
    with pytest.raises(ValueError, match="finite"):
        env.step(np.array([np.nan, 0.0], np.float32))
    venv = VectorFactoryNav(3, "empty")
    venv.reset()
    with pytest.raises(ValueError, match=r"shape \(3, 2\)"):
        venv.step(np.zeros((2, 2), np.float32))


def test_rgb_array_render() -> None:
    env = gym.make("sesn/FactoryNav-v0", scenario="simple", render_mode="rgb_array")
    env.reset(seed=0)
    frame = env.render()
    assert frame.shape == (480, 480, 3) and frame.dtype == np.uint8
    assert frame.std() > 10  # not a blank image
    with pytest.raises(ValueError, match="render mode"):
        FactoryNavEnv("simple", render_mode="human")


def test_reset_options_scope() -> None:
    env = FactoryNavEnv("empty", preference=(0.5, 0.4, 0.1))
    env.reset(seed=0, options={"scenario": "simple", "preference": (1.0, 0.0, 0.0)})
    assert env.scenario.name == "simple"
    obs, _ = env.reset(seed=0)
    assert env.scenario.name == "simple"  # the map stays
    np.testing.assert_allclose(obs[PREF], [0.5, 0.4, 0.1], atol=1e-6)  # the preference does not


def test_people_comfort_ignores_walls_and_counts_people() -> None:
    from sesn.reward import vector_reward

    scn = load_scenario("empty")
    start = (0.75, 5.0, math.pi / 2)  # 0.75 m from the left wall: inside d_s, beyond d_c
    lidar = FactoryNavEnv(scn, preference=(1.0, 0.0, 0.0))
    people = FactoryNavEnv(scn, preference=(1.0, 0.0, 0.0),
                           reward_params=RewardParams(comfort="people"))
    for env in (lidar, people):
        env.reset(seed=0, options={"start": start})
    stop = command_to_action(0.5, 0.0)
    r_lidar = lidar.step(stop)[4]["vector_reward"][0]
    r_people = people.step(stop)[4]["vector_reward"][0]
    assert r_lidar < -1.0  # the wall costs comfort in the paper's form
    assert r_people == 0.0  # no person in the room: nothing to keep comfortable from
    crowd = load_scenario("simple")
    # the same with the speed cost near people (people_speed_cost, d_p 12 m: the people are
    # 10-11 m away): the env's r_s is the Python reward's, and the term is charged
    for params in (RewardParams(comfort="people"),
                   RewardParams(comfort="people", people_speed_cost=2.0, d_p=12.0)):
        env = FactoryNavEnv(crowd, preference=(1.0, 0.0, 0.0), reward_params=params)
        env.reset(seed=1)
        w = env.world
        charged = 0
        for _ in range(40):
            cmd_prev = w.cmd[0].copy()
            info = env.step(command_to_action(0.3, 0.2))[4]
            gap = (np.hypot(*(w.people_pos[0] - w.pose[0, :2]).T) - w.crowd.radius).min()
            expect = vector_reward(w.scans[0].min(), w.cmd[0, 0], w.cmd[0, 1], cmd_prev[0],
                                   cmd_prev[1], 0.0, 0.0, w.speed_limit[0], params,
                                   comfort=gap)
            assert info["vector_reward"][0] == pytest.approx(expect[0], abs=1e-5)
            charged += expect[0] < vector_reward(  # r_s without the term
                w.scans[0].min(), w.cmd[0, 0], w.cmd[0, 1], cmd_prev[0], cmd_prev[1], 0.0, 0.0,
                w.speed_limit[0], RewardParams(comfort="people"), comfort=gap)[0] - 1e-4
            if info["outcome"] != "running":
                break
        if params.people_speed_cost > 0:
            assert charged > 0


def test_footprint_proximity_is_the_reward_the_env_gives() -> None:
    from sesn.reward import proximity_range, vector_reward

    params = RewardParams(proximity="footprint")
    env = FactoryNavEnv("empty", preference=(0.6, 0.3, 0.1), reward_params=params)
    # heading north 0.5 m from the east wall: the wall is beside the robot
    env.reset(seed=0, options={"start": (9.5, 5.0, math.pi / 2)})
    w = env.world
    seen = []
    for _ in range(5):
        cmd_prev = w.cmd[0].copy()
        _, _, term, _, info = env.step(command_to_action(0.2, 0.0))
        assert not term
        l_fp = proximity_range(w.scans[0], params)
        seen.append((w.scans[0].min(), l_fp))
        expect = vector_reward(l_fp, w.cmd[0, 0], w.cmd[0, 1], cmd_prev[0], cmd_prev[1],
                               0.0, 0.0, w.speed_limit[0], params)
        assert info["vector_reward"][0] == pytest.approx(expect[0], abs=1e-5)
    # beside a wall the footprint measure is the centre range plus circumradius - half width
    l_centre, l_fp = seen[-1]
    assert l_centre == pytest.approx(0.5, abs=0.02)
    assert l_fp == pytest.approx(l_centre + 0.32 - 0.2, abs=0.01)


def test_continuous_smoothness_is_the_r_m_the_env_gives() -> None:
    from sesn.reward import vector_reward

    params = RewardParams(smooth_cost=0.5)
    env = FactoryNavEnv("empty", preference=(0.1, 0.1, 0.8), reward_params=params)
    env.reset(seed=0)
    w = env.world
    seen = []
    for v, phi in ((0.3, 0.0), (0.4, 0.3), (0.4, 0.3), (0.2, -0.2)):
        cmd_prev = w.cmd[0].copy()
        info = env.step(command_to_action(v, phi))[4]
        expect = vector_reward(w.scans[0].min(), w.cmd[0, 0], w.cmd[0, 1], cmd_prev[0],
                               cmd_prev[1], 0.0, 0.0, w.speed_limit[0], params)
        assert info["vector_reward"][2] == pytest.approx(expect[2], abs=1e-5)
        seen.append(info["vector_reward"][2])
    # a steady turn still costs k |phi|; a change of v and phi within the thresholds costs more
    assert seen[2] == pytest.approx(-0.5 * 0.3, abs=1e-5)
    assert seen[3] < seen[2] < 0.0


def test_time_limit_scales_the_episode_with_its_task() -> None:
    from sesn.env import TIME_LIMIT_MARGIN

    scn = load_scenario("empty")
    dist = math.dist(scn.start[:2], scn.goal)
    stand = np.array([[-1.0, 0.0]], np.float32)  # v = 0: never arrives

    def steps_until_end(time_limit: float) -> tuple[int, bool]:
        venv = VectorFactoryNav(1, "empty", seed=0, time_limit=time_limit)
        venv.reset()
        for k in range(1, scn.step_limit + 1):
            _, _, term, trunc, info = venv.step(stand)
            if term[0] or trunc[0]:
                return k, bool(trunc[0])
        raise AssertionError("the episode never ended")

    k, truncated = steps_until_end(2.0)
    assert truncated and k == math.ceil(2.0 * dist / 0.1) + TIME_LIMIT_MARGIN
    assert k < scn.step_limit
    assert steps_until_end(1000.0) == (scn.step_limit, True)  # never above the scenario's
    assert steps_until_end(0.0) == (scn.step_limit, True)     # 0: the scenario's limit
    with pytest.raises(ValueError, match="time_limit"):
        VectorFactoryNav(1, "empty", time_limit=-1.0)
