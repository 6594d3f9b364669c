#include "SpongeLayers.H"

#include <algorithm>
#include <cmath>

namespace sph
{

SpongeLayers::Zone SpongeLayers::makeZone(const std::string& name, Vector2 min, Vector2 max,
                                          Vector2 towards, double strength)
{
    Zone z;
    z.name = name;
    z.min = min;
    z.max = max;
    const double n = std::hypot(towards[0], towards[1]);
    z.towards = {towards[0] / n, towards[1] / n};
    z.strength = strength;
    // the box's extent along t: the range of t.r over its four corners
    double lo = 0.0, hi = 0.0;
    bool first = true;
    for (const double x : {min[0], max[0]})
        for (const double y : {min[1], max[1]})
        {
            const double p = z.towards[0] * x + z.towards[1] * y;
            lo = first ? p : std::min(lo, p);
            hi = first ? p : std::max(hi, p);
            first = false;
        }
    z.s0 = lo;
    z.width = hi - lo;
    return z;
}

SpongeLayers SpongeLayers::fromDictionary(const Dictionary& d)
{
    SpongeLayers s;
    for (const std::string& name : d.keys())
    {
        if (!d.isDict(name))
            d.fatal(name, "expected a zone sub-dictionary: " + name
                          + " { box ((xmin ymin) (xmax ymax)); towards (x y); strength beta; }");
        const Dictionary& z = d.subDict(name);
        z.checkKeys({"box", "min", "max", "towards", "strength"});

        Vector2 min, max;
        std::string boxKey;   // the key an error about the box names
        if (z.found("box"))
        {
            if (z.found("min") || z.found("max"))
                z.fatal("box", "give either 'box' or 'min' and 'max', not both");
            const auto corners = z.get<std::vector<Vector2>>("box");
            if (corners.size() != 2)
                z.fatal("box", "expected two corners ((xmin ymin) (xmax ymax)), found "
                               + std::to_string(corners.size()));
            min = corners[0];
            max = corners[1];
            boxKey = "box";
        }
        else
        {
            if (!z.found("min") && !z.found("max"))
                z.fatal("box", "missing: give the zone's box ((xmin ymin) (xmax ymax)), or 'min' and 'max'");
            min = z.get<Vector2>("min");   // FatalError if one of the two is missing
            max = z.get<Vector2>("max");
            boxKey = "max";
        }
        if (!(std::isfinite(min[0]) && std::isfinite(min[1]) && std::isfinite(max[0]) && std::isfinite(max[1])))
            z.fatal(boxKey, "the corners must be finite");
        if (!(max[0] > min[0] && max[1] > min[1]))
            z.fatal(boxKey, "the second corner (" + formatNumber(max[0]) + " " + formatNumber(max[1])
                            + ") must be above and to the right of the first (" + formatNumber(min[0]) + " "
                            + formatNumber(min[1]) + ")");

        const Vector2 t = z.get<Vector2>("towards");
        const double tn = std::hypot(t[0], t[1]);
        if (!(std::isfinite(tn) && tn > 0.0))
            z.fatal("towards", "must be a non-zero vector (x y): the direction in which the damping grows");

        const double strength = z.get<double>("strength");
        if (!(std::isfinite(strength) && strength >= 0.0))
            z.fatal("strength", "value " + formatNumber(strength)
                                + " out of range: expected a damping rate >= 0 [1/s]");

        s.add(makeZone(name, min, max, t, strength));
    }
    return s;
}

} // namespace sph
