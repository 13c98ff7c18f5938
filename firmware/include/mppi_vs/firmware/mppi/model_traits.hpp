// What MppiCore (core.hpp) needs of a Model, all per block of L lanes (one
// lane per sample; x[i][l] is state row i of lane l):
//   static constexpr int kStateDim;
//   template <int L> void step(float (&x)[kStateDim][L], const float (&v)[6][L], float dt) const;
//   template <int L> void cost(const float (&x)[kStateDim][L], float (&q)[L]) const;
// and optionally, when the cost at x and the step out of x share work (the
// rotation of eq. 17 in PbvsModel), both in one pass, bit for bit the same:
//   static constexpr bool kFusesCostAndStep = true;
//   template <int L> void cost_then_step(float (&x)[kStateDim][L], float (&q)[L],
//                                        const float (&v)[6][L], float dt) const;
// and optionally an ancillary sequence for the proposal groups (proposals.hpp),
// the model's classical law rolled out in its own prediction from x0, the
// law itself a member whose twist bounds configure() tightens to g(v)'s:
//   static constexpr bool kHasAncillary = true;
//   AncillaryLaw ancillary;
//   template <int T> void ancillary_sequence(const float (&x0)[kStateDim], float dt,
//                                            float (&u)[T][6]) const;
// and, for a model whose state takes the controller's depth estimate
// (make_state's Z), so that an unusable estimate refuses the step:
//   static constexpr bool kUsesDepthEstimate = true;
// and optionally the joints measured each period, for a joint-limit term
// (joint_term.hpp):
//   static constexpr bool kHasJointTerm = true;
//   Status observe_joints(const afma6::Joints<double>& q);
#pragma once

#include <type_traits>

namespace mppi_vs::mppi {

/// True for a model that declares kFusesCostAndStep = true.
template <class M, class = void>
struct ModelFusesCostAndStep : std::false_type {};
template <class M>
struct ModelFusesCostAndStep<M, std::enable_if_t<M::kFusesCostAndStep>> : std::true_type {};

/// True for a model that declares kHasAncillary = true.
template <class M, class = void>
struct ModelHasAncillary : std::false_type {};
template <class M>
struct ModelHasAncillary<M, std::enable_if_t<M::kHasAncillary>> : std::true_type {};

/// True for a model that declares kUsesDepthEstimate = true.
template <class M, class = void>
struct ModelUsesDepthEstimate : std::false_type {};
template <class M>
struct ModelUsesDepthEstimate<M, std::enable_if_t<M::kUsesDepthEstimate>> : std::true_type {};

/// True for a model that declares kHasJointTerm = true.
template <class M, class = void>
struct ModelHasJointTerm : std::false_type {};
template <class M>
struct ModelHasJointTerm<M, std::enable_if_t<M::kHasJointTerm>> : std::true_type {};

}  // namespace mppi_vs::mppi
