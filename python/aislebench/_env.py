"""aislebench.Env: one episode at a time, stepped by a learning loop, with Gymnasium's
signature (no Gymnasium needed):

    env = aislebench.Env("reference-waypoints")
    obs, info = env.reset(episode=3)
    obs, reward, terminated, truncated, info = env.step(np.array([2.0, 2.0]))

Each step's action is the two wheel speed set-points (rad/s, within the robot's limit). The
agent is either
  agent="program" (default): the robot's whole software (program.name = env_agent). The action
    holds for one control step; the observation is what the robot senses: wheel encoder angles,
    compass heading, the newest lidar sweep, the agent's own dead-reckoned pose, the time.
  agent="controller": the built-in stack's controller (control.controller = env_agent): the
    stack keeps its mission, planner, stops and arm, and asks the agent whenever it follows its
    route; the observation is the controller's input (pose belief, route segment, measured
    wheel speeds, stop flag, whether the route moved on to a new segment, control step).
The episode runs in the same loop as a batch's; `reset(episode=k)` plays episode k (its world
and noise are the batch's episode k, seeded from the scenario's seed), and the last step's info
carries the episode's CSV row. `reset(seed=k)`, Gymnasium's spelling, is the same call: it names
the episode index, not a random seed.

Reward, from the simulator's truth:
    10 x (blocks dropped in the basket) - 1 x (new base collisions) - 0.01 x (simulated seconds)
per step as a program agent; as a controller agent each step gets -0.01 x its control step and
the last step the rest (the blocks, the collisions and the time the stack spent without asking
the agent), so an episode's rewards add up to the same function of its row.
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

    def __init__(self, scenario: Any = "reference-waypoints", set: Any = None, *, config: int = 0,
                 seed: Optional[int] = None, plugins: Sequence[Any] = (), agent: str = "program"):
        if agent not in ("program", "controller"):
            raise ValueError("agent is 'program' or 'controller'")
        self.agent = agent
        registry = _scenario.make_registry([os.fspath(p) for p in plugins], [])
        sets = list(_scenario._set_text(set))
        sets.append(("program.name" if agent == "program" else "control.controller") +
                    "=env_agent")
        self._stepper = _core.Stepper(registry, os.fspath(scenario), sets, seed)
        self._config = config
        self._next_episode = 0
        self._running = False
        limits = self._stepper.limits(config)
        self.limits = limits
        speed = limits["max_wheel_speed_rad_s"]
        self.action_space = Box(-speed, speed, (2,))
        if agent == "controller":
            self.observation_space = Dict({
                "pose": Box(-math.inf, math.inf, (3,)),  # belief: x_m, y_m, yaw_rad (odometry)
                "segment": Box(-math.inf, math.inf, (4,)),  # from x_m, y_m to x_m, y_m
                "measured_rad_s": Box(-math.inf, math.inf, (2,)),  # wheel speeds, encoders
                "stop_at_target": Box(0.0, 1.0, (1,)),
                "new_segment": Box(0.0, 1.0, (1,)),  # 1: the route moved on since the last step
                "dt_s": Box(0.0, math.inf, (1,)),
            })
            return
        self.observation_space = Dict({
            "t_s": Box(0.0, limits["max_time_s"], (1,)),
            "wheel_angles_rad": Box(-math.inf, math.inf, (2,)),
            "compass_yaw_rad": Box(-math.pi, math.pi, (1,)),
            "lidar_ranges_m": Box(0.0, math.inf, (limits["lidar_rays"],)),
            "odometry": Box(-math.inf, math.inf, (3,)),  # x_m, y_m, yaw_rad from the start
        })

    def _observation(self):
        o = self._stepper.observation()
        if self.agent == "controller":
            return {"pose": o["pose"], "segment": o["segment"],
                    "measured_rad_s": o["measured_rad_s"],
                    "stop_at_target": np.array([1.0 if o["stop_at_target"] else 0.0]),
                    "new_segment": np.array([1.0 if o["new_segment"] else 0.0]),
                    "dt_s": np.array([o["dt_s"]])}
        rays = self.limits["lidar_rays"]
        ranges = o["lidar_ranges_m"]
        if len(ranges) != rays:  # no sweep yet
            ranges = np.full(rays, math.inf)
        return {"t_s": np.array([o["t_s"]]), "wheel_angles_rad": o["wheel_angles_rad"],
                "compass_yaw_rad": np.array([o["compass_yaw_rad"]]), "lidar_ranges_m": ranges,
                "odometry": o["odometry"]}

    def _counts(self, held_s: float = 0.0):
        """(blocks in the basket, base collisions, time) now. A controller agent sees no truth
        until the end: its time is that of the control steps it was asked for."""
        if self.agent == "controller":
            return 0, 0, self._last[2] + held_s
        blocks, collisions = self._stepper.truth()
        return blocks, collisions, float(self._stepper.observation()["t_s"])

    def reset(self, *, episode: Optional[int] = None, seed: Optional[int] = None,
              options: Optional[dict] = None):
        """episode = the episode index to play (its world, noise and row are the batch's);
        without one, the episode after the last. seed is Gymnasium's name for the same argument
        (an episode index too). options={"config": i} picks a configuration."""
        if episode is not None and seed is not None and int(episode) != int(seed):
            raise ValueError("reset(episode=..., seed=...) name two different episodes; "
                             "seed is another name for episode")
        if options and "config" in options:
            self._config = int(options["config"])
        if seed is not None:
            episode = seed
        if episode is not None:
            self._next_episode = int(episode)
        self.episode = self._next_episode
        self._next_episode += 1
        self._running = self._stepper.reset(self._config, self.episode)
        if not self._running:
            raise RuntimeError("the episode ended before its first step: " +
                               str(self._row()["message"]))
        self._last = (0, 0, 0.0)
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
        # A controller agent's action holds for the control step it was asked for.
        held_s = (float(self._stepper.observation()["dt_s"]) if self.agent == "controller"
                  else 0.0)
        self._running = self._stepper.step(left, right)
        blocks0, collisions0, t0 = self._last
        if self._running:
            now = self._counts(held_s)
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
