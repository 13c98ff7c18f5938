// The cross-target hash sweep over the MPPI models that configs.hpp leaves
// out: MPPI-IBVS CASE #1, #2, #3, MPPI-3DVS, and MPPI-PBVS without a
// visibility term, with eq. 17 and with eq. 18, each at the embedded size
// with its Table I temperature, replayed over the recorded task #113 frames.
// The frames come from the CASE #0 run, so these commands are not closed-loop
// runs of their schemes: the point is that every lane kernel gives the same
// bits on x86-64, aarch64 and the Cortex-M7 (each vectorizes them its own
// way, the M7 not at all).
#pragma once

#include <type_traits>

#include "mppi_vs/firmware/mppi/dvs3d_model.hpp"
#include "mppi_vs/firmware/mppi/pbvs_model.hpp"
#include "mppi_vs/scenario/configs.hpp"

namespace mppi_vs::scenario {

enum class SweepScheme : int { kIbvsCase1, kIbvsCase2, kIbvsCase3, kDvs3d, kPbvsNone, kPbvsEq17, kPbvsEq18 };
inline constexpr int kSweepSchemes = static_cast<int>(SweepScheme::kPbvsEq18) + 1;  // one past the last enumerator

inline const char* sweep_name(SweepScheme s) {
  constexpr const char* kNames[kSweepSchemes] = {"ibvs_case1", "ibvs_case2", "ibvs_case3", "3dvs",
                                                 "pbvs_none",  "pbvs_eq17",  "pbvs_eq18"};
  const int i = static_cast<int>(s);
  return i >= 0 && i < kSweepSchemes ? kNames[i] : "?";
}

/// The controller type of a sweep model: the embedded size, one worker.
template <class Model>
using SweepController = mppi::MppiController<Model, kEmbeddedSamples, kEmbeddedHorizon, 1>;

/// Calls f(model, params) with scheme s's model set on the target (paper
/// camera) and its Table I parameters (the model's kPaperLambda, seed 1), and
/// returns what f returns. f is generic over the model type, so that the
/// caller chooses where the controller lives.
template <class F>
auto with_sweep_model(SweepScheme s, const Target& target, F&& f) {
  const auto cam = CameraIntrinsics<float>::paper();
  const VisualTarget<float> t = target_of(target);
  mppi::MppiParams p = mppi::paper_params();
  switch (s) {
    case SweepScheme::kIbvsCase1:
    case SweepScheme::kIbvsCase2:
    case SweepScheme::kIbvsCase3: {
      const InteractionCase c = s == SweepScheme::kIbvsCase1   ? InteractionCase::kCurrentDesiredDepth
                                : s == SweepScheme::kIbvsCase2 ? InteractionCase::kDesired
                                                               : InteractionCase::kMean;
      return f(mppi::make_ibvs_model(t, cam, c), p);
    }
    case SweepScheme::kDvs3d: {
      mppi::Dvs3dModel m;
      m.set_target(t);
      p.lambda = static_cast<float>(decltype(m)::kPaperLambda);
      return f(m, p);
    }
    case SweepScheme::kPbvsNone: {
      mppi::PbvsModel<mppi::PbvsVisibility::kNone> m;
      m.set_target(t, cam);
      p.lambda = static_cast<float>(decltype(m)::kPaperLambda);
      return f(m, p);
    }
    case SweepScheme::kPbvsEq17: {
      mppi::PbvsModel<mppi::PbvsVisibility::kEq17> m;
      m.set_target(t, cam);
      p.lambda = static_cast<float>(decltype(m)::kPaperLambda);
      return f(m, p);
    }
    case SweepScheme::kPbvsEq18:
    default: {  // and an out-of-range value (sweep_name gives "?")
      mppi::PbvsModel<mppi::PbvsVisibility::kEq18> m;
      m.set_target(t, cam);
      p.lambda = static_cast<float>(decltype(m)::kPaperLambda);
      return f(m, p);
    }
  }
}

/// Configures c with the model and parameters and replays n steps (clock as
/// in replay()); a configuration that fails is the result's status.
template <class Model, class Clock>
ReplayResult replay_sweep_model(SweepController<Model>& c, const Model& m, const mppi::MppiParams& p, const Step* steps,
                                int n, Clock&& clock) {
  ReplayResult r;
  r.status = c.configure(p, m, CameraIntrinsics<float>::paper());
  if (r.status != Status::kOk) return r;
  return replay(c, steps, n, clock);
}

}  // namespace mppi_vs::scenario
