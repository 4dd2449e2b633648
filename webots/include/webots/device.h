/* Webots' controller API for aislebench: what every device answers (its name, its node type). */
#ifndef WB_DEVICE_H
#define WB_DEVICE_H

#include <webots/nodes.h>
#include <webots/types.h>

#ifdef __cplusplus
extern "C" {
#endif

const char *wb_device_get_name(WbDeviceTag tag);
WbNodeType wb_device_get_node_type(WbDeviceTag tag);

#ifdef __cplusplus
}
#endif

#endif /* WB_DEVICE_H */
