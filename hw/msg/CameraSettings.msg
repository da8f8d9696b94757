# A camera's resolution, frame rate and controls.
int32 width
int32 height
float32 fps
CameraControl[] controls
