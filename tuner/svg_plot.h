// A small SVG line-chart writer for rate–distortion plots: one polyline per series, labelled axes
// with ticks, a legend. No dependency: the output is plain text any browser opens.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace jt::tuner {

struct PlotSeries {
  std::string name;
  std::vector<std::pair<double, double>> points;  // drawn in the order given
};

struct PlotOptions {
  std::string title;
  std::string x_label, y_label;
  int width = 720, height = 480;
};

// Text with &, <, > and " escaped, for XML and HTML alike.
std::string escape_xml(const std::string& s);

// Throws std::runtime_error when there is no finite point to draw.
std::string render_svg_plot(const std::vector<PlotSeries>& series, const PlotOptions& options);

// "Nice" tick positions (1, 2 or 5 × 10^k steps) covering [lo, hi], about `count` of them.
std::vector<double> nice_ticks(double lo, double hi, int count);

}  // namespace jt::tuner
