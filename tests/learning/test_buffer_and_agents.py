"""Replay buffer (storage, scalarisation, relabelling, files) and one update of each agent."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from sesn.agents import TD3, NetworkConfig, TD3Config, ddpg_config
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
    assert bytes_per_transition() == 3133
    assert 1_500_000 * bytes_per_transition() / 1e9 == pytest.approx(4.6995, abs=1e-3)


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


def test_a_buffer_file_from_before_people_resumes_with_people_zero(tmp_path):
    """Runs started before PEOPLE existed stored 373-wide observations; they resume (their
    networks never read PEOPLE), other widths are refused naming the file."""
    from sesn.observation import PRE_PEOPLE_OBS_DIM

    rng = np.random.default_rng(3)
    buf = ReplayBuffer(20)
    _fill(buf, 12, rng)
    old = ReplayBuffer(20, PRE_PEOPLE_OBS_DIM)
    old.add(buf.obs[:12, :PRE_PEOPLE_OBS_DIM], buf.action[:12], buf.reward[:12],
            buf.next_obs[:12, :PRE_PEOPLE_OBS_DIM], buf.terminated[:12])
    old.save(tmp_path / "old.npz")
    back = ReplayBuffer.load(tmp_path / "old.npz")
    assert back.obs.shape == (20, OBS_DIM) and len(back) == 12
    np.testing.assert_array_equal(back.obs[:12, :PRE_PEOPLE_OBS_DIM],
                                  buf.obs[:12, :PRE_PEOPLE_OBS_DIM])
    np.testing.assert_array_equal(back.next_obs[:12, PRE_PEOPLE_OBS_DIM:], 0.0)
    _fill(back, 3, rng)  # and it takes today's observations
    assert len(back) == 15
    ReplayBuffer(20, 100).save(tmp_path / "odd.npz")
    with pytest.raises(ValueError, match="odd.npz.*100 entries"):
        ReplayBuffer.load(tmp_path / "odd.npz")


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


@pytest.mark.parametrize("agent_cls", ["td3", "ddpg", "vector"])
def test_updates_change_weights_and_return_metrics(agent_cls):
    torch.manual_seed(0)
    rng = np.random.default_rng(0)
    net = NetworkConfig(hidden=(32, 32), scan_features=8)
    agent = TD3({"td3": TD3Config(network=net, actor_update_every=2),
                 "ddpg": ddpg_config(network=net),
                 "vector": TD3Config(network=net, actor_update_every=2, critic="vector")
                 }[agent_cls])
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


def test_ddpg_is_td3_with_one_critic_no_smoothing_no_delays():
    cfg = ddpg_config(network=NetworkConfig(hidden=(16,), scan_features=4), lr_actor=1e-3)
    assert (cfg.n_critics, cfg.target_noise, cfg.actor_update_every, cfg.actor_target_every,
            cfg.critic_target_every, cfg.lr_actor) == (1, 0.0, 1, 1, 1, 1e-3)
    agent = TD3(cfg)
    assert agent.critic(torch.zeros(4, OBS_DIM), torch.zeros(4, 2)).shape == (1, 4)
    metrics = agent.update(_batch(np.random.default_rng(1)))
    assert "actor_loss" in metrics  # the actor steps after every critic step


def test_vector_critic_target_takes_the_twin_with_the_smaller_scalarised_value():
    torch.manual_seed(0)
    cfg = TD3Config(network=NetworkConfig(hidden=(8,), scan_features=4), critic="vector",
                    target_noise=0.0, gamma=0.5)
    agent = TD3(cfg)
    batch = _batch(np.random.default_rng(2))
    next_q = agent.critic_target(batch.next_obs, agent.actor_target(batch.next_obs))
    assert next_q.shape == (2, 64, 3)
    scal = (next_q * batch.pref).sum(-1)
    expected = torch.where((scal[0] <= scal[1]).unsqueeze(-1), next_q[0], next_q[1])
    expected = batch.vector_reward + 0.5 * (1 - batch.done).unsqueeze(-1) * expected
    torch.testing.assert_close(agent._target(batch), expected)
    # the scalarised batch reward is w . r of the same samples
    torch.testing.assert_close(batch.reward, (batch.vector_reward * batch.pref).sum(-1))


def test_td3_config_rejects_unknown_critic_and_zero_periods():
    with pytest.raises(ValueError, match="critic must be one of"):
        TD3Config(critic="distributional")
    with pytest.raises(ValueError, match="actor_update_every must be at least 1"):
        TD3Config(actor_update_every=0)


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
