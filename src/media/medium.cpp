#include "media/medium.h"

namespace entropic {

MediumRegistry& medium_registry() {
  static MediumRegistry registry("medium");
  return registry;
}

}  // namespace entropic
