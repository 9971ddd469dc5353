#include "cmd/import_options.h"

namespace entropic {

void add_import_options(CLI::App* command, ImportOptions& options) {
  command
      ->add_option_function<std::vector<float>>(
          "--lookat",
          [&options](const std::vector<float>& l) {
            options.look_at = ImportOptions::LookAt{
                Point3(l[0], l[1], l[2]), Point3(l[3], l[4], l[5]), Vec3(l[6], l[7], l[8])};
          },
          "MGF scenes: camera eye, look-at point and up vector (9 numbers; default: the whole "
          "bounding box from the front right, above)")
      ->expected(9);
  command->add_option("--fov", options.fov,
                      "MGF scenes: the camera's field of view in degrees (default 45)");
  command->add_option("--mgf-divisions", options.curve_divisions,
                      "MGF scenes: facets per quarter circle of curved primitives (default 5)");
}

}  // namespace entropic
