#include "mppi_vs/qemu_op_count.hpp"

#include <cstdlib>
#include <unordered_map>
#include <utility>

namespace mppi_vs::sim {
namespace {

// One in_asm line, "0x000012ab:  eeb0 0a40  vmov.f32 s0, s1": the mnemonic is
// the first word after the encoding (two spaces, hex halfwords, two spaces).
void count_instruction(const std::string& line, OpCounts& c) {
  ++c.instructions;
  const std::size_t colon = line.find(':');
  if (colon == std::string::npos) return;
  std::size_t p = line.find_first_not_of(' ', colon + 1);
  p = p == std::string::npos ? p : line.find("  ", p);  // skip the encoding
  p = p == std::string::npos ? p : line.find_first_not_of(' ', p);
  if (p == std::string::npos) return;
  const std::size_t end = line.find_first_of(" \t", p);
  const std::string op = line.substr(p, end == std::string::npos ? std::string::npos : end - p);
  if (op.rfind("vdiv.f32", 0) == 0)
    ++c.fdiv32;
  else if (op.rfind("vsqrt.f32", 0) == 0)
    ++c.fsqrt32;
  else if (op.rfind("vdiv.f64", 0) == 0)
    ++c.fdiv64;
  else if (op.rfind("vsqrt.f64", 0) == 0)
    ++c.fsqrt64;
  else if (op.rfind("sdiv", 0) == 0 || op.rfind("udiv", 0) == 0)
    ++c.idiv;
}

void add(OpCounts& to, const OpCounts& c, std::uint64_t times = 1) {
  to.instructions += times * c.instructions;
  to.fdiv32 += times * c.fdiv32;
  to.fsqrt32 += times * c.fsqrt32;
  to.fdiv64 += times * c.fdiv64;
  to.fsqrt64 += times * c.fsqrt64;
  to.idiv += times * c.idiv;
}

// A translated block: its totals and, for the profile, each instruction's
// guest address and kind, and how often the block ran.
struct Listing {
  OpCounts total;
  std::vector<std::pair<std::uint32_t, OpCounts>> instructions;
  std::uint64_t executions = 0;
};

}  // namespace

std::vector<OpCounts> count_ops_by_segment(std::istream& log, const std::string& split_symbol,
                                           std::map<std::uint32_t, OpCounts>* by_address) {
  // A block is known by its host code address, the first field of its exec
  // line ("Trace 0: 0x7f8204000100 [00800408/000009a4/00000110/ff020200] sym");
  // the in_asm listing comes just before the block's first execution. A host
  // address QEMU reuses after flushing its code cache gets a new listing.
  std::vector<Listing> listings;
  std::unordered_map<std::uint64_t, std::size_t> blocks;  // host address -> listing
  std::vector<OpCounts> segments(1);
  Listing listing;
  bool in_listing = false, have_listing = false, in_split = false;
  std::string line;
  while (std::getline(log, line)) {
    if (line.rfind("IN:", 0) == 0) {
      listing = Listing{};
      in_listing = true;
      continue;
    }
    if (in_listing) {
      if (line.rfind("0x", 0) == 0) {
        OpCounts one;
        count_instruction(line, one);
        add(listing.total, one);
        if (by_address)
          listing.instructions.emplace_back(static_cast<std::uint32_t>(std::strtoul(line.c_str(), nullptr, 16)), one);
        continue;
      }
      in_listing = false;
      have_listing = true;
    }
    if (line.rfind("Trace ", 0) != 0) continue;
    const std::size_t p = line.find("0x"), rb = line.find("] ");
    if (p == std::string::npos) continue;
    const std::uint64_t key = std::strtoull(line.c_str() + p, nullptr, 16);
    if (have_listing) {
      blocks[key] = listings.size();
      listings.push_back(std::move(listing));
      listing = Listing{};
      have_listing = false;
    }
    const bool split = rb != std::string::npos && line.compare(rb + 2, split_symbol.size(), split_symbol) == 0;
    if (split && !in_split) segments.emplace_back();
    in_split = split;
    const auto it = blocks.find(key);
    if (it == blocks.end()) continue;
    Listing& l = listings[it->second];
    add(segments.back(), l.total);
    ++l.executions;
  }
  if (by_address)
    for (const Listing& l : listings)
      for (const auto& [address, one] : l.instructions) add((*by_address)[address], one, l.executions);
  return segments;
}

double m7_cycles(const OpCounts& c) {
  const double f32 = static_cast<double>(c.fdiv32 + c.fsqrt32), f64 = static_cast<double>(c.fdiv64 + c.fsqrt64);
  return static_cast<double>(c.instructions) + 15.0 * f32 + 29.0 * f64 + 11.0 * static_cast<double>(c.idiv);
}

}  // namespace mppi_vs::sim
