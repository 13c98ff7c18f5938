#include "mppi_vs/sim/task.hpp"

#include <cmath>

namespace mppi_vs::sim {

namespace {
struct SchemeName {
  Scheme scheme;
  const char* name;
};
constexpr SchemeName kSchemeNames[] = {
    {Scheme::kClassicalIbvs, "c-ibvs"}, {Scheme::kClassical3dvs, "c-3dvs"}, {Scheme::kClassicalPbvs, "c-pbvs"},
    {Scheme::kMppiIbvs, "mppi-ibvs"},   {Scheme::kMppi3dvs, "mppi-3dvs"},   {Scheme::kMppiPbvs, "mppi-pbvs"},
};
}  // namespace

std::optional<Scheme> parse_scheme(const std::string& name) {
  for (const auto& s : kSchemeNames)
    if (name == s.name) return s.scheme;
  return std::nullopt;
}

const char* scheme_name(Scheme s) {
  for (const auto& n : kSchemeNames)
    if (n.scheme == s) return n.name;
  return "?";
}

bool is_mppi(Scheme s) { return s == Scheme::kMppiIbvs || s == Scheme::kMppi3dvs || s == Scheme::kMppiPbvs; }
bool is_image_based(Scheme s) { return s == Scheme::kClassicalIbvs || s == Scheme::kMppiIbvs; }

std::optional<Profile> parse_profile(const std::string& name) {
  if (name == "default") return Profile::kDefault;
  if (name == "paper") return Profile::kPaper;
  return std::nullopt;
}

void apply_profile(Profile profile, MppiSpec& m) {
  const MppiSpec d;
  const bool paper = profile == Profile::kPaper;
  m.keep_nominal_sample = !paper && d.keep_nominal_sample;
  m.antithetic = !paper && d.antithetic;
  m.joint_limit_term = !paper && d.joint_limit_term;
  m.image_term = !paper && d.image_term;
  m.ess_fraction = paper ? 0.0 : d.ess_fraction;
  m.lambda_min = d.lambda_min;
  m.lambda_max = d.lambda_max;
  m.ancillary_fraction = paper ? 0.0 : d.ancillary_fraction;
  m.brake_fraction = paper ? 0.0 : d.brake_fraction;
  m.ancillary_gain = d.ancillary_gain;
}

double effective_lambda(const TaskSpec& spec) {
  if (spec.lambda) return *spec.lambda;
  switch (spec.scheme) {
    case Scheme::kMppiIbvs: return mppi::kPaperLambdaIbvs;
    case Scheme::kMppi3dvs: return mppi::kPaperLambda3dvs;
    case Scheme::kMppiPbvs: return mppi::kPaperLambdaPbvs;
    case Scheme::kClassicalIbvs:
    case Scheme::kClassical3dvs:
    case Scheme::kClassicalPbvs: break;
  }
  return 0.5;
}

TwistBounds law_twist_bounds(const TaskSpec& spec) {
  return {std::fmin(afma6::kMaxTranslationSpeed<double>, spec.mppi.v_max),
          std::fmin(afma6::kMaxRotationSpeed<double>, spec.mppi.w_max)};
}

}  // namespace mppi_vs::sim
