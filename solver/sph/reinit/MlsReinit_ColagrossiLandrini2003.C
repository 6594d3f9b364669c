#include "MlsReinit_ColagrossiLandrini2003.H"

#include "Kernels.H"

namespace sph
{

MlsReinit_ColagrossiLandrini2003::MlsReinit_ColagrossiLandrini2003(const Dictionary& coeffs)
{
    interval_ = coeffs.getOrDefaultInRange<int>("interval", interval_, 1, 1000000);
}

void MlsReinit_ColagrossiLandrini2003::apply(SolverData& d)
{
    withKernel(d.schemes.kernel, d.schemes.h, [&](const auto& K) { mlsReinitialise(d, K, buf_); });
}

} // namespace sph
