/* Webots' controller API for aislebench: the compass's north vector in the device's frame
 * (NaN before the first sample). */
#ifndef WB_COMPASS_H
#define WB_COMPASS_H

#include <webots/types.h>

#ifdef __cplusplus
extern "C" {
#endif

void wb_compass_enable(WbDeviceTag tag, int sampling_period);
void wb_compass_disable(WbDeviceTag tag);
int wb_compass_get_sampling_period(WbDeviceTag tag);
const double *wb_compass_get_values(WbDeviceTag tag);

#ifdef __cplusplus
}
#endif

#endif /* WB_COMPASS_H */
