/* Webots' controller API for aislebench: the robot (init, the lockstep step, time, name, custom
 * data, device look-up). wb_robot_step returns 0, or -1 once the episode is over. */
#ifndef WB_ROBOT_H
#define WB_ROBOT_H

#include <webots/device.h>
#include <webots/nodes.h>
#include <webots/types.h>

#ifdef __cplusplus
extern "C" {
#endif

void wb_robot_init(void);
void wb_robot_cleanup(void);
int wb_robot_step(int duration);           /* ms */
double wb_robot_get_time(void);            /* s */
double wb_robot_get_basic_time_step(void); /* ms */
const char *wb_robot_get_name(void);
const char *wb_robot_get_model(void);
const char *wb_robot_get_custom_data(void);
void wb_robot_set_custom_data(const char *data);
bool wb_robot_get_supervisor(void);
WbDeviceTag wb_robot_get_device(const char *name);
int wb_robot_get_number_of_devices(void);
WbDeviceTag wb_robot_get_device_by_index(int index);

#ifdef __cplusplus
}
#endif

#endif /* WB_ROBOT_H */
