// The SVG writer: ticks cover the data, every series and both axis labels are drawn.
#include "tuner/svg_plot.h"

#include <gtest/gtest.h>

#include <cmath>

namespace jt::tuner {
namespace {

std::size_t count(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = s.find(what); at != std::string::npos; at = s.find(what, at + 1)) ++n;
  return n;
}

TEST(SvgPlot, NiceTicksCoverTheRange) {
  for (auto [lo, hi] : {std::pair{0.3, 9.7}, std::pair{-3.2, -0.01}, std::pair{120.0, 123.0}}) {
    const auto t = nice_ticks(lo, hi, 6);
    ASSERT_GE(t.size(), 2u);
    EXPECT_LE(t.front(), lo);
    EXPECT_GE(t.back(), hi);
    EXPECT_LE(t.size(), 14u);
  }
  const auto flat = nice_ticks(2.0, 2.0, 5);  // a single value still gets an axis
  EXPECT_LT(flat.front(), 2.0);
  EXPECT_GT(flat.back(), 2.0);
}

TEST(SvgPlot, SeriesLabelsAndEscaping) {
  std::vector<PlotSeries> s = {{"level 0 <full>", {{1, -0.1}, {2, -0.05}, {3, -0.01}}},
                               {"level 1", {{0.5, -1.0}, {1.0, -0.6}}}};
  PlotOptions o;
  o.x_label = "bits per vertex";
  o.y_label = "JOD & more";
  const std::string svg = render_svg_plot(s, o);
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_EQ(count(svg, "<polyline"), 2u);
  EXPECT_EQ(count(svg, "<circle"), 5u);
  EXPECT_NE(svg.find("bits per vertex"), std::string::npos);
  EXPECT_NE(svg.find("JOD &amp; more"), std::string::npos);
  EXPECT_NE(svg.find("level 0 &lt;full&gt;"), std::string::npos);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
}

TEST(SvgPlot, NothingToDrawThrows) {
  EXPECT_THROW(render_svg_plot({}, {}), std::runtime_error);
  const std::vector<PlotSeries> nan_only = {{"nan", {{std::nan(""), 1.0}}}};
  EXPECT_THROW(render_svg_plot(nan_only, {}), std::runtime_error);
}

}  // namespace
}  // namespace jt::tuner
