/* Webots' controller API for aislebench: the basic types every <webots/...> header uses
 * (WbDeviceTag, WbJointType, the opaque references of the refused Supervisor API). */
#ifndef WB_TYPES_H
#define WB_TYPES_H

#include <stdbool.h>

#ifdef __cplusplus
extern "C" {
#endif

/* A device of the robot: its index in the episode's device table plus one; 0 is no device. */
typedef unsigned short WbDeviceTag;

typedef enum { WB_ROTATIONAL = 0, WB_LINEAR } WbJointType;

/* Only the refused Supervisor API (supervisor.h) names these. */
typedef struct WbNodeStructPrivate *WbNodeRef;
typedef struct WbFieldStructPrivate *WbFieldRef;

#ifdef __cplusplus
}
#endif

#endif /* WB_TYPES_H */
