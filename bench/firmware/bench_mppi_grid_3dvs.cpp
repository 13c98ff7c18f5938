// bench_mppi's K x T grid for MPPI-3DVS (bench_mppi.hpp).
#include "bench_mppi.hpp"

using namespace mppi_vs;
using mppi_vs::bench::BM_MppiStep;

MPPI_VS_GRID(mppi::Dvs3dModel);
