#include "DensityReinitialisation.H"

#include "LightPhaseSummation_Rezavand2020.H"
#include "MlsReinit_ColagrossiLandrini2003.H"

namespace sph
{

const DensityReinitialisation::Table& DensityReinitialisation::table()
{
    static const Table t("densityReinitialisation", {
        Table::model<MlsReinit_ColagrossiLandrini2003>(),
        Table::model<NoReinitialisation>(),
        Table::model<LightPhaseSummation_Rezavand2020>(),
    });
    return t;
}

std::unique_ptr<DensityReinitialisation> DensityReinitialisation::New(const Dictionary& sphSchemes)
{
    return table().select(sphSchemes, "densityReinitialisation", MlsReinit_ColagrossiLandrini2003::typeName, {"type"});
}

} // namespace sph
