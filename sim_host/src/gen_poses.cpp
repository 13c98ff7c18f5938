// mppi_vs_gen_poses: draws the campaign's initial camera poses.
//
//   mppi_vs_gen_poses [--seed N] [--count N] > sim_host/data/campaign/poses.csv
//
// The paper draws 120 poses "uniformly in the workspace", each reachable and
// seeing the four points, and does not publish them. Ours: camera position
// uniform in the object-frame box x in [-0.45, 0.80], y in [-0.35, 0.35],
// z in [-1.40, -0.65] m (it holds the paper's five published tasks), theta-u
// components uniform in +-40 deg about x and y and +-150 deg about the optical
// axis; a draw is kept only if the Afma6 reaches it inside BOTH joint-limit
// sets (so a campaign can run with either) and all four points project inside
// the 640 x 480 image. The paper's published tasks take their own ids
// (#12, #15, #45, #100, #113), so the report and plots can name them.
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>

#include "mppi_vs/firmware/rng.hpp"
#include "mppi_vs/sim/camera_sim.hpp"
#include "mppi_vs/sim/flag_parser.hpp"
#include "mppi_vs/sim/robot_sim.hpp"
#include "mppi_vs/sim/text_numbers.hpp"

namespace {

using namespace mppi_vs;

struct PaperTask {
  int id;
  double p[6];
};
constexpr PaperTask kPaperTasks[] = {
    {12, {-0.397, 0.001, -0.811, 2.59, 26.59, 60.83}},    {15, {0.74, 0.29, -1.13, 38.69, -11.09, -95.65}},
    {45, {0.115, -0.197, -1.311, 1.67, -19.58, -109.34}}, {100, {0.024, 0.038, -0.696, 2.95, 7.45, -133.56}},
    {113, {0.44, -0.23, -1.35, 10.95, -20.48, -50.15}},
};

double uniform(Xorshift128Plus& rng, double lo, double hi) { return lo + (hi - lo) * rng.uniform_double(); }

bool acceptable(const double* p) {
  const Pose<double> oMc = pose_from_paper(p[0], p[1], p[2], p[3], p[4], p[5]);
  for (const auto& limits : {afma6::JointLimits<double>::legacy(), afma6::JointLimits<double>::visp37()}) {
    sim::RobotSimParams params;
    params.limits = limits;
    sim::RobotSim robot(params);
    if (!robot.set_camera_pose(oMc)) return false;
  }
  const sim::CameraSim camera(CameraIntrinsics<double>::paper(), paper_object_points<double>(), {}, 1);
  return camera.view(oMc).all_visible;
}

void draw(Xorshift128Plus& rng, double* p) {
  p[0] = uniform(rng, -0.45, 0.80);
  p[1] = uniform(rng, -0.35, 0.35);
  p[2] = uniform(rng, -1.40, -0.65);
  p[3] = uniform(rng, -40.0, 40.0);
  p[4] = uniform(rng, -40.0, 40.0);
  p[5] = uniform(rng, -150.0, 150.0);
}

}  // namespace

int main(int argc, char** argv) {
  using mppi_vs::sim::FlagValues;
  unsigned long seed = 2026, count = 120;
  mppi_vs::sim::FlagParser flags;
  flags.add_valued("--seed", 1, [&seed](const FlagValues& v) {
    long n = 0;
    if (v.size() != 1 || !mppi_vs::sim::parse_integer(v[0], 0, std::numeric_limits<long>::max(), n))
      return std::string("--seed expects a non-negative integer");
    return seed = static_cast<unsigned long>(n), std::string();
  });
  flags.add_valued("--count", 1, [&count](const FlagValues& v) {
    long n = 0;
    if (v.size() != 1 || !mppi_vs::sim::parse_integer(v[0], 113, 100000, n))
      return std::string("--count in 113..100000");
    return count = static_cast<unsigned long>(n), std::string();
  });
  std::string err;
  switch (flags.parse(FlagValues(argv + 1, argv + argc), err)) {
    case mppi_vs::sim::CliParse::kHelp:
      return std::puts("usage: mppi_vs_gen_poses [--seed N] [--count N (113..100000)] > poses.csv"), 0;
    case mppi_vs::sim::CliParse::kError: return std::fprintf(stderr, "mppi_vs_gen_poses: %s\n", err.c_str()), 2;
    case mppi_vs::sim::CliParse::kOk: break;
  }
  Xorshift128Plus rng(seed);
  std::printf("# Initial camera poses oPc of the campaign: mppi_vs_gen_poses --seed %lu --count %lu\n", seed, count);
  std::printf("# (sim_host/src/gen_poses.cpp documents the distribution). Paper tasks at ids 12, 15, 45, 100, 113.\n");
  std::printf("id,tx_m,ty_m,tz_m,tux_deg,tuy_deg,tuz_deg\n");
  long draws = 0;
  for (unsigned long id = 1; id <= count; ++id) {
    double p[6];
    bool paper = false;
    for (const PaperTask& t : kPaperTasks) {
      if (static_cast<unsigned long>(t.id) != id) continue;
      std::memcpy(p, t.p, sizeof p);
      paper = true;
    }
    while (!paper) {
      draw(rng, p);
      ++draws;
      // Round first, so the file's numbers are exactly the pose that was checked.
      char buf[160];
      std::snprintf(buf, sizeof buf, "%.4f %.4f %.4f %.3f %.3f %.3f", p[0], p[1], p[2], p[3], p[4], p[5]);
      std::sscanf(buf, "%lf %lf %lf %lf %lf %lf", &p[0], &p[1], &p[2], &p[3], &p[4], &p[5]);
      if (acceptable(p)) break;
    }
    std::printf("%lu,%.4f,%.4f,%.4f,%.3f,%.3f,%.3f\n", id, p[0], p[1], p[2], p[3], p[4], p[5]);
  }
  std::fprintf(stderr, "mppi_vs_gen_poses: %lu poses from %ld draws\n", count, draws);
  return 0;
}
