#include "cameras/camera.h"

namespace entropic {

CameraRegistry& camera_registry() {
  static CameraRegistry registry("camera");
  return registry;
}

std::vector<ParamSpec> shutter_param_specs() {
  return {{"shutteropen", "float", "0", "ignored: entropic renders no motion blur"},
          {"shutterclose", "float", "1", "ignored: entropic renders no motion blur"}};
}

void read_shutter_params(const ParamDict& params) {
  struct Shutter {
    const char* name;
    float default_value;
  };
  for (Shutter s : {Shutter{"shutteropen", 0}, Shutter{"shutterclose", 1}}) {
    if (const Parameter* p = params.find(s.name)) {
      params.get_float(s.name, s.default_value);  // validates the type and marks it used
      warn(p->loc, "'{}' is ignored: entropic renders no motion blur", s.name);
    }
  }
}

}  // namespace entropic
