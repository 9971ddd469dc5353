#include "mgf/mgf_view.h"

#include <algorithm>
#include <cmath>
#include <deque>

namespace entropic {

namespace {

// A box of cells around the scene's bounds, one spare cell on every side so that the outside
// is connected around the scene.
class Grid {
 public:
  explicit Grid(const Bounds3& bounds) {
    Vec3 d = bounds.diagonal();
    cell_ = std::max({d.x, d.y, d.z}) / kCells;
    if (!(cell_ > 0)) cell_ = 1;
    for (int a = 0; a < 3; ++a) {
      size_[a] = int(std::ceil(d[a] / cell_)) + 3;
      origin_[a] = bounds.min[a] - cell_;
    }
    state_.assign(size_t(size_[0]) * size_[1] * size_[2], kEmpty);
  }

  enum State : unsigned char { kEmpty, kSurface, kOutside, kEnclosed };

  // Marks the cells a triangle passes through, sampled at a third of a cell.
  void rasterise(const Point3& a, const Point3& b, const Point3& c) {
    float longest = std::max({distance(a, b), distance(b, c), distance(c, a)});
    int n = std::max(1, int(std::ceil(longest / (cell_ / 3))));
    for (int i = 0; i <= n; ++i)
      for (int j = 0; i + j <= n; ++j)
        state_[index_of(a + (b - a) * (float(i) / n) + (c - a) * (float(j) / n))] = kSurface;
  }

  // Every empty cell the outside reaches through face neighbours becomes kOutside, the rest
  // kEnclosed.
  void classify() {
    std::deque<size_t> queue{0};  // a corner cell, which no geometry reaches
    state_[0] = kOutside;
    flood(queue, kEmpty, kOutside);
    for (auto& s : state_)
      if (s == kEmpty) s = kEnclosed;
  }

  // The centre of the enclosed cell farthest (in cells, through face neighbours) from the
  // surfaces within the largest connected enclosed region; nullopt if there is none.
  std::optional<Point3> deepest_enclosed_point() {
    std::vector<int> region(state_.size(), -1);
    std::vector<size_t> region_size;
    for (size_t i = 0; i < state_.size(); ++i) {
      if (state_[i] != kEnclosed || region[i] >= 0) continue;
      int id = int(region_size.size());
      region[i] = id;
      size_t count = 0;
      for (std::deque<size_t> queue{i}; !queue.empty(); queue.pop_front(), ++count)
        for_each_neighbour(queue.front(), [&](size_t k) {
          if (state_[k] == kEnclosed && region[k] < 0) region[k] = id, queue.push_back(k);
        });
      region_size.push_back(count);
    }
    if (region_size.empty()) return std::nullopt;
    int largest = int(std::max_element(region_size.begin(), region_size.end()) - region_size.begin());
    // Distances grow from the region's border inwards.
    std::vector<int> depth(state_.size(), -1);
    std::deque<size_t> queue;
    for (size_t i = 0; i < state_.size(); ++i) {
      if (region[i] != largest) continue;
      bool border = false;
      for_each_neighbour(i, [&](size_t k) { border |= region[k] != largest; });
      if (border) depth[i] = 0, queue.push_back(i);
    }
    size_t deepest = queue.front();
    for (; !queue.empty(); queue.pop_front()) {
      size_t i = queue.front();
      if (depth[i] > depth[deepest]) deepest = i;
      for_each_neighbour(i, [&](size_t k) {
        if (region[k] == largest && depth[k] < 0) depth[k] = depth[i] + 1, queue.push_back(k);
      });
    }
    return centre_of(deepest);
  }

 private:
  static constexpr float kCells = 48;

  size_t index(int x, int y, int z) const {
    return (size_t(z) * size_[1] + size_t(y)) * size_[0] + size_t(x);
  }
  size_t index_of(const Point3& p) const {
    int c[3];
    for (int a = 0; a < 3; ++a) c[a] = std::clamp(int((p[a] - origin_[a]) / cell_), 0, size_[a] - 1);
    return index(c[0], c[1], c[2]);
  }
  Point3 centre_of(size_t i) const {
    size_t x = i % size_t(size_[0]), y = i / size_t(size_[0]) % size_t(size_[1]),
           z = i / (size_t(size_[0]) * size_t(size_[1]));
    return Point3(origin_[0] + (float(x) + 0.5f) * cell_, origin_[1] + (float(y) + 0.5f) * cell_,
                  origin_[2] + (float(z) + 0.5f) * cell_);
  }
  // Calls f with each of the (up to six) face neighbours of cell i.
  template <typename F>
  void for_each_neighbour(size_t i, F&& f) const {
    int c[3] = {int(i % size_t(size_[0])), int(i / size_t(size_[0]) % size_t(size_[1])),
                int(i / (size_t(size_[0]) * size_t(size_[1])))};
    for (int a = 0; a < 3; ++a)
      for (int step : {-1, 1}) {
        int d[3] = {c[0], c[1], c[2]};
        d[a] += step;
        if (d[a] >= 0 && d[a] < size_[a]) f(index(d[0], d[1], d[2]));
      }
  }
  void flood(std::deque<size_t>& queue, State from, State to) {
    for (; !queue.empty(); queue.pop_front())
      for_each_neighbour(queue.front(), [&](size_t k) {
        if (state_[k] == from) state_[k] = to, queue.push_back(k);
      });
  }

  float cell_;
  int size_[3];
  float origin_[3];
  std::vector<State> state_;
};

}  // namespace

std::optional<ImportOptions::LookAt> enclosed_mgf_view(const MgfScene& scene) {
  if (scene.bounds.empty()) return std::nullopt;
  Grid grid(scene.bounds);
  for (const MgfMesh& mesh : scene.meshes)
    for (size_t i = 0; i < mesh.indices.size(); i += 3)
      grid.rasterise(mesh.p[size_t(mesh.indices[i])], mesh.p[size_t(mesh.indices[i + 1])],
                     mesh.p[size_t(mesh.indices[i + 2])]);
  grid.classify();
  std::optional<Point3> eye = grid.deepest_enclosed_point();
  if (!eye) return std::nullopt;
  // Horizontal even in a tall scene: looking straight up or down along MGF's up shows little.
  Vec3 d = scene.bounds.diagonal();
  int axis = d.x >= d.y ? 0 : 1;
  const Bounds3& b = scene.bounds;
  Vec3 direction;
  direction[axis] = b.max[axis] - (*eye)[axis] >= (*eye)[axis] - b.min[axis] ? 1.0f : -1.0f;
  return ImportOptions::LookAt{*eye, *eye + direction, Vec3(0, 0, 1)};
}

ImportOptions::LookAt outside_mgf_view(const Bounds3& bounds, float fov) {
  Point3 c;
  float r;
  bounds.bounding_sphere(&c, &r);
  if (bounds.empty()) c = Point3(), r = 1;
  float distance = std::max(r, 1e-3f) / std::sin(radians(fov / 2)) * 1.05f;
  return {c + normalize(Vec3(1, -2, 1)) * distance, c, Vec3(0, 0, 1)};
}

ImportOptions::LookAt default_mgf_view(const MgfScene& scene, float fov) {
  if (auto inside = enclosed_mgf_view(scene)) return *inside;
  return outside_mgf_view(scene.bounds, fov);
}

}  // namespace entropic
