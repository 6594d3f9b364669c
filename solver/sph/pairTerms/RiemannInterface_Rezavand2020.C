#include "RiemannInterface_Rezavand2020.H"

namespace sph
{

const RiemannInterface::Table& RiemannInterface::table()
{
    static const Table t("phaseInterface", {
        {paperType, {}, [](const Dictionary&) { return std::unique_ptr<Coefficients>(); }},
        Table::model<Coefficients>(),
    });
    return t;
}

std::unique_ptr<RiemannInterface::Coefficients> RiemannInterface::New(const Dictionary& sphSchemes)
{
    return table().select(sphSchemes, "phaseInterface", paperType, {"type"});
}

RiemannInterface::RiemannInterface(SolverData& d)
:   nPhases(d.phases.size()), phase(d.p.phase.data()), drho(d.p.drho.data())
{
    if (nPhases > maxPhases)
        throw FatalError("phaseInterface Rezavand2020: at most " + std::to_string(maxPhases) + " phases");
    for (std::size_t i = 0; i < nPhases; ++i)
        for (std::size_t j = 0; j < nPhases; ++j)
        {
            const double Zi = d.phases[i].rho0 * d.phases[i].c0, Zj = d.phases[j].rho0 * d.phases[j].c0;
            w2m1[i * nPhases + j] = 2.0 * Zj / (Zi + Zj) - 1.0;
        }
}

} // namespace sph
