// Software rasterisation of a scene into an Image: a gridded floor plane at z = 0 and shapes
// (spheres, capsules, boxes) tessellated into triangles, z-buffered, with flat lambert shading.
#pragma once

#include <vector>

#include "engine/model.hpp"
#include "viz/camera.hpp"
#include "viz/image.hpp"

namespace mpyr::viz {

struct Shape {
  engine::GeomType type = engine::GeomType::Sphere;
  V3 size;     // sphere (r), capsule (r, half length along local z), box (half sizes)
  Pose pose;   // world
  Rgb color{200, 200, 200};
  bool ghost = false;  // blended over what is drawn, writes no depth
};

struct FloorStyle {
  Rgb floor{196, 196, 188}, line{128, 128, 124}, sky{226, 233, 241};
  double line_spacing = 1.0;  // m between grid lines
  double line_width = 0.03;   // m
  double far = 40.0;          // m; farther floor is drawn as sky so the horizon stays clean
  double line_far = 14.0;     // m; no grid lines beyond
};

// Fills every pixel: the floor where the pixel's ray hits z = 0 within `far`, the sky elsewhere.
void draw_floor(Image& image, const Camera& camera, const FloorStyle& style);
void draw_shape(Image& image, const Camera& camera, const Shape& shape);
// World-space triangles of a shape's surface (three vertices each), as draw_shape rasterises them.
std::vector<V3> tessellate(const Shape& shape);
// Box-filters an image by an integer factor (supersampling); depth is dropped.
Image downsample(const Image& image, int factor);

}  // namespace mpyr::viz
