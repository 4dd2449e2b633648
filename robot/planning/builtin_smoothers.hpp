// The built-in path smoothers as registry entries: "none", "shortcut", "bspline" and
// "goal_progress" (the methods of smoothing.hpp). The built-in stack's registry
// (robot/stack/builtin_components.cpp) takes them from here, and so does planPath without a
// smoother of its own.
#pragma once

#include "robot/api/components.hpp"

namespace ab {

void addBuiltinSmoothers(SmootherTable& table);

// The built-in smoothers only; made once, never changed.
const SmootherTable& builtinSmoothers();

}  // namespace ab
