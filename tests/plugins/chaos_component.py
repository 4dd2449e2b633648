"""A Python test component that crashes the interpreter: ``py_chaos`` is the original team's
bearing controller (examples/python/reference_bearing.py, the built-in ``bearing`` with
``control.velocity_matching: true`` byte for byte) until ``abort_after_s`` seconds of control
have passed, then calls ``os.abort()`` (-1, the default: never). scripts/chaos runs it in
isolated workers: each episode it kills is one error row naming it; without faults the CSV is
the built-in's.
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..",
                                "examples", "python"))
import aislebench  # noqa: E402
from reference_bearing import ReferenceBearing  # noqa: E402

__version__ = "1.0"


@aislebench.register("py_chaos", params=[aislebench.Param(
    "abort_after_s", default=-1.0, unit="s", min=-1.0,
    meaning="control time after which the controller calls os.abort() (-1: never)")],
    summary="the seed bearing controller, aborting the interpreter after abort_after_s (test)")
class Chaos(ReferenceBearing):
    def __init__(self, context):
        super().__init__(context)
        self.abort_after_s = context.params["abort_after_s"]
        self.t_s = 0.0

    def step(self, inp):
        self.t_s += inp.dt_s
        if 0.0 <= self.abort_after_s <= self.t_s:
            os.abort()
        return super().step(inp)
