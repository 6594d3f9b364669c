#include "RigidBodies.H"

#include "Error.H"

#include <cmath>

namespace sph
{

RigidBodies RigidBodies::read(const std::filesystem::path& caseDir, const std::vector<std::string>& groupNames)
{
    const auto file = caseDir / "constant" / "motionProperties";
    if (!std::filesystem::exists(file)) return {};
    return fromDictionary(Dictionary::read(file), groupNames, caseDir);
}

RigidBodies RigidBodies::fromDictionary(const Dictionary& dict, const std::vector<std::string>& groupNames,
                                        const std::filesystem::path& caseDir)
{
    RigidBodies rb;
    const Dictionary* bodies = dict.findDict("bodies");
    if (!bodies) return rb;
    std::vector<char> taken(groupNames.size(), 0);
    for (const auto& name : bodies->keys())
    {
        if (!bodies->isDict(name))
            bodies->fatal(name, "expected a body sub-dictionary { patches (...); centreOfMass (x y); dofs (y); ... }");
        if (rb.bodies_.size() == maxRigidBodies)
            bodies->fatal(name, "more than " + std::to_string(maxRigidBodies)
                                    + " rigid bodies; join bodies that move together into one (a body may "
                                      "have several patches)");
        const Dictionary& d = bodies->subDict(name);
        Body b;
        b.name = name;
        b.groups.assign(groupNames.size(), 0);
        const auto patches = d.get<std::vector<std::string>>("patches");
        if (patches.empty()) d.fatal("patches", "a body needs at least one patch");
        for (const auto& pn : patches)
        {
            bool found = false;
            for (std::size_t g = 0; g < groupNames.size(); ++g)
            {
                if (groupNames[g] != pn) continue;
                if (taken[g]) d.fatal("patches", "patch '" + pn + "' already belongs to another body");
                b.groups[g] = taken[g] = 1;
                found = true;
            }
            if (!found)
            {
                std::string list;
                for (const auto& gn : groupNames) list += " " + gn;
                d.fatal("patches", "no wall or body patch '" + pn + "'; patches in 0/particles.h5:" + list);
            }
        }
        b.X0 = d.get<Vector2>("centreOfMass");
        if (d.found("motion"))
        {
            d.checkKeys({"patches", "centreOfMass", "motion"});
            b.prescribed = true;
            b.motion = PrescribedMotion::fromMotionDict(d.subDict("motion"), groupNames, caseDir, false);
            b.motion.moveOnly(b.groups);
        }
        else
        {
            d.checkKeys({"patches", "centreOfMass", "dofs", "mass", "momentOfInertia", "velocity",
                         "angularVelocity"});
            if (!d.found("dofs"))
                d.fatal("dofs", "give the free degrees of freedom, any of (x y rotation), or () for a held "
                                "body; or a prescribed 'motion { ... }'");
            for (const auto& dof : d.get<std::vector<std::string>>("dofs"))
            {
                if (dof == "x") b.freeX = true;
                else if (dof == "y") b.freeY = true;
                else if (dof == "rotation") b.freeRotation = true;
                else d.fatal("dofs", "unknown degree of freedom '" + dof + "'; valid: x y rotation");
            }
            if (b.freeX || b.freeY) b.mass = d.getInRange<double>("mass", 1e-300, 1e300);
            else if (d.found("mass")) b.mass = d.getInRange<double>("mass", 1e-300, 1e300);
            if (b.freeRotation) b.inertia = d.getInRange<double>("momentOfInertia", 1e-300, 1e300);
            else if (d.found("momentOfInertia")) b.inertia = d.getInRange<double>("momentOfInertia", 1e-300, 1e300);
            b.V0 = d.getOrDefault<Vector2>("velocity", Vector2{0, 0});
            b.omega0 = d.getOrDefault<double>("angularVelocity", 0.0);
            if ((!b.freeX && b.V0[0] != 0.0) || (!b.freeY && b.V0[1] != 0.0) || (!b.freeRotation && b.omega0 != 0.0))
                d.fatal(d.found("velocity") && ((!b.freeX && b.V0[0] != 0.0) || (!b.freeY && b.V0[1] != 0.0))
                            ? "velocity" : "angularVelocity",
                        "an initial velocity along a held degree of freedom; free it in 'dofs' or use a "
                        "prescribed 'motion { type constantVelocity; ... }'");
        }
        rb.bodies_.push_back(std::move(b));
    }
    return rb;
}

std::vector<char> RigidBodies::bodyGroups(std::size_t nGroups) const
{
    std::vector<char> g(nGroups, 0);
    for (const auto& b : bodies_)
        for (std::size_t i = 0; i < nGroups && i < b.groups.size(); ++i)
            if (b.groups[i]) g[i] = 1;
    return g;
}

void RigidBodies::setPrescribedState(SolverData& d, std::size_t j, double t) const
{
    const Body& b = bodies_[j];
    BodyState& s = d.bodies[j];
    const RigidState m = b.motion.state(t), m0 = b.motion.state(0.0);
    const RigidMap f = b.motion.frameAt(t);
    s.X = f.toLab(b.X0);
    s.theta = m.theta - m0.theta;
    // rigid map about the moving origin c: the centre's velocity V + omega x (X - c)
    const double rx = s.X[0] - f.c[0], ry = s.X[1] - f.c[1];
    s.V = {m.V[0] - m.omega * ry, m.V[1] + m.omega * rx};
    s.omega = m.omega;
    s.A = {m.A[0] - m.alpha * ry - m.omega * m.omega * rx, m.A[1] + m.alpha * rx - m.omega * m.omega * ry};
    s.alpha = m.alpha;
}

void RigidBodies::setParticleKinematics(SolverData& d, std::size_t j, double dtHalf) const
{
    const Body& b = bodies_[j];
    const BodyState& s = d.bodies[j];
    // free bodies: V^{n+1/2} + dt/2 A^n, the same prediction as the fluid's u^n
    const double vx = s.V[0] + (s.free ? dtHalf * s.A[0] : 0.0);
    const double vy = s.V[1] + (s.free ? dtHalf * s.A[1] : 0.0);
    const double w = s.omega + (s.free ? dtHalf * s.alpha : 0.0);
    auto& P = d.p;
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        if (P.isFluid(i)) continue;
        const auto g = static_cast<std::size_t>(P.group[i]);
        if (g >= b.groups.size() || !b.groups[g]) continue;
        const double rx = P.x[i] - s.X[0], ry = P.y[i] - s.X[1];
        P.u[i] = vx - w * ry;
        P.v[i] = vy + w * rx;
        P.ax[i] = s.A[0] - s.alpha * ry - s.omega * s.omega * rx;
        P.ay[i] = s.A[1] + s.alpha * rx - s.omega * s.omega * ry;
    }
}

void RigidBodies::init(SolverData& d)
{
    d.bodies.assign(bodies_.size(), BodyState{});
    d.bodyOfGroup.assign(d.info.groupNames.size(), -1);
    for (std::size_t j = 0; j < bodies_.size(); ++j)
    {
        const Body& b = bodies_[j];
        for (std::size_t g = 0; g < b.groups.size() && g < d.bodyOfGroup.size(); ++g)
            if (b.groups[g]) d.bodyOfGroup[g] = static_cast<int>(j);
        BodyState& s = d.bodies[j];
        s.name = b.name;
        s.free = !b.prescribed;
        if (b.prescribed)
        {
            setPrescribedState(d, j, d.info.time);
        }
        else
        {
            const BodyRestart* r = nullptr;
            for (const auto& br : d.info.bodies)
                if (br.name == b.name) r = &br;
            if (r)
            {
                // a restart: the particles' velocities and accelerations are
                // those of the state file already (predicted to level n)
                s.X = {r->x, r->y};
                s.theta = r->theta;
                s.V = {r->u, r->v};
                s.omega = r->omega;
                s.A = {r->ax, r->ay};
                s.alpha = r->alpha;
                continue;
            }
            s.X = b.X0;
            s.V = b.V0;
            s.omega = b.omega0;
            // until the first step: gravity on the free directions
            s.A = {b.freeX ? d.g[0] : 0.0, b.freeY ? d.g[1] : 0.0};
            s.alpha = 0.0;
        }
        setParticleKinematics(d, j, 0.0);
    }
    for (const auto& br : d.info.bodies)
    {
        bool known = false;
        for (const auto& b : bodies_) known = known || (b.name == br.name && !b.prescribed);
        if (!known)
            throw FatalError("the state file has rigid body '" + br.name + "' but constant/motionProperties "
                             "has no free body of that name under 'bodies': add it back, or restart from a "
                             "state file of makeBoundaryParticles");
    }
    d.info.bodies.clear();
    for (const auto& s : d.bodies)
        if (s.free)
            d.info.bodies.push_back({s.name, s.X[0], s.X[1], s.theta, s.V[0], s.V[1], s.omega, s.A[0], s.A[1], s.alpha});
}

void RigidBodies::collectLoads(SolverData& d) const
{
    const std::size_t nb = bodies_.size();
    if (nb == 0) return;
    const std::vector<double> sum = d.sumLoadShares(0, nb);
    for (std::size_t j = 0; j < nb; ++j)
    {
        setReactionLoad(d.bodies[j], sum.data() + bodyLoad::size * j);
        d.bodies[j].haveLoad = true;
    }
}

void RigidBodies::advance(SolverData& d, double t, double dt, double dtAvg) const
{
    if (bodies_.empty()) return;
    auto& P = d.p;
    d.info.bodies.clear();
    for (std::size_t j = 0; j < bodies_.size(); ++j)
    {
        const Body& b = bodies_[j];
        BodyState& s = d.bodies[j];
        const Vector2 Xold = s.X;
        double dth;
        if (b.prescribed)
        {
            const double th0 = s.theta;
            setPrescribedState(d, j, t + dt);
            dth = s.theta - th0;
        }
        else
        {
            const double fx = s.forcePressure[0] + s.forceViscous[0];
            const double fy = s.forcePressure[1] + s.forceViscous[1];
            const double mz = s.momentPressure + s.momentViscous;
            s.A = {b.freeX ? fx / b.mass + d.g[0] : 0.0, b.freeY ? fy / b.mass + d.g[1] : 0.0};
            s.alpha = b.freeRotation ? mz / b.inertia : 0.0;
            s.V[0] += dtAvg * s.A[0];                      // eq. (12) for the body
            s.V[1] += dtAvg * s.A[1];
            s.omega += dtAvg * s.alpha;
            s.X = {s.X[0] + dt * s.V[0], s.X[1] + dt * s.V[1]};   // eq. (13)
            dth = dt * s.omega;
            s.theta += dth;
            d.info.bodies.push_back({s.name, s.X[0], s.X[1], s.theta, s.V[0], s.V[1], s.omega, s.A[0], s.A[1],
                                     s.alpha});
        }
        // particles: r <- X^{n+1} + R(dtheta) (r - X^n)
        const double c = std::cos(dth), sn = std::sin(dth);
        for (std::size_t i = 0; i < P.size(); ++i)
        {
            if (P.isFluid(i)) continue;
            const auto g = static_cast<std::size_t>(P.group[i]);
            if (g >= b.groups.size() || !b.groups[g]) continue;
            double rx = P.x[i] - Xold[0], ry = P.y[i] - Xold[1];
            P.x[i] = s.X[0] + c * rx - sn * ry;
            P.y[i] = s.X[1] + sn * rx + c * ry;
            rx = P.wx[i] - Xold[0]; ry = P.wy[i] - Xold[1];
            P.wx[i] = s.X[0] + c * rx - sn * ry;
            P.wy[i] = s.X[1] + sn * rx + c * ry;
            const double nx = P.nx[i], ny = P.ny[i];
            P.nx[i] = c * nx - sn * ny;
            P.ny[i] = sn * nx + c * ny;
        }
        setParticleKinematics(d, j, 0.5 * dt);
    }
}

} // namespace sph
