// libFuzzer target: the parsers of the campaign's data files (tests file,
// poses file, JSON episode lines, id sets). Any input must be rejected with a
// message or accepted into well-formed values; a JSON line that parses must
// survive a write and re-read unchanged.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <sstream>
#include <string>

#include "fuzz_check.hpp"
#include "mppi_vs/sim/campaign.hpp"

using namespace mppi_vs::sim;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::string err;
  {
    std::istringstream in(text);
    std::vector<CampaignTest> tests;
    const bool ok = load_tests(in, "fuzz", "", tests, err);
    FUZZ_CHECK(ok || !err.empty());
    for (const CampaignTest& t : tests) FUZZ_CHECK(t.id >= 1 && t.spec.duration_s > 0.0);
  }
  {
    std::istringstream in(text);
    std::vector<CampaignPose> poses;
    err.clear();
    const bool ok = load_poses(in, "fuzz", poses, err);
    FUZZ_CHECK(ok || !err.empty());
    for (const CampaignPose& p : poses) FUZZ_CHECK(p.oMc.R.allFinite() && p.oMc.t.allFinite());
  }
  EpisodeRecord r;
  if (parse_json_line(text, r)) {
    EpisodeRecord back;
    FUZZ_CHECK(parse_json_line(to_json_line(r), back));
    FUZZ_CHECK(back.key.test == r.key.test && back.key.pose == r.key.pose && back.failure == r.failure &&
               back.steps == r.steps);
  }
  if (const auto ids = parse_id_set(text, 1000))
    for (int id : *ids) FUZZ_CHECK(id >= 1 && id <= 1000);
  return 0;
}
