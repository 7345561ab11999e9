"""Weight averaging of snapshots (sesn.training.average): the mean, and refusals."""

from __future__ import annotations

import pytest
import torch

from sesn.agents import TD3, CheckpointError, NetworkConfig, TD3Config, load_policy
from sesn.agents.checkpoint import save_checkpoint
from sesn.agents.networks import OBS_DIM
from sesn.training.average import average_policies, main
from sesn.training.dataclass_io import to_dict

NET = NetworkConfig(hidden=(32, 32), scan_features=8, scan_pool=4)


def _policy(path, seed, net=NET, **over):
    torch.manual_seed(seed)
    agent = TD3(TD3Config(network=net))
    payload = {"method": "sesn", "obs_dim": OBS_DIM, "agent_config": to_dict(agent.cfg),
               "normalisation": {"diff_scale": 10.0, "reward_scale": 1.0, "lidar_range": 10.0},
               "agent": {"actor": agent.actor.state_dict()}, "git_commit": "test",
               "trainer_summary": {"env_steps": 1000 * seed}}
    payload.update(over)
    save_checkpoint(path, payload)
    return agent.actor.state_dict()


def test_the_average_is_the_elementwise_mean_and_loads_as_a_policy(tmp_path):
    states = [_policy(tmp_path / f"p{s}.pt", s) for s in range(3)]
    out = tmp_path / "avg.pt"
    assert main([str(tmp_path / f"p{s}.pt") for s in range(3)] + ["--out", str(out)]) == 0
    policy = load_policy(out)
    for name, tensor in policy.actor.state_dict().items():
        expected = (states[0][name] + states[1][name] + states[2][name]) / 3
        torch.testing.assert_close(tensor, expected)
        assert not torch.equal(tensor, states[0][name])
    assert policy.lidar_range == 10.0
    assert policy.meta["trainer_summary"]["averaged_from"] == [
        str(tmp_path / f"p{s}.pt") for s in range(3)]
    obs = torch.rand(4, OBS_DIM).numpy()
    assert policy.act(obs).shape == (4, 2)


def test_averaging_one_file_of_itself_changes_nothing(tmp_path):
    state = _policy(tmp_path / "p.pt", 0)
    payload = average_policies([tmp_path / "p.pt", tmp_path / "p.pt"])
    for name, tensor in payload["agent"]["actor"].items():
        assert torch.equal(tensor, state[name])


def test_files_of_different_runs_are_refused_with_the_field(tmp_path):
    _policy(tmp_path / "a.pt", 0)
    _policy(tmp_path / "range.pt", 1,
            normalisation={"diff_scale": 10.0, "reward_scale": 1.0, "lidar_range": 3.5})
    with pytest.raises(CheckpointError, match="range.pt: normalisation differs"):
        average_policies([tmp_path / "a.pt", tmp_path / "range.pt"])
    _policy(tmp_path / "wide.pt", 1, net=NetworkConfig(hidden=(32, 32), scan_features=16,
                                                       scan_pool=4))
    with pytest.raises(CheckpointError, match="wide.pt: agent_config differs"):
        average_policies([tmp_path / "a.pt", tmp_path / "wide.pt"])
    _policy(tmp_path / "td3.pt", 1, method="td3")
    with pytest.raises(CheckpointError, match="td3.pt: method differs"):
        average_policies([tmp_path / "a.pt", tmp_path / "td3.pt"])


def test_bad_requests_give_one_line_and_write_nothing(tmp_path, capsys):
    _policy(tmp_path / "a.pt", 0)
    out = tmp_path / "avg.pt"
    assert main([str(tmp_path / "a.pt"), "--out", str(out)]) == 2
    assert "at least 2 policy files, got 1" in capsys.readouterr().err
    assert main([str(tmp_path / "a.pt"), str(tmp_path / "missing.pt"), "--out", str(out)]) == 2
    assert "missing.pt: checkpoint file not found" in capsys.readouterr().err
    (tmp_path / "text.pt").write_text("not weights\n")
    assert main([str(tmp_path / "a.pt"), str(tmp_path / "text.pt"), "--out", str(out)]) == 2
    assert "text.pt: not a checkpoint: a text file" in capsys.readouterr().err
    assert main([str(tmp_path / "a.pt"), str(tmp_path / "a.pt"), "--out",
                 str(tmp_path / "a.pt")]) == 2
    assert "is one of the files to average" in capsys.readouterr().err
    assert not out.exists()
