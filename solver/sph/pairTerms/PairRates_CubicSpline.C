// computePairRates for the CubicSpline kernel (one translation unit per kernel:
// the 320 term lists of each compile in parallel)
#include "PairRatesImpl.H"

namespace sph
{
template void computePairRates<CubicSpline>(SolverData&, const CubicSpline&, const PairTermSelection&);
}
