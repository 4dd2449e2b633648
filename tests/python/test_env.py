"""aislebench.Env: Gymnasium's reset/step signature over one episode of the batch loop, its
spaces, the documented reward, determinism per seed, and the row at the end."""
import math

import numpy as np
import pytest

import aislebench


@pytest.fixture()
def env(short_waypoints):
    e = aislebench.Env(short_waypoints, set={"sim.max_time_s": 3})
    yield e
    e.close()


def play(env, episode, action, steps=None):
    obs, info = env.reset(episode=episode)
    trajectory = [obs]
    while True:
        obs, reward, terminated, truncated, info = env.step(action)
        trajectory.append(obs)
        if terminated or truncated or (steps is not None and len(trajectory) > steps):
            return trajectory, reward, terminated, truncated, info


def test_spaces_describe_what_reset_and_step_return(env):
    assert env.action_space.shape == (2,) and env.action_space.high[0] > 5.0
    obs, info = env.reset(episode=0)
    assert env.observation_space.contains(obs), obs
    assert info["episode"] == 0 and obs["t_s"][0] == 0.0
    obs, reward, terminated, truncated, info = env.step(env.action_space.high * 0.3)
    assert env.observation_space.contains(obs)
    assert obs["t_s"][0] > 0.0 and not (terminated or truncated)
    # Driving straight ahead: the time penalty only.
    assert reward == pytest.approx(-0.01 * obs["t_s"][0])


def test_the_time_limit_truncates_with_the_episode_row(env):
    trajectory, reward, terminated, truncated, info = play(env, 2, [2.0, 2.0])
    assert truncated and not terminated and info["status"] == "timeout"
    row = info["row"]
    assert row["episode"] == 2 and row["sim_time_s"] == pytest.approx(3.0, abs=0.04)
    assert trajectory[-1]["odometry"][0] > 0.2  # it drove forward
    with pytest.raises(RuntimeError, match="reset"):
        env.step([0.0, 0.0])


def test_an_episode_index_replays_its_episode_and_another_differs(env):
    first = play(env, 5, [1.0, 3.0], steps=60)[0]
    again = play(env, 5, [1.0, 3.0], steps=60)[0]
    other = play(env, 6, [1.0, 3.0], steps=60)[0]
    for key in ("wheel_angles_rad", "compass_yaw_rad", "lidar_ranges_m", "odometry"):
        assert all(np.array_equal(a[key], b[key]) for a, b in zip(first, again)), key
    # The wheels follow the same commands the same way in every episode (this scenario's encoders
    # are noise-free), and so does the odometry integrated from them; the noisy sensors differ.
    for key in ("compass_yaw_rad", "lidar_ranges_m"):
        assert any(not np.array_equal(a[key], b[key]) for a, b in zip(first, other)), key


def test_gymnasiums_seed_names_the_same_episode_index(env):
    by_episode = play(env, 3, [1.0, 3.0], steps=20)[0]
    obs, info = env.reset(seed=3)
    assert info["episode"] == 3
    for key in ("compass_yaw_rad", "lidar_ranges_m"):
        assert np.array_equal(obs[key], by_episode[0][key]), key
    with pytest.raises(ValueError, match="two different episodes"):
        env.reset(episode=3, seed=4)


def test_the_row_seed_is_the_batch_episode_seed(env, short_waypoints):
    info = play(env, 1, [0.0, 0.0])[4]
    batch = aislebench.run(short_waypoints, episodes=2, jobs=1, set={"sim.max_time_s": 3})
    assert info["row"]["seed"] == batch[1]["seed"]


def reference_bearing_policy():
    """The reference project's bearing controller with its matching fix, as a policy over the
    controller agent's observation (the reference scenario's settings). Written out here:
    importing examples/python/reference_bearing.py as a module would register its controller in
    this process for every later run."""
    def angle_check(a):
        a = math.remainder(a, 2.0 * math.pi)
        return a + 2.0 * math.pi if a <= -math.pi else a

    state = {"driving": False}

    def act(o):
        if o["new_segment"][0]:
            state["driving"] = False
        x, y, yaw = o["pose"]
        e = angle_check(math.atan2(o["segment"][3] - y, o["segment"][2] - x) - yaw)
        if abs(e) < 0.05:
            state["driving"] = True
        if abs(e) > 0.05:  # the scenario's bearing_retry_rad
            state["driving"] = False
        if not state["driving"]:
            return (-2.0, 2.0) if e > 0.0 else (2.0, -2.0)
        # The reference project's matching fix as its code committed it: the faster wheel is
        # sent the slower one's absolute measured speed + 0.1 while it lags by more than 0.1.
        left, right = o["measured_rad_s"]
        if left < right - 0.1:
            return (5.0, abs(left) + 0.1)
        if right < left - 0.1:
            return (abs(right) + 0.1, 5.0)
        return (5.0, 5.0)
    return act


def test_a_controller_agent_replays_the_batch_row(short_waypoints):
    env = aislebench.Env(short_waypoints, agent="controller")
    assert set(env.observation_space.spaces) >= {"pose", "segment", "measured_rad_s"}
    act = reference_bearing_policy()
    obs, info = env.reset(seed=1)
    total = 0.0
    while True:
        obs, reward, terminated, truncated, info = env.step(act(obs))
        total += reward
        if terminated or truncated:
            break
    assert terminated and info["status"] == "ok"
    row = info["row"]
    batch = aislebench.run(short_waypoints, episodes=2, jobs=1)[1]
    assert row.keys() == batch.keys()
    assert all(row[k] == batch[k] or (row[k] != row[k] and batch[k] != batch[k]) for k in row)
    assert total == pytest.approx(10 * row["blocks_collected"] - row["collisions"] -
                                  0.01 * row["sim_time_s"])
