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
    const Dictionary* r = sphSchemes.findDict("densityDiffusion");
    if (!r) return nullptr;
    const std::string type = r->getChoice("type", table().types());
    // keys of every type are known keys: a case switches `type` and keeps
    // the other type's coefficients (OpenFOAM habit)
    r->checkKeys(table().keys());
    return table().make(type, *r);
}

} // namespace sph
