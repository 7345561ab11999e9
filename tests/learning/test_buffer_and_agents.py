"""Replay buffer (storage, scalarisation, relabelling, files) and one update of each agent."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from sesn.agents import DDPG, TD3, DDPGConfig, NetworkConfig, TD3Config
from sesn.agents.networks import OBS_DIM, PREF, Actor, Critics
from sesn.training.buffer import ReplayBuffer, bytes_per_transition


def _fill(buf: ReplayBuffer, n: int, rng: np.random.Generator) -> None:
    obs = rng.random((n, OBS_DIM), dtype=np.float32)
    w = rng.dirichlet(np.ones(3), size=n).astype(np.float32)
    obs[:, PREF] = w
    nxt = obs.copy()
    buf.add(obs, rng.uniform(-1, 1, (n, 2)).astype(np.float32),
            rng.normal(size=(n, 3)).astype(np.float32), nxt, rng.random(n) < 0.1)


def test_bytes_per_transition_and_table1_total():
    assert bytes_per_transition() == 2957
    assert 1_500_000 * bytes_per_transition() / 1e9 == pytest.approx(4.4355, abs=1e-3)


def test_ring_buffer_wraps_and_scalarises_with_stored_w():
    rng = np.random.default_rng(0)
    buf = ReplayBuffer(10)
    _fill(buf, 7, rng)
    _fill(buf, 7, rng)
    assert len(buf) == 10 and buf.pos == 4
    b = buf.sample(64, rng, reward_scale=2.0)
    w = b.obs[:, PREF].numpy()
    # every sampled reward equals 2 * w . r of some stored row with that w
    stored = {tuple(np.round(buf.obs[i, PREF], 6)): 2 * buf.obs[i, PREF] @ buf.reward[i]
              for i in range(10)}
    for wi, ri in zip(w, b.reward.numpy(), strict=True):
        assert ri == pytest.approx(stored[tuple(np.round(wi, 6))], rel=1e-5)


def test_relabelling_replaces_w_in_both_observations_and_reward():
    rng = np.random.default_rng(1)
    buf = ReplayBuffer(100)
    _fill(buf, 100, rng)
    fixed = np.array([0.2, 0.3, 0.5], np.float32)
    b = buf.sample(40, rng, relabel_fraction=0.5, sampler=lambda r, n: np.tile(fixed, (n, 1)))
    np.testing.assert_allclose(b.obs[:20, PREF].numpy(), np.tile(fixed, (20, 1)))
    np.testing.assert_allclose(b.next_obs[:20, PREF].numpy(), np.tile(fixed, (20, 1)))
    assert not np.allclose(b.obs[20:, PREF].numpy(), fixed)
    # the buffer itself is untouched
    assert not np.any(np.all(np.isclose(buf.obs[:, PREF], fixed), axis=1))


def test_buffer_file_round_trip_and_bad_file(tmp_path):
    rng = np.random.default_rng(2)
    buf = ReplayBuffer(50)
    _fill(buf, 30, rng)
    buf.save(tmp_path / "b.npz")
    back = ReplayBuffer.load(tmp_path / "b.npz")
    assert len(back) == 30 and back.pos == buf.pos
    np.testing.assert_array_equal(back.reward[:30], buf.reward[:30])
    with pytest.raises(ValueError, match="capacity 50"):
        ReplayBuffer.load(tmp_path / "b.npz", capacity=80)
    (tmp_path / "bad.npz").write_bytes(b"not a zip")
    with pytest.raises(ValueError, match="bad.npz"):
        ReplayBuffer.load(tmp_path / "bad.npz")


def test_networks_shapes_and_preference_input():
    torch.manual_seed(0)
    obs = torch.rand(5, OBS_DIM)
    for pool in (1, 4):
        actor = Actor(NetworkConfig(hidden=(32,), scan_features=8, scan_pool=pool))
        a = actor(obs)
        assert a.shape == (5, 2) and a.abs().max() <= 1.0
        changed = obs.clone()
        changed[:, PREF] = torch.tensor([0.1, 0.1, 0.8])
        assert not torch.allclose(actor(changed), a)  # w changes the action
    blind = Actor(NetworkConfig(hidden=(32,), scan_features=8, use_preference=False))
    changed = obs.clone()
    changed[:, PREF] = 0.0
    assert torch.equal(blind(changed), blind(obs))  # baselines ignore w
    q = Critics(NetworkConfig(hidden=(32,), scan_features=8), 2)(obs, torch.zeros(5, 2))
    assert q.shape == (2, 5)


def _batch(rng):
    buf = ReplayBuffer(600)
    _fill(buf, 600, rng)
    return buf.sample(64, rng)


@pytest.mark.parametrize("agent_cls", ["td3", "ddpg"])
def test_updates_change_weights_and_return_metrics(agent_cls):
    torch.manual_seed(0)
    rng = np.random.default_rng(0)
    net = NetworkConfig(hidden=(32, 32), scan_features=8)
    agent = (TD3(TD3Config(network=net, actor_update_every=2)) if agent_cls == "td3"
             else DDPG(DDPGConfig(network=net)))
    before = [p.detach().clone() for p in agent.actor.parameters()]
    target_before = [p.detach().clone() for p in agent.critic_target.parameters()]
    metrics = {}
    for _ in range(10):
        metrics = agent.update(_batch(rng))
    assert {"critic_loss", "q_mean"} <= set(metrics)
    assert all(np.isfinite(v) for v in metrics.values())
    assert any(not torch.equal(a, b) for a, b in zip(before, agent.actor.parameters(), strict=True))
    assert any(not torch.equal(a, b)
               for a, b in zip(target_before, agent.critic_target.parameters(), strict=True))


def test_td3_delays_actor_and_targets():
    torch.manual_seed(0)
    rng = np.random.default_rng(0)
    agent = TD3(TD3Config(network=NetworkConfig(hidden=(16,), scan_features=4),
                          actor_update_every=5, actor_target_every=5, critic_target_every=10))
    actor0 = [p.detach().clone() for p in agent.actor.parameters()]
    ctarget0 = [p.detach().clone() for p in agent.critic_target.parameters()]
    for _ in range(4):
        m = agent.update(_batch(rng))
        assert "actor_loss" not in m
    assert all(torch.equal(a, b) for a, b in zip(actor0, agent.actor.parameters(), strict=True))
    assert "actor_loss" in agent.update(_batch(rng))  # the 5th
    for _ in range(4):
        agent.update(_batch(rng))
    assert all(torch.equal(a, b)
               for a, b in zip(ctarget0, agent.critic_target.parameters(), strict=True))
    agent.update(_batch(rng))  # the 10th moves the critic target
    assert any(not torch.equal(a, b)
               for a, b in zip(ctarget0, agent.critic_target.parameters(), strict=True))


def test_network_layout_matches_the_env_contract():
    from sesn import env
    from sesn.agents import networks

    assert networks.OBS_DIM == env.OBS_DIM
    for name in ("SCAN", "SCAN_DIFF", "PREF"):
        assert getattr(networks, name) == getattr(env, name)
    assert slice(env.GOAL.start, env.VEL.stop) == networks.GOAL_VEL
