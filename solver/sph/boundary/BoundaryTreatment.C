#include "BoundaryTreatment.H"

#include "DynamicBoundary_GomezGesteira2004.H"
#include "PressureInterpolationBoundary_Gong2016.H"

namespace sph
{

std::unique_ptr<BoundaryTreatment> makeBoundaryTreatment(BoundaryType t)
{
    if (t == BoundaryType::dynamic) return std::make_unique<DynamicBoundary_GomezGesteira2004>();
    return std::make_unique<PressureInterpolationBoundary_Gong2016>();
}

} // namespace sph
