// A candidate for a cheaper normal generator (#22), measured against the
// Box-Muller transform of gaussian.hpp before any bits change: an inverse CDF
// from a table, exactly specified so that every target could give the same
// bits. Per 32-bit word: the sign from bit 31, u = (2 n + 1) 2^-25 in (0, 1/2)
// from bits 8..30 (exact in float), and x = a[i] + f b[i], the linear
// interpolation of Phi^-1(1 - u) in the cell i that the float bits of u select
// (its octave and top 5 mantissa bits: 24 octaves x 32 cells), f the rest of
// the mantissa. Its CDF is within 1.6e-5 of Phi everywhere (20x below what a
// Kolmogorov-Smirnov test over 10^7 draws resolves); it ends at 5.42 sigma.
// The table is computed here in double; a firmware version would commit it
// as hex literals. Results: bench/RESULTS.md (2026-12-20, "the normal draw").
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <cstring>

#include "mppi_vs/firmware/mppi/gaussian.hpp"

namespace {
constexpr int kCellBits = 5;
constexpr int kCells = 24 << kCellBits;

// Phi^-1(1 - u) for u in (0, 1/2] by Newton's method on erfc, in double.
double upper_quantile(double u) {
  double x = std::sqrt(-2.0 * std::log(u));  // a start above the root
  for (int i = 0; i < 60; ++i) {
    const double tail = 0.5 * std::erfc(x / std::sqrt(2.0));
    const double density = std::exp(-0.5 * x * x) / std::sqrt(2.0 * 3.14159265358979323846);
    const double step = (tail - u) / density;
    x += step;
    if (std::fabs(step) < 1e-15 * (1.0 + x)) break;
  }
  return x;
}

struct NormalTable {
  alignas(64) float a[kCells];
  alignas(64) float b[kCells];
  NormalTable() {
    for (int i = 0; i < kCells; ++i) {
      const int octave = -25 + (i >> kCellBits), cell = i & ((1 << kCellBits) - 1);
      const double lo = std::ldexp(1.0 + cell / double{1 << kCellBits}, octave);
      const double hi = std::ldexp(1.0 + (cell + 1) / double{1 << kCellBits}, octave);
      const double xa = upper_quantile(lo), xb = hi < 0.5 ? upper_quantile(hi) : 0.0;
      a[i] = static_cast<float>(xa);
      b[i] = static_cast<float>(xb - xa);
    }
  }
};
const NormalTable kTable;

// The same streams as GaussianLanes; two normals per 64-bit draw, one from
// each half, in two loops so that the second runs on 32-bit lanes only.
template <int L>
struct TableLanes {
  alignas(64) std::uint64_t s0[L];
  alignas(64) std::uint64_t s1[L];

  template <int N, int P>
  void next_pairs_first(float (&z)[2 * P][N]) {
    alignas(64) std::uint32_t w[2 * P][N];
    for (int l = 0; l < N; ++l)
      for (int p = 0; p < P; ++p) {
        const std::uint64_t r = mppi_vs::xorshift128plus_next(s0[l], s1[l]);
        w[2 * p][l] = static_cast<std::uint32_t>(r >> 32);
        w[2 * p + 1][l] = static_cast<std::uint32_t>(r);
      }
    for (int j = 0; j < 2 * P; ++j)
      for (int l = 0; l < N; ++l) {
        const std::uint32_t word = w[j][l];
        const std::uint32_t n = (word >> 8) & 0x7FFFFFu;
        const float u = static_cast<float>(static_cast<std::int32_t>(2u * n + 1u)) * 0x1.0p-25f;
        std::uint32_t bits;
        std::memcpy(&bits, &u, sizeof bits);
        const std::uint32_t cell = (bits >> (23 - kCellBits)) - (102u << kCellBits);
        const float f =
            static_cast<float>(static_cast<std::int32_t>(bits & ((1u << (23 - kCellBits)) - 1u))) * 0x1.0p-18f;
        const float x = kTable.a[cell] + f * kTable.b[cell];
        std::uint32_t xb;
        std::memcpy(&xb, &x, sizeof xb);
        xb ^= word & 0x80000000u;  // the sign
        std::memcpy(&z[j][l], &xb, sizeof xb);
      }
  }
};

// N of the 16 lanes draw 3 pairs (a rollout step's 6 normals): N = 16 as
// without antithetic pairs, N = 8 as with them.
template <class G, int N>
void BM_NormalDraw(benchmark::State& state) {
  G g;
  for (int l = 0; l < 16; ++l) {
    std::uint64_t s = 1000u + static_cast<std::uint64_t>(l);
    g.s0[l] = mppi_vs::splitmix64(s);
    g.s1[l] = mppi_vs::splitmix64(s) | 1u;
  }
  alignas(64) float z[6][N];
  for (auto _ : state) {  // NOLINT(clang-analyzer-deadcode.DeadStores): the benchmark loop idiom
    g.template next_pairs_first<N, 3>(z);
    benchmark::DoNotOptimize(z);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * 6 * N);  // normal numbers
}
}  // namespace

BENCHMARK_TEMPLATE(BM_NormalDraw, mppi_vs::mppi::GaussianLanes<16>, 16);
BENCHMARK_TEMPLATE(BM_NormalDraw, TableLanes<16>, 16);
BENCHMARK_TEMPLATE(BM_NormalDraw, mppi_vs::mppi::GaussianLanes<16>, 8);
BENCHMARK_TEMPLATE(BM_NormalDraw, TableLanes<16>, 8);
