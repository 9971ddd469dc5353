#include "cameras/camera.h"

namespace entropic {

CameraRegistry& camera_registry() {
  static CameraRegistry registry("camera");
  return registry;
}

std::vector<ParamSpec> shutter_param_specs() {
  return {{"shutteropen", "float", "0", "time the shutter opens (motion blur)"},
          {"shutterclose", "float", "1", "time the shutter closes"}};
}

Shutter read_shutter_params(const ParamDict& params) {
  Shutter s{params.get_float("shutteropen", 0), params.get_float("shutterclose", 1)};
  if (s.close < s.open)
    throw_error(params.find("shutterclose")->loc,
                "\"shutterclose\" ({}) is before \"shutteropen\" ({})", s.close, s.open);
  return s;
}

}  // namespace entropic
