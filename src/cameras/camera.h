// Cameras map film positions (raster coordinates, y down) and lens samples to world rays.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "core/interaction.h"
#include "core/registry.h"
#include "core/transform.h"

namespace entropic {

struct CameraSample {
  Point2 p_film;  // raster space: (0,0) top-left corner of the full image, pixel centres at +0.5
  Point2 p_lens;  // [0,1)^2
  float time = 0;  // [0,1): where in the shutter interval (sampled only for animated scenes)
};

class Camera {
 public:
  virtual ~Camera() = default;
  // The ray leaving the camera, with a unit direction; nullopt if the sample produces none.
  virtual std::optional<Ray> generate_ray(const CameraSample& sample) const = 0;
};

struct CameraContext {
  Transform camera_to_world;  // inverse of the CTM at the Camera directive
  Point2i film_resolution;    // full resolution, before any crop window
};

using CameraRegistry = Registry<std::shared_ptr<const Camera>, CameraContext>;
CameraRegistry& camera_registry();

// pbrt-v4's "shutteropen" and "shutterclose", which every camera takes. The camera plugins
// check them; the scene builder's MotionCamera (cameras/motion_camera.h) uses them.
struct Shutter {
  float open = 0, close = 1;
};
std::vector<ParamSpec> shutter_param_specs();
Shutter read_shutter_params(const ParamDict& params);

}  // namespace entropic
