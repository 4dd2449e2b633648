"""aislebench.Env: one episode at a time, stepped by a learning loop, with Gymnasium's
signature (no Gymnasium needed):

    env = aislebench.Env("seed-waypoints")
    obs, info = env.reset(seed=3)
    obs, reward, terminated, truncated, info = env.step(np.array([2.0, 2.0]))

The agent is the robot's whole software (program.name = env_agent): each step's action is the
two wheel speed set-points (rad/s, within the robot's limit), held for one control step. The
observation is what the robot senses: wheel encoder angles, compass heading, the newest lidar
sweep, the agent's own dead-reckoned pose, and the simulated time. The episode runs in the same
loop as a batch's; `reset(seed=k)` plays episode k (its world and noise are the batch's
episode k), and the last step's info carries the episode's CSV row.

Reward per step, from the simulator's truth over that step:
    10 x (blocks dropped in the basket) - 1 x (new base collisions) - 0.01 x (simulated seconds)
terminated: the episode ended by itself (an error included, info["status"] says); truncated:
its time limit (sim.max_time_s) ended it.
"""
from __future__ import annotations

import math
import os
from typing import Any, Optional, Sequence

import numpy as np

import _aislebench as _core

from . import _scenario
from ._results import RunResult
from ._spaces import Box, Dict

BLOCK_REWARD = 10.0
COLLISION_PENALTY = 1.0
TIME_PENALTY_PER_S = 0.01


class Env:
    metadata = {"render_modes": []}
    render_mode = None

    def __init__(self, scenario: Any = "seed-waypoints", set: Any = None, *, config: int = 0,
                 seed: Optional[int] = None, plugins: Sequence[Any] = ()):
        registry = _scenario.make_registry([os.fspath(p) for p in plugins], [])
        self._stepper = _core.Stepper(registry, os.fspath(scenario),
                                      list(_scenario._set_text(set)), seed)
        self._config = config
        self._next_episode = 0
        self._running = False
        limits = self._stepper.limits(config)
        self.limits = limits
        speed = limits["max_wheel_speed_rad_s"]
        self.action_space = Box(-speed, speed, (2,))
        self.observation_space = Dict({
            "t_s": Box(0.0, limits["max_time_s"], (1,)),
            "wheel_angles_rad": Box(-math.inf, math.inf, (2,)),
            "compass_yaw_rad": Box(-math.pi, math.pi, (1,)),
            "lidar_ranges_m": Box(0.0, math.inf, (limits["lidar_rays"],)),
            "odometry": Box(-math.inf, math.inf, (3,)),  # x_m, y_m, yaw_rad from the start
        })

    def _observation(self):
        o = self._stepper.observation()
        rays = self.limits["lidar_rays"]
        ranges = o["lidar_ranges_m"]
        if len(ranges) != rays:  # no sweep yet
            ranges = np.full(rays, math.inf)
        return {"t_s": np.array([o["t_s"]]), "wheel_angles_rad": o["wheel_angles_rad"],
                "compass_yaw_rad": np.array([o["compass_yaw_rad"]]), "lidar_ranges_m": ranges,
                "odometry": o["odometry"]}

    def _counts(self):
        blocks, collisions = self._stepper.truth()
        return blocks, collisions, float(self._stepper.observation()["t_s"])

    def reset(self, *, seed: Optional[int] = None, options: Optional[dict] = None):
        """seed = the episode index to play (its world, noise and row are the batch's); without
        one, the episode after the last. options={"config": i} picks a configuration."""
        if options and "config" in options:
            self._config = int(options["config"])
        if seed is not None:
            self._next_episode = int(seed)
        self.episode = self._next_episode
        self._next_episode += 1
        self._running = self._stepper.reset(self._config, self.episode)
        if not self._running:
            raise RuntimeError("the episode ended before its first step: " +
                               str(self._row()["message"]))
        self._last = self._counts()
        return self._observation(), {"episode": self.episode, "t_s": self._last[2]}

    def _row(self) -> dict:
        loaded = self._stepper.loaded
        return RunResult(loaded.csv([self._stepper.row()]), None, loaded, loaded.swept_keys,
                         [self._stepper.row()]).rows[0]

    def step(self, action):
        if not self._running:
            raise RuntimeError("step() after the episode ended: call reset()")
        left, right = (float(a) for a in np.asarray(action, dtype=np.float64).reshape(2))
        self._running = self._stepper.step(left, right)
        blocks0, collisions0, t0 = self._last
        if self._running:
            now = self._counts()
            info = {"episode": self.episode, "t_s": now[2], "blocks_in_basket": now[0],
                    "collisions": now[1]}
            terminated = truncated = False
        else:  # the episode's row holds the final counts
            row = self._row()
            now = (row["blocks_collected"], row["collisions"], row["sim_time_s"])
            info = {"episode": self.episode, "t_s": now[2], "blocks_in_basket": now[0],
                    "collisions": now[1], "status": row["status"], "row": row}
            truncated = row["status"] == "timeout"
            terminated = not truncated
        reward = (BLOCK_REWARD * (now[0] - blocks0) - COLLISION_PENALTY * (now[1] - collisions0)
                  - TIME_PENALTY_PER_S * (now[2] - t0))
        self._last = now
        return self._observation(), float(reward), terminated, truncated, info

    def close(self):
        self._stepper = None
