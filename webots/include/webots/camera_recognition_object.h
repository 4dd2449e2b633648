/* Webots' controller API for aislebench: one object a camera's Recognition node sees. */
#ifndef WB_CAMERA_RECOGNITION_OBJECT_H
#define WB_CAMERA_RECOGNITION_OBJECT_H

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
  int id;
  double position[3];    /* m, camera frame */
  double orientation[4]; /* axis-angle, camera frame */
  double size[2];        /* m */
  int position_on_image[2];
  int size_on_image[2];
  int number_of_colors;
  double *colors; /* number_of_colors RGB triplets */
  char *model;
} WbCameraRecognitionObject;

#ifdef __cplusplus
}
#endif

#endif /* WB_CAMERA_RECOGNITION_OBJECT_H */
