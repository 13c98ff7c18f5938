// Dynamic counts of the Cortex-M7 instructions that the instruction count of
// QEMU's -icount does not price: the non-pipelined floating-point divides and
// square roots. Read from a QEMU log written with -d in_asm,exec,nochain: each
// translated block is listed once (in_asm) and then logged at every execution
// (exec; nochain stops QEMU from jumping block to block unlogged), so
// multiplying each block's contents by its executions gives what ran.
#pragma once

#include <cstdint>
#include <istream>
#include <map>
#include <string>
#include <vector>

namespace mppi_vs::sim {

/// Executed guest instructions, all of them and the long-latency kinds.
struct OpCounts {
  std::uint64_t instructions = 0;
  std::uint64_t fdiv32 = 0, fsqrt32 = 0;  ///< VDIV.F32, VSQRT.F32
  std::uint64_t fdiv64 = 0, fsqrt64 = 0;  ///< VDIV.F64, VSQRT.F64
  std::uint64_t idiv = 0;                 ///< SDIV, UDIV
};

/// The counts of the log, split into segments at each entry into a function
/// whose name starts with split_symbol (the image's printf: each report line
/// ends the work before it). Consecutive blocks of that function are one
/// entry. Segment 0 is the work before the first entry; segment i starts at
/// the i-th entry (the function's own work included). Other lines are skipped.
/// If by_address is given, it receives each guest instruction address's
/// counts over the whole log (the profile that m7-profile.sh maps onto source
/// lines).
std::vector<OpCounts> count_ops_by_segment(std::istream& log, const std::string& split_symbol,
                                           std::map<std::uint32_t, OpCounts>* by_address = nullptr);

/// Cortex-M7 cycles on a conservative model: one cycle per instruction, plus
/// the full latency of every divide and square root as a stall (16 cycles in
/// single precision, 30 in double: LLVM's Cortex-M7 scheduling model,
/// ARMScheduleM7.td), plus 12 for an integer divide (its worst case).
double m7_cycles(const OpCounts& c);

}  // namespace mppi_vs::sim
