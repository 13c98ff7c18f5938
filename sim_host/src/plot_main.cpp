// mppi_vs_plot: the paper's figures as SVG files.
//
//   mppi_vs_plot task TRAJ.csv OUT_PREFIX [pc2]
//       from a `mppi_vs_sim --trajectory` CSV: OUT_PREFIX-image.svg (image-point
//       trajectories, image border, desired points), -camera3d.svg (camera
//       position in the object frame, axonometric view), -velocity.svg (the six
//       commanded components), -error.svg (the convergence metric, log scale)
//   mppi_vs_plot histogram OUT_PREFIX [--by-test | --by-file] FILE.jsonl...
//       from campaign records: OUT_PREFIX-SCHEME.svg, the convergence-time
//       histogram of each scheme's successful episodes (2 s bins); per test
//       and scheme, or per file and scheme (the trials of one test)
#include <CLI/CLI.hpp>
#include <algorithm>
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
#include "mppi_vs/sim/text_numbers.hpp"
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
    double x = 0.0;  // "null" (a non-finite value) and text cells: NaN, not drawn
    while (std::getline(in, cell, ','))
      row.push_back(parse_double(cell, x) ? x : std::numeric_limits<double>::quiet_NaN());
    t.rows.push_back(row);
  }
  return !t.rows.empty() && t.column.count("t");
}

Series series(const std::string& label, int color, const std::vector<double>& x, const std::vector<double>& y) {
  Series s{label, kColors[color % 6], {}, false};
  for (size_t i = 0; i < x.size() && i < y.size(); ++i) s.points.emplace_back(x[i], y[i]);
  return s;
}

// The image border and the desired points (crosses) of Pc1* or Pc2*.
void add_image_frame(SvgChart& c, bool pc2) {
  c.add_rect(0, 0, 640, 480);
  c.set_range(-20, 660, -20, 500);
  c.flip_y();
  const Pose<double> oMcd = pc2 ? paper_desired_pose_2<double>() : paper_desired_pose_1<double>();
  const auto target = make_target(oMcd, paper_object_points<double>(), CameraIntrinsics<double>::paper());
  for (int i = 0; i < 4; ++i) {
    const double u = target.uv[static_cast<size_t>(i)](0), v = target.uv[static_cast<size_t>(i)](1);
    c.add(Series{i == 0 ? "desired" : "", "#000", {{u - 8, v}, {u + 8, v}, {u, v}, {u, v - 8}, {u, v + 8}}, false});
  }
}

bool image_plot(const Table& t, const std::string& out, bool pc2) {
  SvgChart c("Image-point trajectories", "u [px]", "v [px]");
  for (int i = 0; i < 4; ++i) {
    const std::string n = std::to_string(i + 1);
    c.add(series("point " + n, i, t.col("u" + n), t.col("v" + n)));
  }
  add_image_frame(c, pc2);
  return write_file(out, c.svg(720, 560));
}

// Axonometric view of the object frame, drawn with z_o up-side down so the
// camera (z_o < 0) is above the object: azimuth 40 deg, elevation 25 deg.
struct Axonometric {
  double az = 40.0 * M_PI / 180.0, el = 25.0 * M_PI / 180.0;
  std::pair<double, double> operator()(double x, double y, double z) const {
    return {x * std::cos(az) - y * std::sin(az),
            (x * std::sin(az) + y * std::cos(az)) * std::sin(el) - z * std::cos(el)};
  }
};

// The camera's path from a trajectory's tx, ty, tz [m], with its start marked.
Series camera_path(const Table& t, const std::string& label, int color) {
  const Axonometric view;
  const auto X = t.col("tx"), Y = t.col("ty"), Z = t.col("tz");
  Series path{label, kColors[color % 6], {}, false};
  for (size_t i = 0; i < X.size(); ++i) path.points.push_back(view(X[i], Y[i], Z[i]));
  return path;
}

// The object frame's axes (0.5 m) and the object's square.
void add_object_frame(SvgChart& c) {
  const Axonometric view;
  const char* names[] = {"x_o (0.5 m)", "y_o (0.5 m)", "-z_o (0.5 m)"};
  const double axes[3][3] = {{0.5, 0, 0}, {0, 0.5, 0}, {0, 0, -0.5}};
  // Greys, dashed: the curves' colours stay the runs' own (an overlay's runs use kColors).
  const char* shades[] = {"#333", "#777", "#aaa"};
  for (int a = 0; a < 3; ++a)
    c.add(Series{names[a], shades[a], {{0, 0}, view(axes[a][0], axes[a][1], axes[a][2])}, true});
  Series square{"object", "#000", {}, false};
  for (const auto& p : {std::pair{-0.1, -0.1}, {0.1, -0.1}, {0.1, 0.1}, {-0.1, 0.1}, {-0.1, -0.1}})
    square.points.push_back(view(p.first, p.second, 0.0));
  c.add(square);
}

bool camera_plot(const Table& t, const std::string& out) {
  SvgChart c("Camera trajectory in the object frame (axonometric)", "projected [m]", "projected [m]");
  const Series path = camera_path(t, "camera", 0);
  c.add(path);
  add_object_frame(c);
  if (!path.points.empty()) {
    const auto [x, y] = path.points.front();
    c.add(Series{"start", "#d62728", {{x, y}, {x + 0.01, y}}, false});
  }
  return write_file(out, c.svg(720, 560));
}

// Several runs of one task in one figure: the image trajectories (one colour
// per run, the four points alike) and the camera paths.
bool overlay_plots(const std::vector<std::pair<std::string, Table>>& runs, const std::string& prefix, bool pc2) {
  SvgChart image("Image-point trajectories", "u [px]", "v [px]");
  SvgChart camera("Camera trajectories in the object frame (axonometric)", "projected [m]", "projected [m]");
  for (size_t r = 0; r < runs.size(); ++r) {
    const int color = static_cast<int>(r);
    for (int i = 0; i < 4; ++i) {
      const std::string n = std::to_string(i + 1);
      image.add(series(i == 0 ? runs[r].first : "", color, runs[r].second.col("u" + n), runs[r].second.col("v" + n)));
    }
    camera.add(camera_path(runs[r].second, runs[r].first, color));
  }
  add_image_frame(image, pc2);
  add_object_frame(camera);
  return write_file(prefix + "-image.svg", image.svg(720, 560)) &&
         write_file(prefix + "-camera3d.svg", camera.svg(720, 560));
}

// The intervals [s] in which the robot stood on a joint limit.
void shade_joint_limit_stops(SvgChart& c, const Table& t) {
  const auto time = t.col("t"), stop = t.col("joint_limit_stop");
  for (size_t i = 0; i < stop.size() && i < time.size(); ++i) {
    if (!(stop[i] > 0.5)) continue;
    size_t j = i;
    while (j + 1 < stop.size() && stop[j + 1] > 0.5) ++j;
    c.add_band(time[i], j + 1 < time.size() ? time[j + 1] : time[j]);
    i = j;
  }
}

bool velocity_plot(const Table& t, const std::string& out) {
  SvgChart c("Camera velocity (command; grey: stopped on a joint limit)", "t [s]", "v [m/s], w [rad/s]");
  shade_joint_limit_stops(c, t);
  const char* names[] = {"vx", "vy", "vz", "wx", "wy", "wz"};
  for (int i = 0; i < 6; ++i) c.add(series(names[i], i, t.col("t"), t.col(names[i])));
  return write_file(out, c.svg());
}

// The camera pose oPc in the object frame over time: t [m] and theta-u,
// converted to rad so that the six share one axis.
bool pose_plot(const Table& t, const std::string& out) {
  SvgChart c("Camera pose in the object frame (grey: stopped on a joint limit)", "t [s]", "t [m], theta-u [rad]");
  shade_joint_limit_stops(c, t);
  const char* names[] = {"tx", "ty", "tz", "tux", "tuy", "tuz"};
  for (int i = 0; i < 6; ++i) {
    std::vector<double> y = t.col(i < 3 ? names[i] : std::string(names[i]) + "_deg");
    if (i >= 3)
      for (double& a : y) a *= M_PI / 180.0;
    c.add(series(i < 3 ? names[i] : std::string(names[i]) + " [rad]", i, t.col("t"), y));
  }
  return write_file(out, c.svg());
}

bool error_plot(const Table& t, const std::string& out) {
  SvgChart c("Feature error (the convergence metric)", "t [s]", "|e| [px or m]");
  c.log_y();
  c.add(series("|e|", 0, t.col("t"), t.col("feature_error")));
  return write_file(out, c.svg());
}

// One histogram per scheme, or per test and scheme (by_test: "test05-mppi-ibvs"),
// or per input file and scheme (by_file: "test01-seed2-mppi-ibvs", the file's
// name without its directory and .jsonl; the trials of one test).
int histograms(const std::string& prefix, const std::vector<std::string>& inputs, bool by_test, bool by_file) {
  std::map<std::string, std::vector<double>> times;
  std::map<std::string, std::string> extra;  // the --extra flags of each histogram's episodes, for its title
  // The files read together (a repeated test and pose counts once), or one by one.
  std::vector<std::vector<std::string>> groups;
  if (by_file)
    for (const std::string& input : inputs) groups.push_back({input});
  else
    groups.push_back(inputs);
  for (const std::vector<std::string>& group_files : groups) {
    std::vector<EpisodeRecord> records;
    std::string err;
    if (!read_records(group_files, records, err)) return std::fprintf(stderr, "mppi_vs_plot: %s\n", err.c_str()), 1;
    std::string stem = group_files.front().substr(group_files.front().find_last_of('/') + 1);
    if (stem.size() > 6 && stem.compare(stem.size() - 6, 6, ".jsonl") == 0) stem.resize(stem.size() - 6);
    for (const EpisodeRecord& r : records)
      if (r.success && r.convergence_time_s) {
        char test[16];
        std::snprintf(test, sizeof test, "test%02d", r.key.test);
        const std::string group = by_file ? stem + " " : (by_test ? test + std::string(" ") : std::string());
        times[group + r.scheme].push_back(*r.convergence_time_s);
        extra.emplace(group + r.scheme, by_file ? std::string() : r.extra);  // by file: the name says it
      }
  }
  int color = 0;
  for (const auto& [scheme, ts] : times) {
    const double bin = 2.0;
    std::map<int, int> counts;
    for (double x : ts) ++counts[static_cast<int>(x / bin)];
    const std::string& flags = extra[scheme];
    SvgChart c("Convergence time, " + scheme + (flags.empty() ? "" : ", " + flags) + " (" + std::to_string(ts.size()) +
                   " successful episodes)",
               "convergence time [s]", "episodes");
    c.integer_y();
    for (const auto& [b, n] : counts) c.add_bar(b * bin, (b + 1) * bin, n, kColors[color % 6]);
    ++color;
    std::string path = prefix;
    std::string name = scheme;  // "test05 mppi-ibvs" with --by-test
    std::replace(name.begin(), name.end(), ' ', '-');
    path += "-" + name + ".svg";
    if (!write_file(path, c.svg())) return 1;
  }
  return 0;
}

// The board's worst period of each episode run with --board (the JSON lines'
// board.compute_max_ms), 12 bins over their range.
int board_timing(const std::string& out, const std::vector<std::string>& inputs) {
  std::vector<EpisodeRecord> records;
  std::string err;
  if (!read_records(inputs, records, err)) return std::fprintf(stderr, "mppi_vs_plot: %s\n", err.c_str()), 1;
  std::vector<double> worst;
  for (const EpisodeRecord& r : records)
    if (r.board) worst.push_back(r.board->max_ms);
  if (worst.empty()) return std::fprintf(stderr, "mppi_vs_plot: no episode with board timing\n"), 1;
  const auto [lo, hi] = std::minmax_element(worst.begin(), worst.end());
  const int n_bins = 12;
  const double bin = std::max((*hi - *lo) / n_bins, 1e-6);
  std::vector<int> counts(n_bins, 0);
  for (double x : worst) ++counts[static_cast<std::size_t>(std::min(n_bins - 1, static_cast<int>((x - *lo) / bin)))];
  SvgChart c("The board's worst period per episode, " + std::to_string(worst.size()) +
                 " episodes (instructions at 600 MHz; budget 16 ms)",
             "worst compute time of an episode [ms]", "episodes");
  c.integer_y();
  for (int i = 0; i < n_bins; ++i)
    c.add_bar(*lo + i * bin, *lo + (i + 1) * bin, counts[static_cast<std::size_t>(i)], kColors[0]);
  return write_file(out, c.svg()) ? 0 : 1;
}

// overlay's runs: LABEL=TRAJ.csv each.
int overlay(const std::string& prefix, const std::vector<std::string>& runs, bool pc2) {
  std::vector<std::pair<std::string, Table>> tables;
  for (const std::string& r : runs) {
    const auto eq = r.find('=');
    Table t;
    if (eq == std::string::npos || !read_csv(r.substr(eq + 1), t))
      return std::fprintf(stderr, "mppi_vs_plot: overlay expects LABEL=TRAJ.csv, cannot read '%s'\n", r.c_str()), 1;
    tables.emplace_back(r.substr(0, eq), std::move(t));
  }
  return overlay_plots(tables, prefix, pc2)
             ? 0
             : (std::fprintf(stderr, "mppi_vs_plot: cannot write %s-*.svg\n", prefix.c_str()), 1);
}

int task_plots(const std::string& traj, const std::string& prefix, bool pc2) {
  Table t;
  if (!read_csv(traj, t)) return std::fprintf(stderr, "mppi_vs_plot: cannot read trajectory %s\n", traj.c_str()), 1;
  const bool ok = image_plot(t, prefix + "-image.svg", pc2) && camera_plot(t, prefix + "-camera3d.svg") &&
                  velocity_plot(t, prefix + "-velocity.svg") && pose_plot(t, prefix + "-pose.svg") &&
                  error_plot(t, prefix + "-error.svg");
  return ok ? 0 : (std::fprintf(stderr, "mppi_vs_plot: cannot write %s-*.svg\n", prefix.c_str()), 1);
}

}  // namespace
}  // namespace mppi_vs::sim

namespace {

int plot_main(int argc, char** argv) {
  using namespace mppi_vs::sim;
  const char* usage =
      "Usage: mppi_vs_plot task TRAJ.csv OUT_PREFIX [pc2]\n"
      "       mppi_vs_plot overlay OUT_PREFIX [--pc2] LABEL=TRAJ.csv...\n"
      "       mppi_vs_plot histogram OUT_PREFIX [--by-test | --by-file] FILE.jsonl...\n"
      "       mppi_vs_plot board-timing OUT.svg FILE.jsonl...\n"
      "task: image-point trajectories (with the image border and the desired points), the camera's 3D\n"
      "trajectory, the six velocity components and the camera pose (joint-limit stops shaded) and the\n"
      "feature error, from mppi_vs_sim --trajectory.\n"
      "overlay: the image trajectories and camera paths of several runs of one task, one colour each.\n"
      "histogram: the convergence-time histogram of each scheme's (or test's, or file's) successful campaign\n"
      "episodes.\n"
      "board-timing: the histogram of the board's worst period per episode of a campaign run with --board.\n";
  CLI::App app;
  app.require_subcommand(1);
  std::string traj, prefix, desired;
  std::vector<std::string> files;
  bool pc2 = false;
  CLI::App* task = app.add_subcommand("task");
  task->add_option("traj", traj)->required();
  task->add_option("prefix", prefix)->required();
  task->add_option("desired", desired)->check(CLI::IsMember({"pc2"}));
  CLI::App* over = app.add_subcommand("overlay");
  over->add_option("prefix", prefix)->required();
  over->add_flag("--pc2", pc2);
  over->add_option("runs", files)->required();
  CLI::App* histogram = app.add_subcommand("histogram");
  bool by_test = false, by_file = false;
  CLI::Option* by_test_flag = histogram->add_flag("--by-test", by_test);
  histogram->add_flag("--by-file", by_file)->excludes(by_test_flag);
  histogram->add_option("prefix", prefix)->required();
  histogram->add_option("files", files)->required();
  CLI::App* board = app.add_subcommand("board-timing");
  board->add_option("out", prefix)->required();
  board->add_option("files", files)->required();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    std::fputs(usage, e.get_exit_code() == 0 ? stdout : stderr);
    return e.get_exit_code() == 0 ? 0 : 2;
  }
  if (histogram->parsed()) return histograms(prefix, files, by_test, by_file);
  if (board->parsed()) return board_timing(prefix, files);
  if (over->parsed()) return overlay(prefix, files, pc2);
  return task_plots(traj, prefix, desired == "pc2");
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return plot_main(argc, argv);
  } catch (...) {  // CLI11 throws when it is built wrong, or out of memory
    std::fputs("mppi_vs_plot: internal error\n", stderr);
    return 1;
  }
}
