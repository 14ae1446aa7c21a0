#pragma once
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "hvsph/detail/checks.hpp"
#include "hvsph/io/bitmap_font.hpp"
#include "hvsph/io/canvas.hpp"

namespace hvsph {

//! The tick step of an axis that spans `span` (> 0) with at most `max_ticks` (>= 2) ticks: the
//! smallest of 1, 2 and 5 times a power of ten that is at least span / (max_ticks - 1), the
//! "nice numbers" of Heckbert (1990, Graphics Gems, "Nice numbers for graph labels").
//! Throws std::invalid_argument naming span or max_ticks.
inline double nice_step(double span, int max_ticks) {
  detail::require_positive("nice_step", "span", span);
  detail::require(max_ticks >= 2, "nice_step", "max_ticks", ">= 2", max_ticks);
  const double least = span / (max_ticks - 1);
  const double decade = std::pow(10.0, std::floor(std::log10(least)));
  for (const double m : {1.0, 2.0, 5.0, 10.0}) {
    // a relative slack of 1e-9 so that a span of exactly k steps takes that step
    if (m * decade >= least * (1.0 - 1e-9)) return m * decade;
  }
  return 10.0 * decade;
}

//! The next finer nice step below `step` (1, 2, 5 × 10^k): 5 → 2, 2 → 1, 1 → 0.5.
inline double finer_nice_step(double step) {
  const double decade = std::pow(10.0, std::floor(std::log10(step) + 1e-9));
  const double mantissa = step / decade;
  return mantissa > 3.0 ? 2.0 * decade : mantissa > 1.5 ? decade : 0.5 * decade;
}

//! The ticks of an axis from `lo` to `hi` (lo < hi, both finite): the multiples of
//! nice_step(hi - lo, max_ticks) in [lo, hi], each computed as k times the step (no sum that
//! drifts), -0 written as 0; where that step leaves fewer than two ticks in the range (±0.4 at a
//! step of 0.5), the next finer nice step, even at one tick more than max_ticks. Throws
//! std::invalid_argument naming lo, hi or max_ticks.
inline std::vector<double> nice_ticks(double lo, double hi, int max_ticks) {
  detail::require(std::isfinite(lo), "nice_ticks", "lo", "finite", lo);
  detail::require(std::isfinite(hi) && hi > lo, "nice_ticks", "hi", "finite and > lo", hi);
  double step = nice_step(hi - lo, max_ticks);
  std::vector<double> ticks;
  for (int attempt = 0; attempt < 4 && ticks.size() < 2; ++attempt) {
    if (attempt > 0) step = finer_nice_step(step);
    const double slack = 1e-9 * step;
    ticks.clear();
    const auto first = static_cast<long long>(std::ceil((lo - slack) / step));
    const auto last = static_cast<long long>(std::floor((hi + slack) / step));
    for (long long k = first; k <= last; ++k) {
      const double t = static_cast<double>(k) * step;
      ticks.push_back(t == 0.0 ? 0.0 : t);
    }
  }
  return ticks;
}

//! The label of tick `value` on an axis of tick `step`: fixed-point with as many decimals as
//! the step needs (none for a step of 1 or more, one for 0.5, two for 0.02, ...).
inline std::string tick_label(double value, double step) {
  const int decimals =
      std::max(0, -static_cast<int>(std::floor(std::log10(std::abs(step)) + 1e-9)));
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  std::string out = text;
  if (out.find_first_not_of("-0.") == std::string::npos && out.front() == '-') out.erase(0, 1);
  return out;
}

//! A plot's pixel box and the coordinates it shows: columns [left, right] and rows [top,
//! bottom] (from the top) of the image hold x in [x_lo, x_hi] and y in [y_lo, y_hi], y upwards.
struct PlotFrame {
  int left = 0;
  int top = 0;
  int right = 0;
  int bottom = 0;
  double x_lo = 0.0;
  double x_hi = 1.0;
  double y_lo = 0.0;
  double y_hi = 1.0;
  //! The horizontal pixel coordinate of x (pixel i covers [i, i + 1)).
  double column(double x) const { return left + (x - x_lo) / (x_hi - x_lo) * (right + 1 - left); }
  //! The vertical pixel coordinate of y, from the top.
  double row(double y) const {
    return bottom + 1 - (y - y_lo) / (y_hi - y_lo) * (bottom + 1 - top);
  }
};

namespace detail {

//! Colour of axes, ticks and text.
inline constexpr Rgb ink{0, 0, 0};

//! The text scale of a picture `width` × `height` pixels: 1 up to 900 × 600, 2 up to 1350 ×
//! 900, and so on.
inline int text_scale_for(int width, int height) {
  return std::max(1, std::min((width - 1) / 450, (height - 1) / 300));
}

//! Pixels that axes at text `scale` take: below the box (ticks, tick labels, the x axis' name)
//! and left of it beyond the widest y tick label (the y axis' name, turned).
inline int axes_bottom_band(int scale) { return 27 * scale; }
inline int axes_left_band(int scale) { return 20 * scale; }
//! Pixels above the box: with a heading (title, time label or legend), and without one.
inline int header_band(int scale) { return 16 * scale; }
inline int bare_top_band(int scale) { return 6 * scale; }
//! Pixels right of the box (room for the last x tick label).
inline int axes_right_band(int scale) { return 12 * scale; }
//! The length of a tick, outside the box.
inline int tick_length(int scale) { return 3 * scale; }

//! At most how many ticks fit along `pixels` when labels need `label_pixels` each.
inline int ticks_that_fit(int pixels, int label_pixels) {
  return std::clamp(pixels / std::max(1, label_pixels), 2, 10);
}

//! The step between `ticks` (nice_ticks'), or `span` where there is one tick.
inline double step_of(const std::vector<double>& ticks, double span) {
  return ticks.size() > 1 ? ticks[1] - ticks[0] : span;
}

//! Width of the widest tick label of the y axis of `frame` at text `scale`.
inline int widest_y_label(const PlotFrame& frame, int scale) {
  const int max_ticks = ticks_that_fit(frame.bottom - frame.top + 1, 20 * scale);
  const std::vector<double> ticks = nice_ticks(frame.y_lo, frame.y_hi, max_ticks);
  const double step = step_of(ticks, frame.y_hi - frame.y_lo);
  int widest = 0;
  for (const double t : ticks) widest = std::max(widest, text_width(tick_label(t, step), scale));
  return widest;
}

//! Draws the frame of `frame`'s box, outward ticks at the nice values of both axes with their
//! labels, `x_name` centred below the x labels and `y_name` turned, centred left of the y labels
//! at column `y_name_left`.
inline void draw_axes(Canvas& canvas, const PlotFrame& frame, const std::string& x_name,
                      const std::string& y_name, int y_name_left, int scale) {
  canvas.stroke_rect(frame.left - 1, frame.top - 1, frame.right + 1, frame.bottom + 1, ink);
  const int tick = tick_length(scale);
  const int x_ticks = ticks_that_fit(frame.right - frame.left + 1, 48 * scale);
  const std::vector<double> x_values = nice_ticks(frame.x_lo, frame.x_hi, x_ticks);
  const double x_step = step_of(x_values, frame.x_hi - frame.x_lo);
  for (const double t : x_values) {
    const int i = Canvas::pixel(frame.column(t), canvas.width);
    canvas.fill_rect(i, frame.bottom + 2, i + scale - 1, frame.bottom + 1 + tick, ink);
    const std::string label = tick_label(t, x_step);
    canvas.text(i - text_width(label, scale) / 2, frame.bottom + 2 + tick + 2 * scale, label, scale,
                ink);
  }
  const int y_ticks = ticks_that_fit(frame.bottom - frame.top + 1, 20 * scale);
  const std::vector<double> y_values = nice_ticks(frame.y_lo, frame.y_hi, y_ticks);
  const double y_step = step_of(y_values, frame.y_hi - frame.y_lo);
  for (const double t : y_values) {
    const int j = Canvas::pixel(frame.row(t), canvas.height);
    canvas.fill_rect(frame.left - 1 - tick, j, frame.left - 2, j + scale - 1, ink);
    const std::string label = tick_label(t, y_step);
    canvas.text(frame.left - 1 - tick - 2 * scale - text_width(label, scale), j - 3 * scale, label,
                scale, ink);
  }
  const int middle = (frame.left + frame.right) / 2;
  canvas.text(middle - text_width(x_name, scale) / 2, frame.bottom + 2 + tick + 14 * scale, x_name,
              scale, ink);
  const int centre = (frame.top + frame.bottom) / 2;
  canvas.text_up(y_name_left, centre + text_width(y_name, scale) / 2, y_name, scale, ink);
}

//! An axis' name with its unit: "z (mm)", or the name alone where the unit is empty.
inline std::string axis_name(const std::string& name, const std::string& unit) {
  return unit.empty() ? name : name + " (" + unit + ")";
}

//! "t = 7.20 us": the time to three significant digits (trailing zeros kept, so that the labels
//! of a series keep their width) and its unit.
inline std::string time_label(double t, const std::string& unit) {
  char text[64];
  std::snprintf(text, sizeof text, "t = %#.3g", t);
  return unit.empty() ? std::string(text) : std::string(text) + " " + unit;
}

//! One entry of a legend: a colour and its name.
struct LegendEntry {
  std::string name;
  Rgb colour;
  bool line = false;  //!< drawn as a short line (a curve's), not a square swatch (dots')
};

//! Draws a legend on one line, right-aligned to column `right` with its glyphs' tops at row
//! `top`: for each entry a 7 `scale` square swatch (or a line twice as long) of its colour, then
//! its name; returns the leftmost column used.
inline int draw_legend(Canvas& canvas, int right, int top, const std::vector<LegendEntry>& entries,
                       int scale) {
  const int swatch = 7 * scale, gap = 3 * scale, spacing = 10 * scale;
  int width = 0;
  for (const LegendEntry& e : entries) {
    width += (width > 0 ? spacing : 0) + (e.line ? 2 * swatch : swatch) + gap +
             text_width(e.name, scale);
  }
  const int left = right - width;
  int at = left;
  for (const LegendEntry& e : entries) {
    if (e.line) {
      canvas.fill_rect(at, top + 3 * scale, at + 2 * swatch - 1, top + 4 * scale - 1, e.colour);
      at += 2 * swatch;
    } else {
      canvas.fill_rect(at, top, at + swatch - 1, top + swatch - 1, e.colour);
      at += swatch;
    }
    at += gap;
    canvas.text(at, top, e.name, scale, ink);
    at += text_width(e.name, scale) + spacing;
  }
  return left;
}

}  // namespace detail

}  // namespace hvsph
