// Viewing conditions -> image size, and the fixed list of views framed on an object's bounding sphere.
//
// Image size: a display gives pixels per degree at the centre of the screen, the ColorVideoVDP way:
// ppd = 1 / (2 atan(pitch / (2 distance))) in degrees, pitch = display width / horizontal pixels
// (standard_fhd: 24-inch 16:9 1920x1080 at 0.6 m -> 37.84 px/deg). The object spans the given visual
// angle, so its bounding sphere is `visual_angle * ppd` pixels across, and the square image adds
// `margin` of that diameter on every side.
//
// Camera: perspective, square, with the eye where the bounding sphere subtends the visual angle
// (distance r / sin(angle / 2)); the field of view adds the margin to the sphere's silhouette
// (tan(fov / 2) = tan(angle / 2) (1 + 2 margin)), which makes it, to within a fraction of a degree,
// the image's own visual angle on the display: the perspective a viewer at that distance would see.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace jt::render {

struct Display {
  std::string name;
  double diagonal_inches = 24;
  int width_px = 1920, height_px = 1080;
  double distance_m = 0.6;
  double width_m() const;
  double pixels_per_degree() const;
};
// "standard_fhd" (24-inch 1920x1080 at 0.6 m, ColorVideoVDP's standard display) and "standard_4k"
// (30-inch 3840x2160 at 0.6 m). Throws std::invalid_argument naming the display when unknown.
Display display_by_name(const std::string& name);

struct ViewingCondition {
  // 22 degrees: what the ColorVideoVDP reference renders span on standard_fhd
  // (../shared/reference/cvvdp/README.md), the images its calibration was checked on.
  double visual_angle_deg = 22;
  Display display = display_by_name("standard_fhd");
  double margin = 0.05;  // of the object's diameter, on each side
  // The side of the square image in pixels (at least 8).
  int image_side() const;
};

struct Camera {
  Eigen::Vector3d eye = Eigen::Vector3d::Zero();
  Eigen::Vector3d forward = -Eigen::Vector3d::UnitZ(), right = Eigen::Vector3d::UnitX(),
                  up = Eigen::Vector3d::UnitY();
  double tan_half_x = 0.2, tan_half_y = 0.2;  // image half-extent on the plane at distance 1
  int width = 256, height = 256;
  double azimuth_deg = 0, elevation_deg = 0;
};

// The documented list of view directions (glTF's +Y up; azimuth about +Y from +Z towards +X, i.e.
// azimuth 0 looks at the object's front, which glTF puts on +Z; elevation up from the horizon):
//   0-3: azimuth 0, 90, 180, 270 at elevation 0;  4: from above (elevation 90);  5: from below (-90);
//   6-9: azimuth 45, 135, 225, 315 at elevation 30;  10-13: the same azimuths at elevation -30.
struct ViewDirection {
  double azimuth_deg, elevation_deg;
};
const std::vector<ViewDirection>& view_directions();
constexpr int kDefaultViews = 6;

// Camera for one direction, framed on the sphere (center, radius) of the ORIGINAL object, so that a
// candidate rendered with it is seen from exactly the same place.
Camera frame_camera(const Eigen::Vector3d& center, double radius, const ViewDirection& dir,
                    const ViewingCondition& viewing);
// The first `n` (1..view_directions().size()) views. Throws std::invalid_argument on another n.
std::vector<Camera> frame_views(const Eigen::Vector3d& center, double radius, int n,
                                const ViewingCondition& viewing);

}  // namespace jt::render
