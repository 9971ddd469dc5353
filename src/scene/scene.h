// A scene ready to render: every plugin created, geometry in Embree.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "cameras/camera.h"
#include "film/film.h"
#include "filters/filter.h"
#include "lights/light.h"
#include "materials/material.h"
#include "media/medium.h"
#include "samplers/sampler.h"
#include "scene/embree_scene.h"

namespace entropic {

class Integrator;

struct Scene {
  std::shared_ptr<const Camera> camera;
  std::shared_ptr<Film> film;
  std::shared_ptr<Sampler> sampler;
  std::shared_ptr<const Filter> filter;
  std::vector<std::shared_ptr<Light>> lights;     // every light, area lights included
  std::vector<const Light*> infinite_lights;      // those whose Le() rays see on escaping
  std::vector<std::shared_ptr<const Material>> materials;  // owners of what hits point to
  std::vector<std::shared_ptr<const Medium>> media;  // owners of what interfaces point to
  const Medium* camera_medium = nullptr;  // where camera rays start (null: vacuum)
  std::unique_ptr<EmbreeScene> geometry;
  // Something moves (a mesh or the camera): camera samples then take a time, one more
  // sampler dimension (static scenes keep their samples as they were).
  bool animated = false;

  std::optional<SurfaceInteraction> intersect(const Ray& ray) const { return geometry->intersect(ray); }
  bool occluded(const Ray& ray) const { return geometry->occluded(ray); }
  Bounds3 bounds() const { return geometry->bounds(); }
};

}  // namespace entropic
