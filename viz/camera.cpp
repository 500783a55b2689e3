// Projection of the pinhole camera; the renderer and the geometry tests share it so a test's
// prediction and a drawn pixel come from the same formula.
#include "viz/camera.hpp"

#include <numbers>

namespace mpyr::viz {

constexpr double kNearPlane = 0.05;  // m

double Camera::focal_px() const {
  return 0.5 * height / std::tan(0.5 * fov_y_deg * std::numbers::pi / 180.0);
}

V3 Camera::to_camera(V3 world) const {
  const V3 d = world - eye;
  return {dot(d, right()), dot(d, up()), dot(d, forward())};
}

Projected Camera::project_camera(V3 c) const {
  const double f = focal_px();
  return {0.5 * width + f * c.x / c.z, 0.5 * height - f * c.y / c.z, c.z};
}

std::optional<Projected> Camera::project(V3 world) const {
  const V3 c = to_camera(world);
  if (c.z < kNearPlane) return std::nullopt;
  return project_camera(c);
}

V3 Camera::ray(double x, double y) const {
  const double f = focal_px();
  return normalized(forward() + ((x - 0.5 * width) / f) * right() + ((0.5 * height - y) / f) * up());
}

Camera orbit_camera(V3 target, double distance, double azimuth_deg, double elevation_deg, int width, int height) {
  const double az = azimuth_deg * std::numbers::pi / 180.0, el = elevation_deg * std::numbers::pi / 180.0;
  Camera camera;
  camera.target = target;
  camera.eye = target + distance * V3{std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)};
  camera.width = width;
  camera.height = height;
  return camera;
}

}  // namespace mpyr::viz
