// A small SVG line-and-bar chart writer for the campaign's figures: no
// dependency, files any browser opens.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace mppi_vs::sim {

struct Series {
  std::string label;
  std::string color;  ///< SVG colour, e.g. "#1f77b4"
  std::vector<std::pair<double, double>> points;
  bool dashed = false;
};

/// One panel: data ranges, axis labels, series drawn as polylines, optional
/// bars (x0, x1, height) and rectangles (the image border).
class SvgChart {
 public:
  SvgChart(std::string title, std::string x_label, std::string y_label)
      : title_(std::move(title)), x_label_(std::move(x_label)), y_label_(std::move(y_label)) {}

  void add(const Series& s) { series_.push_back(s); }
  void add_bar(double x0, double x1, double h, const std::string& color) { bars_.push_back({x0, x1, h, color}); }
  /// A rectangle in data coordinates (drawn, not filled).
  void add_rect(double x0, double y0, double x1, double y1) { rects_.push_back({x0, y0, x1, y1}); }
  /// A shaded band x0 <= x <= x1 over the whole height (the paper shades the
  /// joint-limit stops so).
  void add_band(double x0, double x1) { bands_.push_back({x0, x1}); }
  /// Fixes the ranges (default: the data's, with a margin).
  void set_range(double x0, double x1, double y0, double y1);
  void flip_y() { flip_y_ = true; }        ///< image coordinates: v grows downwards
  void log_y() { log_y_ = true; }          ///< log10 y axis (values <= 0 are dropped)
  void integer_y() { integer_y_ = true; }  ///< y ticks at whole numbers only (counts)

  /// The chart as an SVG document of width x height pixels.
  std::string svg(int width = 720, int height = 420) const;

 private:
  struct Bar {
    double x0, x1, h;
    std::string color;
  };
  struct Rect {
    double x0, y0, x1, y1;
  };
  void data_range(double& x0, double& x1, double& y0, double& y1) const;

  std::string title_, x_label_, y_label_;
  std::vector<Series> series_;
  std::vector<Bar> bars_;
  std::vector<Rect> rects_;
  std::vector<std::pair<double, double>> bands_;
  bool fixed_ = false, flip_y_ = false, log_y_ = false, integer_y_ = false;
  double rx0_ = 0, rx1_ = 1, ry0_ = 0, ry1_ = 1;
};

/// Writes text to path; false if it cannot.
bool write_file(const std::string& path, const std::string& text);

}  // namespace mppi_vs::sim
