#include "DensityReinitialisation.H"

#include "MlsReinit_ColagrossiLandrini2003.H"

namespace sph
{

const DensityReinitialisation::Table& DensityReinitialisation::table()
{
    static const Table t("densityReinitialisation", {
        Table::model<MlsReinit_ColagrossiLandrini2003>(),
        Table::model<NoReinitialisation>(),
    });
    return t;
}

std::unique_ptr<DensityReinitialisation> DensityReinitialisation::New(const Dictionary& sphSchemes)
{
    const Dictionary* r = sphSchemes.findDict("densityReinitialisation");
    if (!r) return table().make(MlsReinit_ColagrossiLandrini2003::typeName, Dictionary());
    const std::string type = r->getChoice("type", table().types());
    r->checkKeys(table().keys());
    return table().make(type, *r);
}

} // namespace sph
