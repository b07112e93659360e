#include "render/camera.h"

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>

namespace jt::render {
namespace {
constexpr double kPi = 3.14159265358979323846;
double rad(double deg) { return deg * kPi / 180.0; }
}  // namespace

double Display::width_m() const {
  const double w = width_px, h = height_px;
  return diagonal_inches * 0.0254 * w / std::sqrt(w * w + h * h);
}

double Display::pixels_per_degree() const {
  const double pitch = width_m() / width_px;
  return 1.0 / (2.0 * std::atan(0.5 * pitch / distance_m) * 180.0 / kPi);
}

Display display_by_name(const std::string& name) {
  if (name == "standard_fhd") return Display{name, 24, 1920, 1080, 0.6};
  if (name == "standard_4k") return Display{name, 30, 3840, 2160, 0.6};
  throw std::invalid_argument("unknown display '" + name + "' (known: standard_fhd, standard_4k)");
}

int ViewingCondition::image_side() const {
  const double diameter = visual_angle_deg * display.pixels_per_degree();
  const double side = std::ceil(diameter * (1.0 + 2.0 * margin));
  if (!std::isfinite(side) || side > 16384) throw std::invalid_argument("render: image would be too large");
  return std::max(8, int(side));
}

const std::vector<ViewDirection>& view_directions() {
  static const std::vector<ViewDirection> dirs = {
      {0, 0},    {90, 0},   {180, 0},  {270, 0},  {0, 90},    {0, -90},   {45, 30},
      {135, 30}, {225, 30}, {315, 30}, {45, -30}, {135, -30}, {225, -30}, {315, -30},
  };
  return dirs;
}

Camera frame_camera(const Eigen::Vector3d& center, double radius, const ViewDirection& dir,
                    const ViewingCondition& viewing) {
  if (!(radius > 0) || !std::isfinite(radius))
    throw std::invalid_argument("render: the object has no extent");
  Camera cam;
  cam.azimuth_deg = dir.azimuth_deg;
  cam.elevation_deg = dir.elevation_deg;
  cam.width = cam.height = viewing.image_side();
  const double az = rad(dir.azimuth_deg), el = rad(dir.elevation_deg);
  const Eigen::Vector3d to_eye(std::sin(az) * std::cos(el), std::sin(el), std::cos(az) * std::cos(el));
  const double half_angle = rad(viewing.visual_angle_deg) / 2;
  cam.eye = center + to_eye * (radius / std::sin(half_angle));
  cam.forward = -to_eye;
  // Straight above or below, world up is along the view: the image's up is then the direction the
  // azimuth-0 view looks along (-Z) from above and +Z from below, so the object's front is at the
  // bottom of the top view and at the top of the bottom view.
  Eigen::Vector3d world_up = Eigen::Vector3d::UnitY();
  if (std::abs(dir.elevation_deg) >= 89.999)
    world_up = Eigen::Vector3d(0, 0, dir.elevation_deg > 0 ? -1.0 : 1.0);
  // Rounding: sin/cos of 90 degrees are not exact, so the basis is orthonormalised explicitly.
  cam.right = cam.forward.cross(world_up).normalized();
  cam.up = cam.right.cross(cam.forward).normalized();
  // The sphere's silhouette is a circle of tangent radius tan(half_angle); it must take
  // 1 / (1 + 2 margin) of the image.
  cam.tan_half_x = cam.tan_half_y = std::tan(half_angle) * (1.0 + 2.0 * viewing.margin);
  return cam;
}

std::vector<Camera> frame_views(const Eigen::Vector3d& center, double radius, int n,
                                const ViewingCondition& viewing) {
  const std::vector<ViewDirection>& dirs = view_directions();
  if (n < 1 || std::size_t(n) > dirs.size())
    throw std::invalid_argument("render: views must be 1.." + std::to_string(dirs.size()) + ", not " +
                                std::to_string(n));
  std::vector<Camera> out;
  for (int k = 0; k < n; ++k) out.push_back(frame_camera(center, radius, dirs[std::size_t(k)], viewing));
  return out;
}

}  // namespace jt::render
