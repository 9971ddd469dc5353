#include "mgf/mgf_transform.h"

#include "mgf/mgf_numbers.h"

namespace entropic {

namespace {

// t^k by squaring: `-i N` costs log N products.
Transform power(Transform t, int k) {
  Transform r;
  for (; k > 0; k /= 2, t = t * t)
    if (k % 2) r = t * r;
  return r;
}

}  // namespace

bool MgfTransformSpec::has_arrays() const {
  for (const auto& g : groups)
    if (g.array) return true;
  return false;
}

double MgfTransformSpec::instance_count() const {
  double n = 1;
  for (const auto& g : groups)
    if (g.array) n *= g.count;
  return n;
}

MgfInstances::MgfInstances(const MgfTransformSpec& spec)
    : spec_(spec), index_(spec.groups.size(), 0) {
  for (const auto& g : spec.groups) {
    done_ |= g.array && g.count == 0;
    power_.push_back(g.array ? Transform() : power(g.transform, g.count));
  }
  compose();
}

void MgfInstances::compose() {
  current_ = Transform();
  for (const Transform& p : power_) current_ = p * current_;  // later groups act after
}

void MgfInstances::next() {
  size_t g = spec_.groups.size();
  while (g-- > 0) {
    const MgfTransformGroup& group = spec_.groups[g];
    if (!group.array) continue;
    if (++index_[g] < group.count) {
      power_[g] = group.transform * power_[g];
      compose();
      return;
    }
    index_[g] = 0;
    power_[g] = Transform();
  }
  done_ = true;
}

MgfTransformSpec parse_mgf_transform(std::span<const std::string> words, const FileLoc& loc) {
  MgfTransformSpec spec;
  spec.groups.emplace_back();
  size_t i = 0;
  auto number = [&](const char* option) -> double {
    if (i >= words.size()) throw_error(loc, "'xf': option {} is missing an argument", option);
    return parse_mgf_real(words[i++], "xf", loc);
  };
  auto then = [&](const Transform& t) {
    auto& g = spec.groups.back();
    g.transform = t * g.transform;
  };
  while (i < words.size()) {
    const std::string& o = words[i++];
    if (o == "-t") {
      double x = number("-t"), y = number("-t"), z = number("-t");
      then(Transform::translate(Vec3(float(x), float(y), float(z))));
    } else if (o == "-rx" || o == "-ry" || o == "-rz") {
      float deg = float(number(o.c_str()));
      Vec3 axis(o == "-rx", o == "-ry", o == "-rz");
      then(Transform::rotate(deg, axis));
    } else if (o == "-s") {
      float s = float(number("-s"));
      if (s == 0) throw_error(loc, "'xf': scale factor -s must not be 0");
      then(Transform::scale(s, s, s));
    } else if (o == "-mx") {
      then(Transform::scale(-1, 1, 1));
    } else if (o == "-my") {
      then(Transform::scale(1, -1, 1));
    } else if (o == "-mz") {
      then(Transform::scale(1, 1, -1));
    } else if (o == "-i" || o == "-a") {
      if (i >= words.size()) throw_error(loc, "'xf': option {} is missing a count", o);
      int n = parse_mgf_integer(words[i++], "xf", loc);
      if (n < 0) throw_error(loc, "'xf': count {} {} must not be negative", o, n);
      MgfTransformGroup g;
      g.count = n;
      g.array = o == "-a";
      spec.groups.push_back(g);
    } else {
      throw_error(loc, "'xf': unknown transform option '{}'", o);
    }
  }
  return spec;
}

}  // namespace entropic
