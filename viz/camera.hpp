// Pinhole camera looking from `eye` at `target` with z up, and its projection to pixels.
#pragma once

#include <optional>

#include "viz/vec.hpp"

namespace mpyr::viz {

struct Projected {
  double x, y;   // pixel coordinates, x right, y down, pixel centres at +0.5
  double depth;  // distance along the view axis (m), > 0 in front of the camera
};

struct Camera {
  V3 eye{3, -3, 1.5}, target{0, 0, 0.9};
  double fov_y_deg = 40.0;
  int width = 256, height = 320;  // the raster it projects into

  V3 forward() const { return normalized(target - eye); }
  V3 right() const { return normalized(cross(forward(), V3{0, 0, 1})); }
  V3 up() const { return cross(right(), forward()); }
  double focal_px() const;
  // Camera-space coordinates of a world point: (right, up, forward).
  V3 to_camera(V3 world) const;
  Projected project_camera(V3 camera_point) const;
  // std::nullopt behind the near plane.
  std::optional<Projected> project(V3 world) const;
  // World direction of the ray through pixel coordinates (x, y).
  V3 ray(double x, double y) const;
};

// A camera `distance` m from `target`, at azimuth `azimuth_deg` (0 = looking along -x from +x,
// counter-clockwise seen from above) and elevation `elevation_deg` above the horizontal.
Camera orbit_camera(V3 target, double distance, double azimuth_deg, double elevation_deg, int width, int height);

}  // namespace mpyr::viz
