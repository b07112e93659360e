// Display geometry and photometry as the reference's display model reads display_models.json.
#include <cmath>
#include <stdexcept>

#include "metric/cvvdp/cvvdp.h"
#include "metric/cvvdp/data_files.h"

namespace jt::metric::cvvdp {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kInchToMeter = 0.0254;

const nlohmann::json& models() {
  static const nlohmann::json json = detail::load_data_json("display_models.json");
  return json;
}

double number_or(const nlohmann::json& j, const char* key, double fallback) {
  return j.contains(key) ? j.at(key).get<double>() : fallback;
}

}  // namespace

std::vector<std::string> display_model_names() {
  std::vector<std::string> names;
  for (const auto& [key, value] : models().items()) names.push_back(key);
  return names;
}

DisplayModel display_model(const std::string& name) {
  const nlohmann::json& all = models();
  if (!all.contains(name)) {
    std::string known;
    for (const std::string& n : display_model_names()) known += (known.empty() ? "" : ", ") + n;
    throw std::runtime_error("unknown display model '" + name + "' (known: " + known + ")");
  }
  const nlohmann::json& m = all.at(name);
  DisplayModel d;
  d.name = name;
  d.full_name = m.value("name", name);
  if (!m.contains("resolution") || m.at("resolution").size() != 2)
    throw std::runtime_error("display model '" + name + "': no resolution");
  d.width_px = m.at("resolution")[0].get<int>();
  d.height_px = m.at("resolution")[1].get<int>();
  d.fixed_ppd = number_or(m, "pixels_per_degree", 0);
  d.fov_diagonal_deg = number_or(m, "fov_diagonal", 0);
  d.distance_m = m.contains("viewing_distance_meters") ? m.at("viewing_distance_meters").get<double>()
                 : m.contains("viewing_distance_inches")
                     ? m.at("viewing_distance_inches").get<double>() * kInchToMeter
                     : 0;
  d.diagonal_inches = m.contains("diagonal_size_meters")
                          ? m.at("diagonal_size_meters").get<double>() / kInchToMeter
                          : number_or(m, "diagonal_size_inches", 0);
  d.peak_luminance = m.at("max_luminance").get<double>();
  // Contrast is given either directly or through the black level; the reference assumes 500:1 when
  // neither is there.
  d.contrast = m.contains("min_luminance") ? d.peak_luminance / m.at("min_luminance").get<double>()
                                           : number_or(m, "contrast", 500);
  d.ambient_lux = number_or(m, "E_ambient", 0);
  d.reflectivity = number_or(m, "k_refl", 0.005);
  d.eotf = m.value("EOTF", std::string("sRGB"));
  return d;
}

double DisplayModel::reflected_light() const { return ambient_lux / kPi * reflectivity; }

double DisplayModel::pixels_per_degree() const {
  if (fixed_ppd > 0) return fixed_ppd;
  if (width_px <= 0 || height_px <= 0) throw std::runtime_error("display '" + name + "': no resolution");
  const double aspect = double(width_px) / height_px;
  double width_m = 0, distance = distance_m;
  if (diagonal_inches > 0) {
    const double height_mm = std::sqrt(std::pow(diagonal_inches * 25.4, 2) / (1 + aspect * aspect));
    width_m = aspect * height_mm / 1000;
  }
  if (fov_diagonal_deg > 0) {
    // A head-mounted display: the size follows from the field of view at a nominal distance.
    if (distance <= 0) distance = 3;
    const double distance_px = std::hypot(double(width_px), double(height_px)) /
                               (2.0 * std::tan(fov_diagonal_deg * 0.5 * kPi / 180));
    const double height_rad = std::atan(height_px / 2.0 / distance_px) * 2;
    width_m = 2 * std::tan(height_rad / 2) * distance * aspect;
  }
  if (width_m <= 0 || distance <= 0)
    throw std::runtime_error("display '" + name + "': needs a size (or field of view) and a distance");
  const double pixel_deg = 2 * std::atan(0.5 * width_m / width_px / distance) * 180 / kPi;
  return 1 / pixel_deg;
}

}  // namespace jt::metric::cvvdp
