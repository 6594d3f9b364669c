// computePairRates for the WendlandC2 kernel (one translation unit per kernel:
// the 320 term lists of each compile in parallel)
#include "PairRatesImpl.H"

namespace sph
{
template void computePairRates<WendlandC2>(SolverData&, const WendlandC2&, const PairTermSelection&);
}
