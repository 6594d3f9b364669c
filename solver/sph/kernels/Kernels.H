/*---------------------------------------------------------------------------*\
  twoPhaseSph: Kernels

  The kernel choice of system/sphSchemes (`kernel cubicSpline;` or
  `kernel WendlandC2;`). The choice is made once, outside the pair loops:
  withKernel() calls a generic lambda with the concrete kernel type, so the
  hot loops are compiled per kernel with no virtual call or branch inside.
\*---------------------------------------------------------------------------*/
#pragma once

#include "CubicSpline_Monaghan1992.H"
#include "WendlandC2_Wendland1995.H"
#include "Error.H"

#include <string>
#include <vector>

namespace sph
{

enum class KernelType { cubicSpline, WendlandC2 };

inline const std::vector<std::string>& kernelNames()
{
    static const std::vector<std::string> n = {"cubicSpline", "WendlandC2"};
    return n;
}

inline KernelType kernelFromName(const std::string& n)
{
    if (n == "cubicSpline") return KernelType::cubicSpline;
    if (n == "WendlandC2") return KernelType::WendlandC2;
    throw FatalError("unknown kernel '" + n + "'; valid kernels: cubicSpline WendlandC2");
}

//- The kernel's support radius / h
inline double kernelSupportFactor(KernelType t)
{
    return t == KernelType::WendlandC2 ? WendlandC2::supportFactor : CubicSpline::supportFactor;
}

template<class Fn>
decltype(auto) withKernel(KernelType t, double h, Fn&& fn)
{
    if (t == KernelType::WendlandC2) return fn(WendlandC2(h));
    return fn(CubicSpline(h));
}

} // namespace sph
