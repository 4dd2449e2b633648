"""A planner and a block detector written in Python, named in scenarios like the built-ins:
the built-in stack plans with the one and sees through the other."""
import numpy as np

import aislebench
from conftest import ROOT


class Straight(aislebench.Planner):
    """The straight segment from start to goal, whatever is in between."""

    def __init__(self, context):
        super().__init__()
        self.cspace = context.cspace
        assert self.cspace.dtype == np.uint8 and self.cspace.ndim == 2 and self.cspace.any()

    def plan(self, query):
        attempt = aislebench.PlanAttempt()
        attempt.solved = True
        attempt.status = "Exact solution"
        attempt.path_m = [query.start_m, query.goal_m]
        attempt.iterations = 1
        return attempt


def test_a_python_planner_plans_the_queries(tmp_path):
    scenario = tmp_path / "queries.yaml"
    scenario.write_text(f"base: {ROOT / 'scenarios' / 'planners.yaml'}\nmatrix: {{}}\n"
                        "mission: {queries: {count: 3}}\nplanner: {name: straight}\n")
    result = aislebench.run(str(scenario), episodes=1, jobs=1,
                            components={"straight": Straight})
    row = result[0]
    assert row["status"] == "ok", row["message"]
    assert row["plans"] == 3 and row["plan_failures"] == 0
    # No path is shorter than the straight one: at most the exact shortest path's length.
    assert row["path_ratio"] <= 1.0 + 1e-9 and row["planner_iterations"] == 3


class Yellow(aislebench.BlockDetector):
    """Every yellow pixel as one blob (numpy on the frame's H x W x 3 view); blind with
    params blind = 1."""

    def __init__(self, context):
        super().__init__()
        self.blind = context.params["blind"] == 1.0
        self.frames = 0

    def detect(self, frame):
        rgb = frame.rgb
        assert rgb.shape == (frame.height_px, frame.width_px, 3) and not rgb.flags.owndata
        r, g, b = (rgb[:, :, i].astype(np.int32) for i in range(3))
        rows, cols = np.nonzero((r > 150) & (g > 150) & (b < 100))
        if self.blind or len(rows) < 20:
            return []
        box = aislebench.PixelBox(int(cols.min()), int(rows.min()),
                                  int(cols.max() - cols.min() + 1),
                                  int(rows.max() - rows.min() + 1))
        return [aislebench.Blob(float(cols.mean() + 0.5), float(rows.mean() + 0.5), len(rows),
                                box)]


YELLOW = {"yellow": aislebench.Registration(
    "detector", "yellow", Yellow, [aislebench.Param("blind", 0.0, min=0.0, max=1.0)])}


def test_a_python_detector_is_what_the_vision_columns_score():
    sets = {"matrix": "{}", "perception.detector": "yellow"}
    seeing = aislebench.run("ci", episodes=1, jobs=1, set=sets, components=YELLOW)[0]
    blind = aislebench.run("ci", episodes=1, jobs=1, set={**sets, "perception.params.blind": 1},
                           components=YELLOW)[0]
    assert seeing["status"] == "ok" and blind["status"] == "ok", seeing["message"]
    assert seeing["detections_tp"] > 0
    assert blind["detections_tp"] == 0 and blind["blocks_mapped"] == 0
