"""Checkpoint round trip, the policy API, and clear errors for bad files."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from sesn.agents import TD3, CheckpointError, NetworkConfig, TD3Config, load_policy
from sesn.agents.checkpoint import load_checkpoint, save_checkpoint
from sesn.agents.networks import OBS_DIM
from sesn.agents.policy import export_policy
from sesn.training.dataclass_io import to_dict

NET = NetworkConfig(hidden=(32, 32), scan_features=8, scan_pool=4)


def _save(path, agent, **over):
    payload = {"method": "sesn", "obs_dim": OBS_DIM, "agent_config": to_dict(agent.cfg),
               "normalisation": {"diff_scale": 10.0, "reward_scale": 1.0},
               "agent": agent.state_dict(), "git_commit": "test"}
    payload.update(over)
    save_checkpoint(path, payload)


def test_round_trip_restores_networks_and_optimisers(tmp_path):
    torch.manual_seed(0)
    agent = TD3(TD3Config(network=NET))
    obs = torch.rand(3, OBS_DIM)
    agent.actor_opt.step()  # give the optimiser some state
    _save(tmp_path / "c.pt", agent)
    data = load_checkpoint(tmp_path / "c.pt")
    other = TD3(TD3Config(network=NET))
    other.load_state_dict(data["agent"])
    assert torch.equal(other.act(obs), agent.act(obs))
    assert other.critic_opt.state_dict()["param_groups"] == agent.critic_opt.state_dict()[
        "param_groups"]
    policy = load_policy(tmp_path / "c.pt")
    np.testing.assert_allclose(policy.act(obs.numpy()), agent.act(obs).numpy(), atol=1e-6)
    single = policy.act(obs[0].numpy())
    assert single.shape == (2,)
    # a small policy-only export acts the same
    export_policy(tmp_path / "c.pt", tmp_path / "p.pt")
    small = load_policy(tmp_path / "p.pt")
    np.testing.assert_array_equal(small.act(obs.numpy()), policy.act(obs.numpy()))
    assert (tmp_path / "p.pt").stat().st_size < (tmp_path / "c.pt").stat().st_size
    with pytest.raises(ValueError, match="shape"):
        policy.act(np.zeros(10))


def test_corrupt_and_mismatched_files_name_the_file(tmp_path):
    missing = tmp_path / "nope.pt"
    with pytest.raises(CheckpointError, match="nope.pt.*not found"):
        load_policy(missing)
    corrupt = tmp_path / "corrupt.pt"
    corrupt.write_bytes(b"\x80\x02garbage" * 10)
    with pytest.raises(CheckpointError, match="corrupt.pt.*not a readable"):
        load_policy(corrupt)
    torch.save({"some": torch.zeros(2)}, tmp_path / "foreign.pt")
    with pytest.raises(CheckpointError, match="foreign.pt.*header"):
        load_policy(tmp_path / "foreign.pt")
    agent = TD3(TD3Config(network=NET))
    _save(tmp_path / "dim.pt", agent, obs_dim=100)
    with pytest.raises(CheckpointError, match="dim.pt.*length 100"):
        load_policy(tmp_path / "dim.pt")
    # weights that do not fit the stored network sizes
    cfg = to_dict(agent.cfg)
    cfg["network"]["hidden"] = [64, 64]
    _save(tmp_path / "shape.pt", agent, agent_config=cfg)
    with pytest.raises(CheckpointError, match="shape.pt.*actor weights do not match"):
        load_policy(tmp_path / "shape.pt")
    # truncated file
    _save(tmp_path / "full.pt", agent)
    raw = (tmp_path / "full.pt").read_bytes()
    (tmp_path / "cut.pt").write_bytes(raw[: len(raw) // 2])
    with pytest.raises(CheckpointError, match="cut.pt"):
        load_policy(tmp_path / "cut.pt")
    with pytest.raises(CheckpointError, match="method 'sesn', expected 'td3'"):
        load_policy(tmp_path / "full.pt", expect_method="td3")



def test_files_that_are_no_checkpoint_say_what_they_are(tmp_path):
    text = tmp_path / "notes.pt"
    text.write_text("sesn policy v2\nsee the README\n")  # torch.load: "pop from empty list"
    with pytest.raises(CheckpointError, match=r"notes.pt: not a checkpoint: a text file "
                                              r"starting 'sesn policy v2'$"):
        load_policy(text)
    long_line = tmp_path / "sidecar.pt"  # torch.load: KeyError 104
    long_line.write_text("hello: the first line of this file is longer than forty characters\n")
    with pytest.raises(CheckpointError, match=r"sidecar.pt: not a checkpoint: a text file "
                                              r"starting 'hello: the first line .*\.\.\.'$"):
        load_policy(long_line)
    empty = tmp_path / "empty.pt"
    empty.write_bytes(b"")
    with pytest.raises(CheckpointError, match="empty.pt: not a checkpoint: an empty file"):
        load_policy(empty)
    binary = tmp_path / "noise.pt"
    binary.write_bytes(bytes(range(64)))
    with pytest.raises(CheckpointError, match="noise.pt: not a checkpoint: binary data"):
        load_policy(binary)
    archive = tmp_path / "other.zip"
    import zipfile

    with zipfile.ZipFile(archive, "w") as z:
        z.writestr("readme.txt", "hi")
    with pytest.raises(CheckpointError, match="other.zip: not a checkpoint: a zip that is not "
                                              "a torch checkpoint .holds readme.txt"):
        load_policy(archive)
    agent = TD3(TD3Config(network=NET))
    _save(tmp_path / "full.pt", agent)
    raw = (tmp_path / "full.pt").read_bytes()
    (tmp_path / "cut.pt").write_bytes(raw[: len(raw) // 2])
    with pytest.raises(CheckpointError, match="cut.pt: not a readable checkpoint: a truncated "
                                              "or damaged zip file"):
        load_policy(tmp_path / "cut.pt")
    torch.save([1, 2], tmp_path / "list.pt")
    with pytest.raises(CheckpointError, match="list.pt: not an sesn checkpoint .* holding a list"):
        load_policy(tmp_path / "list.pt")
    data = torch.load(tmp_path / "full.pt", weights_only=True)
    del data["agent"], data["obs_dim"]
    torch.save(data, tmp_path / "partial.pt")
    with pytest.raises(CheckpointError, match=r"partial.pt: .*lacks \['obs_dim', 'agent'\]"):
        load_policy(tmp_path / "partial.pt")

def test_save_is_atomic_no_temp_left(tmp_path):
    agent = TD3(TD3Config(network=NET))
    _save(tmp_path / "a.pt", agent)
    _save(tmp_path / "a.pt", agent)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.pt"]


def test_shipped_default_policy_and_sidecar():
    import yaml

    from sesn.agents import DEFAULT_WEIGHTS

    policy = load_policy(DEFAULT_WEIGHTS)
    assert policy.method == "sesn" and policy.uses_preference
    assert policy.act(np.zeros((3, OBS_DIM), np.float32)).shape == (3, 2)
    side = yaml.safe_load(DEFAULT_WEIGHTS.with_suffix(".yaml").read_text())
    for key in ("command", "seed", "wall_time_s", "git_commit", "evaluation"):
        assert side[key] not in (None, "")
    assert side["command"].startswith("sesn train --config factory-teacher-people")
    assert set(side["evaluation"]["results"]) == {"simple", "difficult"}
    # the file drives as it was trained and shipped: through its filter, with the planner
    assert policy.shield is not None and policy.waypoints is not None
    assert side["waypoints"] == policy.waypoints.as_dict()
    assert side["suites"]["test"] and side["suites"]["selection"]
    assert DEFAULT_WEIGHTS.stat().st_size < 5_000_000


def test_validation_maps_are_not_the_test_maps():
    from sesn.training.select import validation_map
    from sesn.world.scenario import load_scenario

    val = validation_map(1001)
    test = load_scenario("difficult")
    assert len(val.obstacles) == len(test.obstacles) == 20
    assert {(o.x, o.y) for o in val.obstacles}.isdisjoint({(o.x, o.y) for o in test.obstacles})


def test_policies_without_history_keep_loading_and_ignore_it(tmp_path):
    """Files written before HISTORY existed (obs_dim 367) load; a history network needs 373."""
    from sesn.observation import HISTORY, LEGACY_OBS_DIM

    torch.manual_seed(1)
    agent = TD3(TD3Config(network=NET))
    _save(tmp_path / "old.pt", agent, obs_dim=LEGACY_OBS_DIM)
    old = load_policy(tmp_path / "old.pt")
    obs = np.random.default_rng(0).random((4, OBS_DIM), dtype=np.float32)
    moved = obs.copy()
    moved[:, HISTORY] = -obs[:, HISTORY]
    np.testing.assert_array_equal(old.act(obs), old.act(moved))
    mem = TD3(TD3Config(network=NetworkConfig(hidden=(32, 32), scan_features=8, scan_pool=4,
                                              use_history=True)))
    _save(tmp_path / "mem.pt", mem)
    policy = load_policy(tmp_path / "mem.pt")
    assert not np.array_equal(policy.act(obs), policy.act(moved))
    _save(tmp_path / "mem_old.pt", mem, obs_dim=LEGACY_OBS_DIM)
    with pytest.raises(CheckpointError, match="mem_old.pt.*length 367"):
        load_policy(tmp_path / "mem_old.pt")


def test_the_policy_file_says_which_lidar_it_was_trained_with(tmp_path):
    """normalisation.lidar_range: recorded by training, 3.5 m for files from before it was."""
    from sesn.agents.policy import trained_lidar_range
    from sesn.world.lidar import LIDAR_RANGE

    agent = TD3(TD3Config(network=NET))
    _save(tmp_path / "old.pt", agent)  # no lidar_range: the paper's LiDAR
    assert load_policy(tmp_path / "old.pt").lidar_range == LIDAR_RANGE == 3.5
    _save(tmp_path / "long.pt", agent,
          normalisation={"diff_scale": 10.0, "reward_scale": 1.0, "lidar_range": 10.0})
    policy = load_policy(tmp_path / "long.pt")
    assert policy.lidar_range == 10.0 and policy.world_options.lidar_range == 10.0
    assert trained_lidar_range(tmp_path / "long.pt") == 10.0
    for bad in (0.0, -2.0, float("nan"), "far"):
        _save(tmp_path / "bad.pt", agent,
              normalisation={"diff_scale": 10.0, "reward_scale": 1.0, "lidar_range": bad})
        with pytest.raises(CheckpointError, match=r"bad.pt: normalisation.lidar_range"):
            load_policy(tmp_path / "bad.pt")


def test_open_sectors_show_an_opening_that_min_pooling_hides():
    """network.scan_open: one far beam in a sector of near ones (a doorway seen from afar)
    changes nothing for the paper's min-pooled branch and changes the action with it."""
    from sesn.agents.networks import Actor
    from sesn.observation import SCAN

    obs = np.zeros((1, OBS_DIM), np.float32)
    obs[0, SCAN] = 0.3
    door = obs.copy()
    door[0, SCAN.start + 41] = 1.0  # one beam of the sector of beams 40-43
    for scan_open in (False, True):
        torch.manual_seed(0)
        actor = Actor(NetworkConfig(hidden=(32, 32), scan_features=8, scan_pool=4,
                                    scan_open=scan_open))
        assert actor.trunk.static.weight.shape[1] == (90 if scan_open else 45)
        with torch.no_grad():
            a, b = actor(torch.from_numpy(obs)), actor(torch.from_numpy(door))
        assert torch.equal(a, b) != scan_open


def test_policies_from_before_people_keep_loading_and_a_people_network_needs_them(tmp_path):
    """Files of obs_dim 373 (before PEOPLE) load for networks without use_people; a network
    that reads PEOPLE refuses a file that says it was trained without it."""
    from sesn.observation import PEOPLE, PRE_PEOPLE_OBS_DIM

    torch.manual_seed(2)
    mem = TD3(TD3Config(network=NetworkConfig(hidden=(32, 32), scan_features=8, scan_pool=4,
                                              use_history=True)))
    _save(tmp_path / "before.pt", mem, obs_dim=PRE_PEOPLE_OBS_DIM)
    before = load_policy(tmp_path / "before.pt")
    obs = np.random.default_rng(1).random((4, OBS_DIM), dtype=np.float32)
    moved = obs.copy()
    moved[:, PEOPLE] = -obs[:, PEOPLE]
    np.testing.assert_array_equal(before.act(obs), before.act(moved))
    people = TD3(TD3Config(network=NetworkConfig(hidden=(32, 32), scan_features=8, scan_pool=4,
                                                 use_history=True, use_people=True)))
    _save(tmp_path / "people.pt", people)
    assert not np.array_equal(load_policy(tmp_path / "people.pt").act(obs),
                              load_policy(tmp_path / "people.pt").act(moved))
    _save(tmp_path / "people_old.pt", people, obs_dim=PRE_PEOPLE_OBS_DIM)
    with pytest.raises(CheckpointError, match="people_old.pt.*length 373"):
        load_policy(tmp_path / "people_old.pt")
