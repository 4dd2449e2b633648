/* Webots' controller API for aislebench: the Supervisor API exists only to be refused. A robot's
 * software may not read the simulator's truth: each function ends the episode with
 * "the robot's software may not read the simulator's truth (Supervisor refused)". */
#ifndef WB_SUPERVISOR_H
#define WB_SUPERVISOR_H

#include <webots/robot.h>
#include <webots/types.h>

#ifdef __cplusplus
extern "C" {
#endif

WbNodeRef wb_supervisor_node_get_root(void);
WbNodeRef wb_supervisor_node_get_self(void);
WbNodeRef wb_supervisor_node_get_from_def(const char *def);
WbNodeRef wb_supervisor_node_get_from_id(int id);
WbFieldRef wb_supervisor_node_get_field(WbNodeRef node, const char *field_name);
const double *wb_supervisor_node_get_position(WbNodeRef node);
const double *wb_supervisor_node_get_orientation(WbNodeRef node);
const double *wb_supervisor_node_get_velocity(WbNodeRef node);
const double *wb_supervisor_field_get_sf_vec3f(WbFieldRef field);
const double *wb_supervisor_field_get_sf_rotation(WbFieldRef field);
void wb_supervisor_field_set_sf_vec3f(WbFieldRef field, const double values[3]);
void wb_supervisor_field_set_sf_rotation(WbFieldRef field, const double values[4]);
void wb_supervisor_simulation_reset(void);
void wb_supervisor_simulation_quit(int status);
void wb_supervisor_world_reload(void);

#ifdef __cplusplus
}
#endif

#endif /* WB_SUPERVISOR_H */
