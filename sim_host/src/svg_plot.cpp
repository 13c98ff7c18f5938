#include "svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>

namespace mppi_vs::sim {

namespace {

std::string f2(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", x);
  return buf;
}

std::string tick_label(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", std::abs(x) < 1e-12 ? 0.0 : x);
  return buf;
}

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '&')
      out += "&amp;";
    else
      out += c;
  }
  return out;
}

// Logarithmic axes: 1eN at whole decades, the value itself between them
// (a span under a decade has ticks at 0.05 or 0.1 of one: "562", not "1e2.75").
std::string log_tick_label(double t) {
  const double n = std::round(t);
  if (std::abs(t - n) < 1e-9) return "1e" + tick_label(n);
  return tick_label(std::pow(10.0, t));
}

// A "nice" tick step for a span (1, 2 or 5 x 10^n), about 6 ticks.
double tick_step(double span) {
  const double raw = span / 6.0;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0})
    if (raw <= m * p) return m * p;
  return 10.0 * p;
}

}  // namespace

void SvgChart::set_range(double x0, double x1, double y0, double y1) {
  fixed_ = true;
  rx0_ = x0, rx1_ = x1, ry0_ = y0, ry1_ = y1;
}

void SvgChart::data_range(double& x0, double& x1, double& y0, double& y1) const {
  if (fixed_) {
    x0 = rx0_, x1 = rx1_, y0 = ry0_, y1 = ry1_;
    return;
  }
  const double inf = std::numeric_limits<double>::infinity();
  x0 = y0 = inf;
  x1 = y1 = -inf;
  auto take = [&](double x, double y) {
    if (!std::isfinite(x) || !std::isfinite(y)) return;
    x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
  };
  for (const Series& s : series_)
    for (const auto& [x, y] : s.points)
      if (!log_y_ || y > 0) take(x, log_y_ ? std::log10(y) : y);
  for (const Bar& b : bars_) take(b.x0, 0.0), take(b.x1, b.h);
  for (const Rect& r : rects_) take(r.x0, r.y0), take(r.x1, r.y1);
  if (!(x1 > x0)) x0 -= 0.5, x1 += 0.5;
  if (!(y1 > y0)) y0 -= 0.5, y1 += 0.5;
  const double mx = bars_.empty() ? 0.03 * (x1 - x0) : 0.0, my = 0.05 * (y1 - y0);
  x0 -= mx, x1 += mx, y0 -= my, y1 += my;
}

std::string SvgChart::svg(int width, int height) const {
  double x0, x1, y0, y1;
  data_range(x0, x1, y0, y1);
  const double L = 70, R = 160, T = 36, B = 50;  // margins [px]; the legend sits on the right
  const double w = width - L - R, h = height - T - B;
  auto X = [&](double x) { return L + (x - x0) / (x1 - x0) * w; };
  auto Y = [&](double y) {
    const double v = log_y_ ? std::log10(y) : y;
    const double frac = (v - y0) / (y1 - y0);
    return flip_y_ ? T + frac * h : T + h - frac * h;
  };
  std::string s = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + std::to_string(width) + "\" height=\"" +
                  std::to_string(height) + "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  s += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  s += "<text x=\"" + f2(L) + "\" y=\"22\" font-size=\"15\">" + escape(title_) + "</text>\n";
  s += "<rect x=\"" + f2(L) + "\" y=\"" + f2(T) + "\" width=\"" + f2(w) + "\" height=\"" + f2(h) +
       "\" fill=\"none\" stroke=\"#444\"/>\n";
  const double sx = tick_step(x1 - x0), sy = integer_y_ ? std::max(1.0, tick_step(y1 - y0)) : tick_step(y1 - y0);
  // Ticks by integer index (a float loop counter would accumulate rounding).
  const long nx0 = std::lround(std::ceil(x0 / sx)), ny0 = std::lround(std::ceil(y0 / sy));
  for (long n = nx0; static_cast<double>(n) * sx <= x1 + 1e-9 * sx; ++n) {
    const double t = static_cast<double>(n) * sx;
    s += "<line x1=\"" + f2(X(t)) + "\" y1=\"" + f2(T + h) + "\" x2=\"" + f2(X(t)) + "\" y2=\"" + f2(T) +
         "\" stroke=\"#eee\"/><text x=\"" + f2(X(t)) + "\" y=\"" + f2(T + h + 16) + "\" text-anchor=\"middle\">" +
         tick_label(t) + "</text>\n";
  }
  for (long n = ny0; static_cast<double>(n) * sy <= y1 + 1e-9 * sy; ++n) {
    const double t = static_cast<double>(n) * sy;
    const double py = log_y_ ? Y(std::pow(10.0, t)) : Y(t);
    s += "<line x1=\"" + f2(L) + "\" y1=\"" + f2(py) + "\" x2=\"" + f2(L + w) + "\" y2=\"" + f2(py) +
         "\" stroke=\"#eee\"/><text x=\"" + f2(L - 6) + "\" y=\"" + f2(py + 4) + "\" text-anchor=\"end\">" +
         (log_y_ ? log_tick_label(t) : tick_label(t)) + "</text>\n";
  }
  s += "<text x=\"" + f2(L + w / 2) + "\" y=\"" + f2(height - 10.0) + "\" text-anchor=\"middle\">" + escape(x_label_) +
       "</text>\n";
  s += "<text transform=\"translate(16," + f2(T + h / 2) + ") rotate(-90)\" text-anchor=\"middle\">" +
       escape(y_label_) + "</text>\n";
  for (const auto& [b0, b1] : bands_)
    s += "<rect x=\"" + f2(X(std::max(b0, x0))) + "\" y=\"" + f2(T) + "\" width=\"" +
         f2(std::max(0.0, X(std::min(b1, x1)) - X(std::max(b0, x0)))) + "\" height=\"" + f2(h) +
         "\" fill=\"#cccccc\" fill-opacity=\"0.6\"/>\n";
  for (const Bar& b : bars_)
    s += "<rect x=\"" + f2(X(b.x0)) + "\" y=\"" + f2(std::min(Y(b.h), Y(0))) + "\" width=\"" + f2(X(b.x1) - X(b.x0)) +
         "\" height=\"" + f2(std::abs(Y(0) - Y(b.h))) + "\" fill=\"" + b.color + "\" stroke=\"white\"/>\n";
  for (const Rect& r : rects_)
    s += "<rect x=\"" + f2(std::min(X(r.x0), X(r.x1))) + "\" y=\"" + f2(std::min(Y(r.y0), Y(r.y1))) + "\" width=\"" +
         f2(std::abs(X(r.x1) - X(r.x0))) + "\" height=\"" + f2(std::abs(Y(r.y1) - Y(r.y0))) +
         "\" fill=\"none\" stroke=\"black\" stroke-width=\"2\"/>\n";
  int row = 0;
  for (const Series& se : series_) {
    s += "<polyline fill=\"none\" stroke=\"" + se.color + "\" stroke-width=\"1.5\"" +
         (se.dashed ? " stroke-dasharray=\"5,3\"" : "") + " points=\"";
    // A point less than a pixel from the last one drawn adds nothing
    // visible (a 90 s run has 4500): skipped, but for the series' last.
    double last_x = -1e9, last_y = -1e9;
    for (size_t i = 0; i < se.points.size(); ++i) {
      const auto [x, y] = se.points[i];
      if (!std::isfinite(x) || !std::isfinite(y) || (log_y_ && !(y > 0))) continue;
      const double px = X(x), py = Y(y);
      if (std::abs(px - last_x) < 1.0 && std::abs(py - last_y) < 1.0 && i + 1 < se.points.size()) continue;
      s += f2(px) + "," + f2(py) + " ";
      last_x = px, last_y = py;
    }
    s += "\"/>\n";
    if (se.label.empty()) continue;
    const double ly = T + 10 + 18 * row++;
    s += "<line x1=\"" + f2(L + w + 12) + "\" y1=\"" + f2(ly) + "\" x2=\"" + f2(L + w + 34) + "\" y2=\"" + f2(ly) +
         "\" stroke=\"" + se.color + "\" stroke-width=\"2\"/><text x=\"" + f2(L + w + 40) + "\" y=\"" + f2(ly + 4) +
         "\">" + escape(se.label) + "</text>\n";
  }
  return s + "</svg>\n";
}

bool write_file(const std::string& path, const std::string& text) {
  std::ofstream f(path);
  f << text;
  return static_cast<bool>(f);
}

}  // namespace mppi_vs::sim
