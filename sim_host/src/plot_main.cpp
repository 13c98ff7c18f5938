// mppi_vs_plot: the paper's figures as SVG files.
//
//   mppi_vs_plot task TRAJ.csv OUT_PREFIX [pc2]
//       from a `mppi_vs_sim --trajectory` CSV: OUT_PREFIX-image.svg (image-point
//       trajectories, image border, desired points), -camera3d.svg (camera
//       position in the object frame, axonometric view), -velocity.svg (the six
//       commanded components), -error.svg (the convergence metric, log scale)
//   mppi_vs_plot histogram OUT_PREFIX FILE.jsonl...
//       from campaign records: OUT_PREFIX-SCHEME.svg, the convergence-time
//       histogram of each scheme's successful episodes (2 s bins)
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "mppi_vs/firmware/feature_frame.hpp"
#include "mppi_vs/model/camera.hpp"
#include "mppi_vs/model/scene.hpp"
#include "mppi_vs/sim/campaign.hpp"
#include "svg_plot.hpp"

namespace mppi_vs::sim {
namespace {

const char* const kColors[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"};

// A CSV with a header: columns by name.
struct Table {
  std::map<std::string, size_t> column;
  std::vector<std::vector<double>> rows;
  std::vector<double> col(const std::string& name) const {
    std::vector<double> out;
    const auto it = column.find(name);
    if (it == column.end()) return out;
    for (const auto& r : rows)
      out.push_back(it->second < r.size() ? r[it->second] : std::numeric_limits<double>::quiet_NaN());
    return out;
  }
};

bool read_csv(const std::string& path, Table& t) {
  std::ifstream f(path);
  std::string line, cell;
  if (!f || !std::getline(f, line)) return false;
  std::istringstream head(line);
  for (size_t i = 0; std::getline(head, cell, ','); ++i) t.column[cell] = i;
  while (std::getline(f, line)) {
    std::istringstream in(line);
    std::vector<double> row;
    while (std::getline(in, cell, ',')) row.push_back(std::strtod(cell.c_str(), nullptr));
    t.rows.push_back(row);
  }
  return !t.rows.empty() && t.column.count("t");
}

Series series(const std::string& label, int color, const std::vector<double>& x, const std::vector<double>& y) {
  Series s{label, kColors[color % 6], {}, false};
  for (size_t i = 0; i < x.size() && i < y.size(); ++i) s.points.emplace_back(x[i], y[i]);
  return s;
}

bool image_plot(const Table& t, const std::string& out, bool pc2) {
  SvgChart c("Image-point trajectories", "u [px]", "v [px]");
  c.add_rect(0, 0, 640, 480);
  c.set_range(-20, 660, -20, 500);
  c.flip_y();
  const Pose<double> oMcd = pc2 ? paper_desired_pose_2<double>() : paper_desired_pose_1<double>();
  const auto target = make_target(oMcd, paper_object_points<double>(), CameraIntrinsics<double>::paper());
  for (int i = 0; i < 4; ++i) {
    const std::string n = std::to_string(i + 1);
    c.add(series("point " + n, i, t.col("u" + n), t.col("v" + n)));
    const double u = target.uv[static_cast<size_t>(i)](0), v = target.uv[static_cast<size_t>(i)](1);
    Series d{i == 0 ? "desired" : "", "#000", {{u - 8, v}, {u + 8, v}, {u, v}, {u, v - 8}, {u, v + 8}}, false};
    c.add(d);
  }
  return write_file(out, c.svg(720, 560));
}

bool camera_plot(const Table& t, const std::string& out) {
  // Axonometric view of the object frame, drawn with z_o up-side down so the
  // camera (z_o < 0) is above the object: azimuth 40 deg, elevation 25 deg.
  const double az = 40.0 * M_PI / 180.0, el = 25.0 * M_PI / 180.0;
  auto px = [&](double x, double y) { return x * std::cos(az) - y * std::sin(az); };
  auto py = [&](double x, double y, double z) {
    return (x * std::sin(az) + y * std::cos(az)) * std::sin(el) - z * std::cos(el);
  };
  const auto X = t.col("tx"), Y = t.col("ty"), Z = t.col("tz");
  SvgChart c("Camera trajectory in the object frame (axonometric)", "projected [m]", "projected [m]");
  Series path{"camera", kColors[0], {}, false};
  for (size_t i = 0; i < X.size(); ++i) path.points.emplace_back(px(X[i], Y[i]), py(X[i], Y[i], Z[i]));
  c.add(path);
  const char* names[] = {"x_o (0.5 m)", "y_o (0.5 m)", "-z_o (0.5 m)"};
  const double axes[3][3] = {{0.5, 0, 0}, {0, 0.5, 0}, {0, 0, -0.5}};
  for (int a = 0; a < 3; ++a)
    c.add(Series{names[a],
                 kColors[a + 1],
                 {{0, 0}, {px(axes[a][0], axes[a][1]), py(axes[a][0], axes[a][1], axes[a][2])}},
                 true});
  Series square{"object", "#000", {}, false};
  for (const auto& p : {std::pair{-0.1, -0.1}, {0.1, -0.1}, {0.1, 0.1}, {-0.1, 0.1}, {-0.1, -0.1}})
    square.points.emplace_back(px(p.first, p.second), py(p.first, p.second, 0.0));
  c.add(square);
  if (!X.empty()) {
    c.add(Series{"start",
                 "#d62728",
                 {{path.points.front().first, path.points.front().second},
                  {path.points.front().first + 0.01, path.points.front().second}},
                 false});
  }
  return write_file(out, c.svg(720, 560));
}

bool velocity_plot(const Table& t, const std::string& out) {
  SvgChart c("Camera velocity (command)", "t [s]", "v [m/s], w [rad/s]");
  const char* names[] = {"vx", "vy", "vz", "wx", "wy", "wz"};
  for (int i = 0; i < 6; ++i) c.add(series(names[i], i, t.col("t"), t.col(names[i])));
  return write_file(out, c.svg());
}

bool error_plot(const Table& t, const std::string& out) {
  SvgChart c("Feature error (the convergence metric)", "t [s]", "|e| [px or m]");
  c.log_y();
  c.add(series("|e|", 0, t.col("t"), t.col("feature_error")));
  return write_file(out, c.svg());
}

int histograms(const std::string& prefix, const std::vector<std::string>& inputs) {
  std::vector<EpisodeRecord> records;
  std::string err;
  if (!read_records(inputs, records, err)) return std::fprintf(stderr, "mppi_vs_plot: %s\n", err.c_str()), 1;
  std::map<std::string, std::vector<double>> times;
  for (const EpisodeRecord& r : records)
    if (r.success && r.convergence_time_s) times[r.scheme].push_back(*r.convergence_time_s);
  int color = 0;
  for (const auto& [scheme, ts] : times) {
    const double bin = 2.0;
    std::map<int, int> counts;
    for (double x : ts) ++counts[static_cast<int>(x / bin)];
    SvgChart c("Convergence time, " + scheme + " (" + std::to_string(ts.size()) + " successful episodes)",
               "convergence time [s]", "episodes");
    for (const auto& [b, n] : counts) c.add_bar(b * bin, (b + 1) * bin, n, kColors[color % 6]);
    ++color;
    std::string path = prefix;
    path += "-" + scheme + ".svg";
    if (!write_file(path, c.svg())) return 1;
  }
  return 0;
}

}  // namespace
}  // namespace mppi_vs::sim

int main(int argc, char** argv) {
  using namespace mppi_vs::sim;
  const char* usage =
      "Usage: mppi_vs_plot task TRAJ.csv OUT_PREFIX [pc2]\n"
      "       mppi_vs_plot histogram OUT_PREFIX FILE.jsonl...\n"
      "task: image-point trajectories (with the image border and the desired points), the camera's 3D\n"
      "trajectory, the six velocity components and the feature error, from mppi_vs_sim --trajectory.\n"
      "histogram: the convergence-time histogram of each scheme's successful campaign episodes.\n";
  CLI::App app;
  app.require_subcommand(1);
  std::string traj, prefix, desired;
  std::vector<std::string> files;
  CLI::App* task = app.add_subcommand("task");
  task->add_option("traj", traj)->required();
  task->add_option("prefix", prefix)->required();
  task->add_option("desired", desired)->check(CLI::IsMember({"pc2"}));
  CLI::App* histogram = app.add_subcommand("histogram");
  histogram->add_option("prefix", prefix)->required();
  histogram->add_option("files", files)->required();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    std::fputs(usage, e.get_exit_code() == 0 ? stdout : stderr);
    return e.get_exit_code() == 0 ? 0 : 2;
  }
  if (histogram->parsed()) return histograms(prefix, files);
  Table t;
  if (!read_csv(traj, t)) return std::fprintf(stderr, "mppi_vs_plot: cannot read trajectory %s\n", traj.c_str()), 1;
  const bool ok = image_plot(t, prefix + "-image.svg", desired == "pc2") && camera_plot(t, prefix + "-camera3d.svg") &&
                  velocity_plot(t, prefix + "-velocity.svg") && error_plot(t, prefix + "-error.svg");
  return ok ? 0 : (std::fprintf(stderr, "mppi_vs_plot: cannot write %s-*.svg\n", prefix.c_str()), 1);
}
