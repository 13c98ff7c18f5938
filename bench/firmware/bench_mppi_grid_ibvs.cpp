// bench_mppi's K x T grid for MPPI-IBVS CASE #0 (bench_mppi.hpp).
#include "bench_mppi.hpp"

using namespace mppi_vs;
using mppi_vs::bench::BM_MppiStep;

MPPI_VS_GRID(mppi::IbvsModel);
