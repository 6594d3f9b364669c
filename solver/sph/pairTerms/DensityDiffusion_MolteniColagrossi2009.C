#include "DensityDiffusion_MolteniColagrossi2009.H"

namespace sph
{

DensityDiffusion::Coefficients::Coefficients(const Dictionary& coeffs)
{
    delta = coeffs.getOrDefaultInRange<double>("delta", delta, 0.0, 1.0);
    hydrostatic = coeffs.getOrDefault<bool>("hydrostaticCorrection", hydrostatic);
}

const DensityDiffusion::Table& DensityDiffusion::table()
{
    static const Table t("densityDiffusion", {
        {"none", {}, [](const Dictionary&) { return std::unique_ptr<Coefficients>(); }},
        Table::model<Coefficients>(),
    });
    return t;
}

std::unique_ptr<DensityDiffusion::Coefficients> DensityDiffusion::New(const Dictionary& sphSchemes)
{
    // none when absent; keys of every type are known keys: a case switches
    // `type` and keeps the other type's coefficients (OpenFOAM habit)
    return table().select(sphSchemes, "densityDiffusion", "", {"type"});
}

} // namespace sph
