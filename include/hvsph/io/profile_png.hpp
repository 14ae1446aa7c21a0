#pragma once
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <limits>
#include <numeric>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "hvsph/detail/checks.hpp"
#include "hvsph/io/canvas.hpp"
#include "hvsph/io/plot_axes.hpp"
#include "hvsph/io/png.hpp"

namespace hvsph {

//! One panel of a profile plot: a quantity against x, the particles' values as dots and, where
//! given, the exact solution as a line through its points in order of x.
struct ProfilePanel {
  std::string name{};                 //!< the quantity, the panel's y axis name ("rho", "p")
  std::vector<double> x{}, values{};  //!< the particles: positions and values, one each
  std::vector<double> x_exact{};      //!< the exact solution's points (empty: no line)
  std::vector<double> exact{};        //!< its values, one per point of x_exact
};

//! Size and annotation of write_profile_png.
struct ProfileStyle {
  int width = 1200;     //!< image width, pixels
  int height = 900;     //!< image height, pixels
  std::string title{};  //!< at the top left, before the time label
  std::string x_name = "x";
  std::string length_unit{};        //!< unit of x on the axes' names, "x (mm)"; empty: none
  std::optional<double> time{};     //!< "t = 0.2" after the title where given
  std::string time_unit{};          //!< unit of the time label; empty: none
  std::string dots_name = "SPH";    //!< legend name of the dots
  std::string line_name = "exact";  //!< legend name of the line (shown where a panel has one)
  int text_scale = 0;  //!< pixels per font pixel; 0: detail::text_scale_for(width, height)
};

//! Colours of a profile plot's dots (the particles) and line (the exact solution).
inline constexpr Rgb profile_dots_colour{31, 119, 180};
inline constexpr Rgb profile_line_colour{214, 39, 40};

//! Writes a profile plot as a PNG: the panels in a grid of two columns (one for a single
//! panel), row by row, each with its frame, ticks at nice steps (nice_ticks), tick labels, x
//! axis and its name; the particles as dots in profile_dots_colour, the exact solution over
//! them as a line in profile_line_colour; above the panels the title and time label at the left
//! and the legend ("SPH", "exact") at the right. Each panel's range is its points' (dots and
//! line), widened by 5 % on each side (a flat profile by 1 or by 5 % of its value).
//! Throws std::invalid_argument naming the style field or panel whose size or value is bad,
//! std::runtime_error naming the file if it cannot be written.
inline void write_profile_png(const std::filesystem::path& file,
                              std::span<const ProfilePanel> panels,
                              const ProfileStyle& style = {}) {
  const char* where = "write_profile_png";
  detail::require(style.width > 0, where, "style.width", "> 0", style.width);
  detail::require(style.height > 0, where, "style.height", "> 0", style.height);
  detail::require(style.text_scale >= 0, where, "style.text_scale", ">= 0", style.text_scale);
  detail::require(!panels.empty(), where, "panels.size()", ">= 1", panels.size());
  if (style.time) {
    detail::require(std::isfinite(*style.time), where, "style.time", "finite", *style.time);
  }
  struct Range {
    double lo, hi;
  };
  std::vector<Range> x_range, y_range;
  bool any_line = false;
  for (std::size_t k = 0; k < panels.size(); ++k) {
    const ProfilePanel& p = panels[k];
    const std::string name = std::string("panels[").append(std::to_string(k)).append("]");
    detail::require(p.values.size() == p.x.size(), where, name + ".values.size()",
                    "== " + name + ".x.size() = " + std::to_string(p.x.size()), p.values.size());
    detail::require(p.exact.size() == p.x_exact.size(), where, name + ".exact.size()",
                    "== " + name + ".x_exact.size() = " + std::to_string(p.x_exact.size()),
                    p.exact.size());
    detail::require(!p.x.empty() || !p.x_exact.empty(), where, name + ".x.size()",
                    "> 0 where the panel has no exact line", p.x.size());
    Range x{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
    Range y = x;
    const auto take = [&](const std::vector<double>& xs, const std::vector<double>& ys,
                          const char* xs_name, const char* ys_name) {
      for (std::size_t i = 0; i < xs.size(); ++i) {
        for (const auto& [v, v_name] : {std::pair{xs[i], xs_name}, std::pair{ys[i], ys_name}}) {
          if (std::isfinite(v)) continue;
          std::string parameter = name;  // built by appending: g++ 12's -Wrestrict misfires on +
          parameter.append(".").append(v_name).append("[").append(std::to_string(i)).append("]");
          detail::require(false, where, parameter, "finite", v);
        }
        x = {std::min(x.lo, xs[i]), std::max(x.hi, xs[i])};
        y = {std::min(y.lo, ys[i]), std::max(y.hi, ys[i])};
      }
    };
    take(p.x, p.values, "x", "values");
    take(p.x_exact, p.exact, "x_exact", "exact");
    any_line = any_line || !p.x_exact.empty();
    const auto widen = [](Range r) {
      const double pad =
          r.hi > r.lo ? 0.05 * (r.hi - r.lo) : (r.hi != 0.0 ? 0.05 * std::abs(r.hi) : 1.0);
      return Range{r.lo - pad, r.hi + pad};
    };
    x_range.push_back(widen(x));
    y_range.push_back(widen(y));
  }

  const int scale =
      style.text_scale > 0 ? style.text_scale : detail::text_scale_for(style.width, style.height);
  detail::Canvas canvas(style.width, style.height);
  const int header = detail::header_band(scale);
  const int columns = panels.size() == 1 ? 1 : 2;
  const int rows = static_cast<int>((panels.size() + 1) / static_cast<std::size_t>(columns));
  const int cell_w = style.width / columns;
  const int cell_h = std::max(1, (style.height - header) / rows);
  for (std::size_t k = 0; k < panels.size(); ++k) {
    const ProfilePanel& p = panels[k];
    const int c = static_cast<int>(k) % columns, r = static_cast<int>(k) / columns;
    PlotFrame f;
    f.x_lo = x_range[k].lo;
    f.x_hi = x_range[k].hi;
    f.y_lo = y_range[k].lo;
    f.y_hi = y_range[k].hi;
    const int cell_left = c * cell_w, cell_top = header + r * cell_h;
    f.top = cell_top + detail::bare_top_band(scale);
    f.bottom = std::max(f.top, cell_top + cell_h - 1 - detail::axes_bottom_band(scale));
    f.right = std::max(cell_left + 1, cell_left + cell_w - 1 - detail::axes_right_band(scale));
    f.left = std::min(f.right,
                      cell_left + detail::axes_left_band(scale) + detail::widest_y_label(f, scale));
    // the dots, then the line over them, clipped to the frame
    const double radius = std::max(1.5, 1.2 * scale);
    for (std::size_t i = 0; i < p.x.size(); ++i) {
      canvas.fill_disc(f.column(p.x[i]), f.row(p.values[i]), radius, profile_dots_colour);
    }
    std::vector<std::size_t> order(p.x_exact.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return p.x_exact[a] < p.x_exact[b]; });
    for (std::size_t n = 1; n < order.size(); ++n) {
      const std::size_t a = order[n - 1], b = order[n];
      canvas.line(static_cast<int>(std::floor(f.column(p.x_exact[a]))),
                  static_cast<int>(std::floor(f.row(p.exact[a]))),
                  static_cast<int>(std::floor(f.column(p.x_exact[b]))),
                  static_cast<int>(std::floor(f.row(p.exact[b]))), profile_line_colour, scale);
    }
    canvas.clear_around(f.left, f.top, f.right, f.bottom, cell_left, cell_top,
                        cell_left + cell_w - 1, cell_top + cell_h - 1);
    detail::draw_axes(canvas, f, detail::axis_name(style.x_name, style.length_unit), p.name,
                      cell_left + 3 * scale, scale);
  }
  canvas.fill_rect(0, 0, style.width - 1, header - 1, paper);
  std::string heading = style.title;
  if (style.time) {
    heading += (heading.empty() ? "" : ", ") + detail::time_label(*style.time, style.time_unit);
  }
  canvas.text(3 * scale, 5 * scale, heading, scale, detail::ink);
  std::vector<detail::LegendEntry> legend{{style.dots_name, profile_dots_colour, false}};
  if (any_line) legend.push_back({style.line_name, profile_line_colour, true});
  detail::draw_legend(canvas, style.width - 1 - detail::axes_right_band(scale), 5 * scale, legend,
                      scale);
  write_png(file, style.width, style.height, canvas.rgb);
}

}  // namespace hvsph
