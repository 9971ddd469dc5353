// pbrt-v4's "curve" shape: cubic or quadratic Bézier or B-spline curves, flat (facing the
// ray), ribbons (oriented by normals) or cylinders (round tubes), intersected by Embree's
// native curves. Every basis and degree is converted to cubic Bézier segments: a B-spline
// segment to its Bézier control points, a quadratic to a cubic by degree elevation, both
// exact. The width runs linearly from width0 to width1 along the whole curve, as in pbrt-v4
// (linear in each segment, which a Bézier radius reproduces exactly). pbrt-v4 intersects in
// object space; entropic places the curve in the world, with widths scaled by the transform's
// mean scale (exact for similarity transforms). "splitdepth" (pbrt-v4's recursion depth) has
// no use with Embree's intersector and is accepted and ignored.
#include <array>
#include <cmath>

#include "shapes/curve_geometry.h"

namespace entropic {

namespace {

using Control = std::array<Point3, 4>;

Point3 lerp3(float t, const Point3& a, const Point3& b) { return a * (1 - t) + b * t; }

// A quadratic Bézier segment raised to the cubic with the same curve.
Control elevate(const Point3& q0, const Point3& q1, const Point3& q2) {
  return {q0, lerp3(2.0f / 3, q0, q1), lerp3(2.0f / 3, q2, q1), q2};
}

// The segments' cubic Bézier control points.
std::vector<Control> bezier_segments(const std::vector<Point3>& P, const std::string& basis,
                                     int degree, const ParamDict& params) {
  const FileLoc& loc = params.find("P")->loc;
  std::vector<Control> out;
  const size_t n = P.size();
  if (basis == "bezier") {
    if (n < size_t(degree) + 1 || (n - 1) % degree != 0)
      throw_error(loc, "a degree-{} bezier curve needs {} k + 1 control points, not {}", degree,
                  degree, n);
    for (size_t i = 0; i + degree < n; i += degree)
      out.push_back(degree == 3 ? Control{P[i], P[i + 1], P[i + 2], P[i + 3]}
                                : elevate(P[i], P[i + 1], P[i + 2]));
  } else {
    if (n < size_t(degree) + 1)
      throw_error(loc, "a degree-{} bspline curve needs at least {} control points, not {}",
                  degree, degree + 1, n);
    for (size_t i = 0; i + degree < n; ++i) {
      const Point3* p = &P[i];
      if (degree == 3)  // the uniform cubic B-spline segment's Bézier points
        out.push_back({(p[0] + p[1] * 4 + p[2]) / 6, (p[1] * 2 + p[2]) / 3,
                       (p[1] + p[2] * 2) / 3, (p[1] + p[2] * 4 + p[3]) / 6});
      else
        out.push_back(elevate((p[0] + p[1]) / 2, p[1], (p[1] + p[2]) / 2));
    }
  }
  return out;
}

CurveSegments::Type read_type(const ParamDict& params) {
  std::string type = params.get_string("type", "flat");
  if (type == "flat") return CurveSegments::Type::Flat;
  if (type == "ribbon") return CurveSegments::Type::Ribbon;
  if (type == "cylinder") return CurveSegments::Type::Cylinder;
  throw_error(params.find("type")->loc, "unknown curve type '{}'; expected flat, ribbon or cylinder",
              type);
}

float mean_scale(const Transform& t) {
  const auto& m = t.matrix().m;
  double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
               m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
               m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  return float(std::cbrt(std::abs(det)));
}

std::vector<std::shared_ptr<Geometry>> create_curve(const ParamDict& params,
                                                    const ShapeContext& ctx) {
  std::vector<Point3> P = params.get_point3s("P");
  if (P.empty()) throw_error(params.loc(), "curve needs \"point3 P\"");
  std::string basis = params.get_string("basis", "bezier");
  if (basis != "bezier" && basis != "bspline")
    throw_error(params.find("basis")->loc, "unknown curve basis '{}'; expected bezier or bspline",
                basis);
  int degree = params.get_int("degree", 3);
  if (degree != 2 && degree != 3)
    throw_error(params.find("degree")->loc, "curve \"degree\" must be 2 or 3, not {}", degree);
  CurveSegments segments;
  segments.type = read_type(params);
  float width = params.get_float("width", 1);
  float width0 = params.has("width0") ? params.get_float("width0", 1) : width;
  float width1 = params.has("width1") ? params.get_float("width1", 1) : width;
  params.get_int("splitdepth", 3);
  std::vector<Normal3> N = params.get_normals("N");
  std::vector<Control> controls = bezier_segments(P, basis, degree, params);
  const size_t count = controls.size();
  if (segments.type == CurveSegments::Type::Ribbon) {
    if (N.size() != count + 1)
      throw_error(N.empty() ? params.loc() : params.find("N")->loc,
                  "a ribbon curve needs one normal \"N\" per segment end ({}), not {}", count + 1,
                  N.size());
  } else if (!N.empty()) {
    warn(params.find("N")->loc, "curve normals are only used by ribbon curves; ignored");
  }

  const Transform& t = ctx.object_to_world;
  const float scale = mean_scale(t);
  segments.reverse_orientation = ctx.reverse_orientation;
  for (size_t s = 0; s < count; ++s) {
    float u0 = float(s) / count, u1 = float(s + 1) / count;
    segments.first_vertex.push_back(unsigned(4 * s));
    segments.u_range.push_back(Point2(u0, u1));
    for (int j = 0; j < 4; ++j) {
      float u = u0 + (u1 - u0) * j / 3;  // linear widths have these Bézier radii
      float w = width0 + (width1 - width0) * u;
      segments.vertices.push_back({t.point(controls[s][j]), 0.5f * w * scale});
      if (segments.type == CurveSegments::Type::Ribbon) {
        Normal3 n = lerp3(j / 3.0f, normalize(N[s]), normalize(N[s + 1]));
        n = t.normal(n);
        segments.normals.push_back(length_squared(n) > 0 ? normalize(n) : n);
      }
    }
  }
  return {std::make_shared<CurveGeometry>(std::move(segments))};
}

const Registrar kRegistrar(
    shape_registry(),
    PluginInfo{"", "curve", "Bezier or B-spline curves: flat, ribbon or cylinder (hair, fur)",
               {{"P", "point3", "", "control points (required)"},
                {"basis", "string", "bezier", "bezier or bspline"},
                {"degree", "integer", "3", "2 or 3"},
                {"type", "string", "flat", "flat (facing the ray), ribbon (oriented by N) or cylinder"},
                {"width", "float", "1", "width along the whole curve"},
                {"width0", "float", "", "width at the start (default: width)"},
                {"width1", "float", "", "width at the end (default: width)"},
                {"N", "normal", "", "ribbons: a normal per segment end"},
                {"splitdepth", "integer", "3", "pbrt-v4's recursion depth: accepted, unused"}}},
    create_curve);

}  // namespace

}  // namespace entropic
