#include "cmd/import_options.h"

#include "mgf/mgf_reader.h"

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
                      "MGF scenes: facets per quarter circle of curved primitives (default 5)")
      ->check(CLI::Range(1, kMaxMgfDivisions));
  command->add_flag("--mgf-strict", options.strict,
                    "MGF scenes: unknown entities and impossible colours are errors (default: "
                    "a warning, as the reference parser and RenderPark)");
  command->add_flag("--onesided", options.onesided,
                    "MGF scenes: every surface is invisible from its back, as in RenderPark, so "
                    "that a camera outside a room sees in through its walls");
}

}  // namespace entropic
