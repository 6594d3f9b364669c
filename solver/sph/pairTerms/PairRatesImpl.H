/*---------------------------------------------------------------------------*\
  twoPhaseSph: PairRatesImpl

  computePairRates: from the run-time selection to the compile-time list of
  terms. Each choice adds its term to the list or not (compose), in the
  order in which the loop calls them (PairLoop.H says why order matters);
  the loop is instantiated for each list. Included only by the per-kernel
  translation units PairRates_<kernel>.C.
\*---------------------------------------------------------------------------*/
#pragma once

#include "ArtificialViscosity_Monaghan1992.H"
#include "Continuity_ColagrossiLandrini2003.H"
#include "DensityDiffusion_MolteniColagrossi2009.H"
#include "LaminarViscosity_Morris1997.H"
#include "LightPhaseCount_Rezavand2020.H"
#include "PairLoop.H"
#include "PairRates.H"
#include "PressureGradient_ColagrossiLandrini2003.H"
#include "WallLoads.H"
#include "RiemannInterface_Rezavand2020.H"
#include "ViscositySwitch_ColagrossiLandrini2003.H"
#include "WallPhaseStatesTerm.H"
#include "Xsph_Monaghan1994.H"

#include <stdexcept>
#include <tuple>
#include <type_traits>

namespace sph
{

namespace pairRatesDetail
{

//- A choice of the list: its term, or none
template<class Make>
struct Optional { bool on; Make make; };
template<class Make>
struct Always { Make make; };
template<class MakeA, class MakeB>
struct Either { bool a; MakeA makeA; MakeB makeB; };

//- A choice that exists only in the lists that already hold a term of type
//  Needs (the Riemann interface: only with several phases), so that it does
//  not double the lists that cannot select it
template<class Needs, class Make>
struct OptionalWith { bool on; Make make; };

struct None {};

template<class T, class Tuple> struct Holds;
template<class T, class... Ts> struct Holds<T, std::tuple<Ts...>> : std::bool_constant<(std::is_same_v<T, Ts> || ...)> {};

template<class Make, class G> void visit(const Optional<Make>& o, G&& g) { if (o.on) g(o.make()); else g(None{}); }
template<class Make, class G> void visit(const Always<Make>& o, G&& g) { g(o.make()); }
template<class A, class B, class G> void visit(const Either<A, B>& o, G&& g)
{
    if (o.a) g(o.makeA()); else g(o.makeB());
}

template<class F, class Tuple>
void compose(F&& f, Tuple&& terms)
{
    std::apply(f, terms);
}

//- f(terms...) with the terms of every choice that is on, in order
template<class F, class Tuple, class Choice, class... Rest>
void compose(F&& f, Tuple&& terms, const Choice& choice, const Rest&... rest)
{
    visit(choice, [&](auto&& term) {
        if constexpr (std::is_same_v<std::decay_t<decltype(term)>, None>)
            compose(f, std::move(terms), rest...);
        else
            compose(f, std::tuple_cat(std::move(terms), std::make_tuple(std::move(term))), rest...);
    });
}

template<class F, class Tuple, class Needs, class Make, class... Rest>
void compose(F&& f, Tuple&& terms, const OptionalWith<Needs, Make>& choice, const Rest&... rest)
{
    if constexpr (Holds<Needs, std::decay_t<Tuple>>::value)
        compose(f, std::forward<Tuple>(terms), Optional<Make>{choice.on, choice.make}, rest...);
    else
    {
        if (choice.on) throw std::logic_error("computePairRates: a term selected without the term it needs");
        compose(f, std::forward<Tuple>(terms), rest...);
    }
}

} // namespace pairRatesDetail

template<class Kernel>
void computePairRates(SolverData& d, const Kernel& K, const PairTermSelection& s)
{
    using namespace pairRatesDetail;
    const double h = K.h;
    const ArtificialViscosity::Coefficients& av = *s.viscosity;
    const auto makeRiemann = [&] { return RiemannInterface(d); };
    const auto makeCount = [&] { return LightPhaseCount<Kernel>(K, *s.lightCount); };
    const WallMirrorState mirrorState(d);   // boundary mirrorPressure
    const WallMirrorState* mirror = s.mirrorWallPressure ? &mirrorState : nullptr;
    compose([&](const auto&... terms) { pairLoop(d, K, terms...); }, std::tuple<>{},
            Optional{s.wallPhaseStates, [&] { return WallPhaseStatesTerm(d); }},
            Either{s.wallContinuity, [&] { return ContinuityWithWalls(d); }, [&] { return Continuity(d, s.mirrorWallVelocity, mirror); }},
            Always{[&] { return ArtificialViscosity(d, h, av, s.noSlipWalls); }},
            Optional{s.laminar != nullptr, [&] { return LaminarViscosity(d, h, *s.laminar, s.noSlipWalls); }},
            Always{[&] { return PressureGradient(d); }},
            OptionalWith<WallPhaseStatesTerm, decltype(makeRiemann)>{s.riemannInterface != nullptr, makeRiemann},
            Optional{s.wallLoads, [&] { return WallLoads(d); }},
            Optional{av.switched(), [&] { return ViscositySwitch(h, s.kNext); }},
            Optional{s.diffusion != nullptr, [&] { return DensityDiffusion(d, h, *s.diffusion); }},
            Optional{s.xsph && s.xsph->active(), [&] { return Xsph<Kernel>(d, K, *s.xsph); }},
            OptionalWith<WallPhaseStatesTerm, decltype(makeCount)>{s.lightCount != nullptr, makeCount});
}

} // namespace sph
