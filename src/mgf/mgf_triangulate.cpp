#include "mgf/mgf_triangulate.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace entropic {

namespace {

struct P2 {
  double x, y;
};

// Twice the signed area of oab; exact up to one rounding for float input, so its sign can be
// trusted (the differences and products of floats fit a double).
double cross2(const P2& o, const P2& a, const P2& b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

double cross2(const P2& u, const P2& v) { return u.x * v.y - u.y * v.x; }

P2 minus(const P2& a, const P2& b) { return {a.x - b.x, a.y - b.y}; }

bool same(const P2& a, const P2& b) { return a.x == b.x && a.y == b.y; }

// Projects the points on the plane most nearly perpendicular to `n`, counter-clockwise when
// seen from the side `n` points to.
std::vector<P2> project(std::span<const Point3> points, const Vec3& n) {
  int axis = 2;
  if (std::abs(n.x) >= std::abs(n.y) && std::abs(n.x) >= std::abs(n.z)) axis = 0;
  else if (std::abs(n.y) >= std::abs(n.z)) axis = 1;
  int u = (axis + 1) % 3, v = (axis + 2) % 3;
  double sign = n[axis] < 0 ? -1 : 1;
  std::vector<P2> out(points.size());
  for (size_t i = 0; i < points.size(); ++i) out[i] = {sign * points[i][u], points[i][v]};
  return out;
}

// Whether direction d leaves the corner strictly into the angle swept counter-clockwise from
// `from` to `to` (both directions out of the corner); `convex` says the angle is below 180°.
bool in_angle(const P2& from, const P2& to, const P2& d, bool convex) {
  if (convex) return cross2(from, d) > 0 && cross2(d, to) > 0;
  return cross2(from, d) > 0 || cross2(d, to) > 0;
}

// Ear clipping of a counter-clockwise loop that may touch itself where holes are bridged (the
// bridge's two ends appear twice). A ring of loop positions is clipped one ear at a time,
// walking on from the last ear, so a simple polygon of n vertices gives n - 2 triangles.
class EarClipper {
 public:
  EarClipper(const std::vector<P2>& p, std::vector<int> loop)
      : p_(p), vertex_(std::move(loop)), next_(vertex_.size()), prev_(vertex_.size()) {
    size_t n = vertex_.size();
    for (size_t i = 0; i < n; ++i) next_[i] = int((i + 1) % n), prev_[i] = int((i + n - 1) % n);
  }

  std::vector<IndexTriangle> run() {
    std::vector<IndexTriangle> out;
    size_t left = vertex_.size();
    int at = 0;
    size_t misses = 0;  // ear tests failed since the last clip
    while (left > 3) {
      if (is_ear(at)) {
        int before = prev_[at];
        clip(at, out);
        --left, misses = 0;
        at = before;  // the vertex before may have become an ear
      } else if (++misses > left) {
        // No ear (only for input that is not simple, or rounding): clip the most convex
        // vertex so that the loop still shrinks, or stop if nothing has area left.
        int best = most_convex(at);
        if (turn(best) <= 0) return out;
        at = prev_[best];
        clip(best, out);
        --left, misses = 0;
      } else {
        at = next_[at];
      }
    }
    if (turn(at) > 0) out.push_back({vertex_[prev_[at]], vertex_[at], vertex_[next_[at]]});
    return out;
  }

 private:
  const P2& point(int node) const { return p_[vertex_[node]]; }
  double turn(int node) const { return cross2(point(prev_[node]), point(node), point(next_[node])); }

  void clip(int node, std::vector<IndexTriangle>& out) {
    out.push_back({vertex_[prev_[node]], vertex_[node], vertex_[next_[node]]});
    next_[prev_[node]] = next_[node];
    prev_[next_[node]] = prev_[node];
  }

  int most_convex(int start) const {
    int best = start;
    for (int k = next_[start]; k != start; k = next_[k])
      if (turn(k) > turn(best)) best = k;
    return best;
  }

  // The corner `node`, with its neighbours at corners `from` and `to` of the triangle, is
  // entered by an edge of node `q` that sits on the same point (a bridge's other copy).
  bool edge_enters(int q, const P2& corner, const P2& from, const P2& to) const {
    P2 a = minus(from, corner), b = minus(to, corner);
    return in_angle(a, b, minus(point(prev_[q]), corner), true) ||
           in_angle(a, b, minus(point(next_[q]), corner), true);
  }

  // A convex vertex whose triangle holds no other vertex of the ring. In a simple polygon no
  // edge can then cross the triangle: it would have to cross the diagonal twice.
  bool is_ear(int b) const {
    if (turn(b) <= 0) return false;
    int a = prev_[b], c = next_[b];
    const P2 &pa = point(a), &pb = point(b), &pc = point(c);
    double x0 = std::min({pa.x, pb.x, pc.x}), x1 = std::max({pa.x, pb.x, pc.x});
    double y0 = std::min({pa.y, pb.y, pc.y}), y1 = std::max({pa.y, pb.y, pc.y});
    for (int q = next_[c]; q != a; q = next_[q]) {
      const P2& pq = point(q);
      if (pq.x < x0 || pq.x > x1 || pq.y < y0 || pq.y > y1) continue;
      bool blocked;
      if (same(pq, pa)) blocked = edge_enters(q, pa, pb, pc);
      else if (same(pq, pb)) blocked = edge_enters(q, pb, pc, pa);
      else if (same(pq, pc)) blocked = edge_enters(q, pc, pa, pb);
      else blocked = cross2(pa, pb, pq) >= 0 && cross2(pb, pc, pq) >= 0 && cross2(pc, pa, pq) >= 0;
      if (blocked) return false;
    }
    return true;
  }

  const std::vector<P2>& p_;
  std::vector<int> vertex_;  // ring node -> point index
  std::vector<int> next_, prev_;
};

double signed_area(const std::vector<P2>& p2, std::span<const int> loop) {
  double a = 0;
  for (size_t i = 0; i < loop.size(); ++i)
    a += cross2({0, 0}, p2[loop[i]], p2[loop[(i + 1) % loop.size()]]);
  return a / 2;
}

// True if the open segment ab meets segment cd: a proper crossing, or c lying inside ab.
bool segment_hits(const P2& a, const P2& b, const P2& c, const P2& d) {
  double d1 = cross2(a, b, c), d2 = cross2(a, b, d), d3 = cross2(c, d, a), d4 = cross2(c, d, b);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0)))
    return true;
  if (d1 != 0 || same(c, a) || same(c, b)) return false;
  double t = (c.x - a.x) * (b.x - a.x) + (c.y - a.y) * (b.y - a.y);
  double len2 = (b.x - a.x) * (b.x - a.x) + (b.y - a.y) * (b.y - a.y);
  return t > 0 && t < len2;
}

bool loop_blocks(const std::vector<P2>& p2, std::span<const int> loop, const P2& a, const P2& b) {
  for (size_t i = 0; i < loop.size(); ++i)
    if (segment_hits(a, b, p2[loop[i]], p2[loop[(i + 1) % loop.size()]])) return true;
  return false;
}

// Whether the segment from loop position i towards `target` starts inside the polygon: into
// the interior angle at that vertex (which tells apart the copies of a bridged vertex).
bool enters_interior(const std::vector<P2>& p2, std::span<const int> loop, size_t i,
                     const P2& target) {
  size_t n = loop.size();
  const P2 &v = p2[loop[i]], &prev = p2[loop[(i + n - 1) % n]], &next = p2[loop[(i + 1) % n]];
  return in_angle(minus(next, v), minus(prev, v), minus(target, v), cross2(prev, v, next) > 0);
}

}  // namespace

Vec3 polygon_normal(std::span<const Point3> points, std::span<const int> loop) {
  Vec3 n;
  for (size_t i = 0; i < loop.size(); ++i) {
    const Point3& p = points[loop[i]];
    const Point3& q = points[loop[(i + 1) % loop.size()]];
    n += Vec3((p.y - q.y) * (p.z + q.z), (p.z - q.z) * (p.x + q.x), (p.x - q.x) * (p.y + q.y));
  }
  return n;
}

std::vector<IndexTriangle> triangulate_polygon(std::span<const Point3> points,
                                               std::span<const int> loop) {
  if (loop.size() < 3) return {};
  Vec3 n = polygon_normal(points, loop);
  if (length_squared(n) == 0) return {};
  if (loop.size() == 3) return {{loop[0], loop[1], loop[2]}};
  return EarClipper(project(points, n), std::vector<int>(loop.begin(), loop.end())).run();
}

std::vector<IndexTriangle> triangulate_with_holes(std::span<const Point3> points,
                                                  std::span<const int> outer,
                                                  std::span<const std::vector<int>> holes) {
  Vec3 n = polygon_normal(points, outer);
  if (length_squared(n) == 0) return {};
  std::vector<P2> p2 = project(points, n);
  std::vector<int> merged(outer.begin(), outer.end());
  if (signed_area(p2, merged) < 0) std::reverse(merged.begin(), merged.end());
  std::vector<std::vector<int>> pending(holes.begin(), holes.end());
  for (auto& h : pending)
    if (signed_area(p2, h) > 0) std::reverse(h.begin(), h.end());  // holes run clockwise
  // Bridge the holes with the rightmost vertices first (Eberly): their bridges cannot cross
  // holes joined later.
  auto rightmost = [&](const std::vector<int>& h) {
    return size_t(std::max_element(h.begin(), h.end(),
                                   [&](int a, int b) { return p2[a].x < p2[b].x; }) -
                  h.begin());
  };
  std::sort(pending.begin(), pending.end(), [&](const auto& a, const auto& b) {
    return p2[a[rightmost(a)]].x > p2[b[rightmost(b)]].x;
  });
  for (size_t hi = 0; hi < pending.size(); ++hi) {
    const std::vector<int>& hole = pending[hi];
    size_t start = rightmost(hole);
    const P2& h = p2[hole[start]];
    // The nearest vertex that sees h; candidates in order of distance.
    std::vector<size_t> order(merged.size());
    std::iota(order.begin(), order.end(), size_t(0));
    auto distance = [&](size_t i) {
      const P2& v = p2[merged[i]];
      return (v.x - h.x) * (v.x - h.x) + (v.y - h.y) * (v.y - h.y);
    };
    std::stable_sort(order.begin(), order.end(),
                     [&](size_t a, size_t b) { return distance(a) < distance(b); });
    size_t best = 0;  // with no visible vertex (invalid input) bridge anyway
    for (size_t i : order) {
      const P2& v = p2[merged[i]];
      bool blocked = !enters_interior(p2, merged, i, h) || loop_blocks(p2, merged, h, v) ||
                     loop_blocks(p2, hole, h, v);
      for (size_t k = hi + 1; k < pending.size() && !blocked; ++k)
        blocked = loop_blocks(p2, pending[k], h, v);
      if (!blocked) {
        best = i;
        break;
      }
    }
    // ... v, h_s, h_s+1, ..., h_s, v ...: the bridge is walked both ways.
    std::vector<int> splice;
    for (size_t k = 0; k <= hole.size(); ++k) splice.push_back(hole[(start + k) % hole.size()]);
    splice.push_back(merged[best]);
    merged.insert(merged.begin() + long(best) + 1, splice.begin(), splice.end());
  }
  return EarClipper(p2, std::move(merged)).run();
}

}  // namespace entropic
