// Webots' Supervisor API, refused: a robot's software may not read the simulator's truth, so
// each wb_supervisor_* function ends the episode with that message.
#include "webots/supervisor.h"

#include "webots/controller/client.hpp"

namespace {

[[noreturn]] void refuse() {
  abwb::fail("the robot's software may not read the simulator's truth (Supervisor refused)");
}

}  // namespace

extern "C" {

WbNodeRef wb_supervisor_node_get_root(void) { refuse(); }
WbNodeRef wb_supervisor_node_get_self(void) { refuse(); }
WbNodeRef wb_supervisor_node_get_from_def(const char*) { refuse(); }
WbNodeRef wb_supervisor_node_get_from_id(int) { refuse(); }
WbFieldRef wb_supervisor_node_get_field(WbNodeRef, const char*) { refuse(); }
const double* wb_supervisor_node_get_position(WbNodeRef) { refuse(); }
const double* wb_supervisor_node_get_orientation(WbNodeRef) { refuse(); }
const double* wb_supervisor_node_get_velocity(WbNodeRef) { refuse(); }
const double* wb_supervisor_field_get_sf_vec3f(WbFieldRef) { refuse(); }
const double* wb_supervisor_field_get_sf_rotation(WbFieldRef) { refuse(); }
void wb_supervisor_field_set_sf_vec3f(WbFieldRef, const double[3]) { refuse(); }
void wb_supervisor_field_set_sf_rotation(WbFieldRef, const double[4]) { refuse(); }
void wb_supervisor_simulation_reset(void) { refuse(); }
void wb_supervisor_simulation_quit(int) { refuse(); }
void wb_supervisor_world_reload(void) { refuse(); }

// The Python and C++ bindings' Supervisor() constructors call this.
void abwb_supervisor_refuse(void) { refuse(); }

}  // extern "C"
