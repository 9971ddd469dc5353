#include "mgf/mgf_material.h"

#include "core/math.h"

namespace entropic {

namespace {

Parameter rgb_param(const std::string& name, const RGB& c, const FileLoc& loc) {
  return Parameter{ParamType::RGB, name, {c.r, c.g, c.b}, {}, {}, loc, false};
}

Parameter float_param(const std::string& name, double v, const FileLoc& loc) {
  return Parameter{ParamType::Float, name, {v}, {}, {}, loc, false};
}

Parameter bool_param(const std::string& name, bool v, const FileLoc& loc) {
  return Parameter{ParamType::Bool, name, {}, {}, {v}, loc, false};
}

}  // namespace

MappedMaterial map_mgf_material(const MgfMaterial& m, const FileLoc& loc) {
  MappedMaterial out;
  std::vector<Parameter> params;
  if (m.ts > 0) {
    out.type = "dielectric";
    params.push_back(float_param("eta", m.nr, loc));
    params.push_back(float_param("roughness", m.ts_alpha, loc));
    params.push_back(bool_param("remaproughness", false, loc));
    out.approximated = true;  // the transmittance's colour and magnitude, rd, td, rs
  } else if (m.rs > 0 && (m.ni > 0 || m.rd <= 0)) {
    out.type = "conductor";
    params.push_back(rgb_param("reflectance", mgf_color_to_rgb(m.rs_color, m.rs), loc));
    params.push_back(float_param("roughness", m.rs_alpha, loc));
    params.push_back(bool_param("remaproughness", false, loc));
    out.approximated = m.rd > 0 || m.td > 0;
  } else if (m.rs > 0) {
    out.type = "coateddiffuse";
    double base = std::min(1.0, m.rd / (1 - std::min(m.rs, 0.999)));
    params.push_back(rgb_param("reflectance", mgf_color_to_rgb(m.rd_color, base), loc));
    params.push_back(float_param("roughness", m.rs_alpha, loc));
    params.push_back(bool_param("remaproughness", false, loc));
    out.approximated = m.td > 0;
  } else {
    out.type = "diffuse";
    // Diffuse transmission is not rendered; its light is reflected instead, so the surface
    // keeps the MGF material's total diffuse albedo.
    RGB r = mgf_color_to_rgb(m.rd_color, m.rd);
    RGB t = mgf_color_to_rgb(m.td_color, m.td);
    params.push_back(rgb_param("reflectance", RGB(r.r + t.r, r.g + t.g, r.b + t.b), loc));
    out.approximated = m.td > 0;
  }
  out.params = ParamDict(std::move(params), loc);
  return out;
}

std::optional<ParamDict> map_mgf_emission(const MgfMaterial& m, const FileLoc& loc) {
  if (!(m.ed > 0)) return std::nullopt;
  RGB L = mgf_color_to_rgb(m.ed_color, m.ed / (kPi * kMgfLuminousEfficacy));
  return ParamDict({rgb_param("L", L, loc), bool_param("twosided", m.sides == 2, loc)}, loc);
}

}  // namespace entropic
