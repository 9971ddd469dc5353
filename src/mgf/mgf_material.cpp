#include "mgf/mgf_material.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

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

Parameter string_param(const std::string& name, const std::string& v, const FileLoc& loc) {
  return Parameter{ParamType::String, name, {}, {v}, {}, loc, false};
}

}  // namespace

double thin_dielectric_eta(double slab) {
  double root = std::sqrt(slab / (2 - slab));
  return (1 + root) / (1 - root);
}

namespace {

// What a mapping could not keep: approximations to name in the material's warning, and
// whether a colour left the gamut (one warning for the whole scene).
struct Notes {
  std::vector<std::string> text;
  bool out_of_gamut = false;
  void push_back(std::string note) { text.push_back(std::move(note)); }
};

// A reflectance colour as linear sRGB at luminance `coefficient`, scaled down (keeping its
// hue) when a channel would exceed 1: saturated MGF colours can lie outside sRGB's gamut.
RGB reflectance(const MgfColor& color, double coefficient, Notes& notes) {
  RGB c = mgf_color_to_rgb(color, coefficient);
  float top = std::max({c.r, c.g, c.b});
  if (top <= 1) return c;
  notes.out_of_gamut = true;
  return c / top;
}

// A thin slab's tint: the colour with its largest channel at 1. A tint at luminance 1 would
// need a channel above 1 for any colour but grey, so the most transmissive channel passes
// what the grey slab passes and the luminous transmittance becomes ts times the tint's Y.
RGB tint(const MgfColor& color) {
  RGB c = mgf_color_to_rgb(color, 1);
  return c / std::max({c.r, c.g, c.b});
}

struct Mapping {
  std::string type;
  std::vector<Parameter> params;
};

Mapping opaque_material(const MgfMaterial& m, Notes& notes, const FileLoc& loc) {
  if (m.rs > 0 && (m.ni > 0 || m.rd <= 0))
    return {"conductor",
            {rgb_param("reflectance", reflectance(m.rs_color, m.rs, notes), loc),
             float_param("roughness", m.rs_alpha, loc), bool_param("remaproughness", false, loc)}};
  if (m.rs > 0) {
    double base = std::min(1.0, m.rd / (1 - std::min(m.rs, 0.999)));
    return {"coateddiffuse",
            {rgb_param("reflectance", reflectance(m.rd_color, base, notes), loc),
             float_param("roughness", m.rs_alpha, loc), bool_param("remaproughness", false, loc)}};
  }
  return {"diffuse", {rgb_param("reflectance", reflectance(m.rd_color, m.rd, notes), loc)}};
}

// S of the thin mapping: the specular share p's reflection and transmission.
Mapping specular_part(const MgfMaterial& m, double p, Notes& notes,
                      const FileLoc& loc) {
  if (m.ts <= 0)
    return {"conductor",
            {rgb_param("reflectance", reflectance(m.rs_color, 1, notes), loc),
             float_param("roughness", m.rs_alpha, loc), bool_param("remaproughness", false, loc)}};
  if (m.ts_alpha > 0 || m.rs_alpha > 0)
    notes.push_back("thindielectric is smooth: the specular roughness is dropped");
  Mapping slab{"thindielectric", {float_param("eta", thin_dielectric_eta(m.rs / p), loc)}};
  // Tints only where MGF gives a colour, so that grey panes stay pbrt-v4 files.
  if (m.rs > 0 && !(m.rs_color == MgfColor{}))
    slab.params.push_back(rgb_param("reflectance", tint(m.rs_color), loc));
  if (!(m.ts_color == MgfColor{}))
    slab.params.push_back(rgb_param("transmittance", tint(m.ts_color), loc));
  return slab;
}

// D of the thin mapping: the diffuse share 1 - p, scaled up to carry all of rd and td.
Mapping diffuse_part(const MgfMaterial& m, double p, Notes& notes,
                     const FileLoc& loc) {
  double share = 1 - p;
  RGB r = reflectance(m.rd_color, m.rd / share, notes);
  if (m.td <= 0) return {"diffuse", {rgb_param("reflectance", r, loc)}};
  return {"diffusetransmission",
          {rgb_param("reflectance", r, loc),
           rgb_param("transmittance", reflectance(m.td_color, m.td / share, notes), loc)}};
}

MappedMaterial mapped(Mapping mapping, const FileLoc& loc) {
  MappedMaterial out;
  out.type = std::move(mapping.type);
  out.params = ParamDict(std::move(mapping.params), loc);
  return out;
}

}  // namespace

MappedMaterial map_mgf_material(const MgfMaterial& m, const std::string& name, const FileLoc& loc) {
  Notes notes;
  MappedMaterial out;
  if (m.ts <= 0 && m.td <= 0) {
    out = mapped(opaque_material(m, notes, loc), loc);
  } else if (m.ts > 0 && m.sides == 1 && m.nr != 1) {
    out = mapped({"dielectric",
                  {float_param("eta", m.nr, loc), float_param("roughness", m.ts_alpha, loc),
                   bool_param("remaproughness", false, loc)}},
                 loc);
    notes.push_back("a dielectric interface carries no transmittance colour or absorption");
  } else {
    // RenderPark rescales materials that scatter more than everything; so does this.
    double total = m.rd + m.td + m.rs + m.ts;
    MgfMaterial scaled = m;
    if (total > 1) {
      scaled.rd /= total, scaled.td /= total, scaled.rs /= total, scaled.ts /= total;
      notes.push_back(fmt::format("rd + td + rs + ts = {:.3g} is more than 1: scaled down", total));
    }
    double p = scaled.rs + scaled.ts;
    bool diffuse = scaled.rd > 0 || scaled.td > 0 || p < 1;
    if (p <= 0) {
      out = mapped(diffuse_part(scaled, 0, notes, loc), loc);
    } else if (!diffuse) {
      out = mapped(specular_part(scaled, p, notes, loc), loc);
    } else {
      Mapping s = specular_part(scaled, p, notes, loc), d = diffuse_part(scaled, p, notes, loc);
      std::string sname = name + "-specular", dname = name + "-diffuse";
      auto part = [&](Mapping&& part_mapping, const std::string& part_name) {
        part_mapping.params.push_back(string_param("type", part_mapping.type, loc));
        return MappedMaterial::Part{part_name, ParamDict(std::move(part_mapping.params), loc)};
      };
      out.parts.push_back(part(std::move(d), dname));
      out.parts.push_back(part(std::move(s), sname));
      out.type = "mix";
      out.params = ParamDict({Parameter{ParamType::String, "materials", {}, {dname, sname}, {}, loc, false},
                              float_param("amount", p, loc)},
                             loc);
    }
  }
  out.notes = std::move(notes.text);
  out.out_of_gamut = notes.out_of_gamut;
  return out;
}

std::optional<ParamDict> map_mgf_emission(const MgfMaterial& m, const FileLoc& loc) {
  if (!(m.ed > 0)) return std::nullopt;
  RGB L = mgf_color_to_rgb(m.ed_color, m.ed / (kPi * kMgfLuminousEfficacy));
  return ParamDict({rgb_param("L", L, loc), bool_param("twosided", m.sides == 2, loc)}, loc);
}

}  // namespace entropic
