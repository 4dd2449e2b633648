// Breadcrumbs for user components: in an isolated worker every component a plugin or a Python
// file registered is made and called through a thin wrapper that labels the call in the
// worker's breadcrumb page first ("controller 'my_pid'", "Python controller 'x'"), so a crash
// inside it is named in the row. Built-in components are left as they are (their calls cost
// nothing extra and a crash in them is the episode's own), but for the Webots program, whose
// episodes run the user's controller.
#pragma once

#include <string>

#include "batch/plugins/breadcrumbs.hpp"
#include "robot/api/components.hpp"

namespace ab {

// Wraps the factory of every entry whose origin is not "built-in", and of the built-in "webots"
// program, which runs the user's controller ("Webots controller 'NAME.py'"). `crumbs` must
// outlive every component made from `components`.
void labelUserComponents(Components& components, Breadcrumbs& crumbs);

// "controller 'my_pid'", or "Python controller 'x'" for an entry a .py file registered.
std::string componentLabel(const std::string& kind, const std::string& name,
                           const std::string& origin);

}  // namespace ab
