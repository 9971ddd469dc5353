#include "scene/embree_device.h"

#include <fmt/format.h>

#include <stdexcept>

namespace entropic {

RTCDevice new_embree_device() {
  RTCDevice device = rtcNewDevice(nullptr);
  if (!device)
    throw std::runtime_error(fmt::format("cannot create the Embree device (error {})",
                                         int(rtcGetDeviceError(nullptr))));
  return device;
}

}  // namespace entropic
