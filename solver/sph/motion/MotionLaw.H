/*---------------------------------------------------------------------------*\
  twoPhaseSph: MotionLaw

  The rigid motion law of a `motion` dictionary (constant/motionProperties,
  or a prescribed body's), chosen by its `type` from the table in
  MotionLaw.C, one line per law (MotionLaws.H):

      oscillatingLinear     X(t) = r(t) A f(omega t) e,  f = sin or cos
      oscillatingRotating   theta(t) = r(t) theta0 sin(omega t) about origin
      table                 t x y theta rows, natural cubic splines
      constantVelocity      X(t) = velocity t
      (none                 no motion: PrescribedMotion without a law)

  A law gives the translation of its origin and the rotation about it, with
  their first and second time derivatives (RigidState), at any time; the
  patches it moves and how they move are PrescribedMotion's. Each law reads
  and checks its own keys (besides `type` and `patches`) in its
  constructor.
\*---------------------------------------------------------------------------*/
#pragma once

#include "Dictionary.H"
#include "SelectionTable.H"

#include <filesystem>
#include <string>
#include <vector>

namespace sph
{

//- Kinematics of a rigid motion at one time
struct RigidState
{
    Vector2 X{0, 0}, V{0, 0}, A{0, 0};   //!< translation of the origin and its derivatives
    double theta = 0, omega = 0, alpha = 0;  //!< rotation angle and its derivatives
};

class MotionLaw
{
public:
    //- (motion dictionary, case directory: a table's file is relative to it)
    using Table = SelectionTable<MotionLaw, const Dictionary&, const std::filesystem::path&>;
    //- type -> constructor, one line per law (MotionLaw.C)
    static const Table& table();

    virtual ~MotionLaw() = default;
    virtual std::string name() const = 0;
    //- Displacement of the origin and rotation at time t, with derivatives
    virtual RigidState state(double t) const = 0;
    //- The point the rotation is about, at t = 0 ((0 0) for a translation)
    virtual Vector2 origin() const { return {0, 0}; }
};

} // namespace sph
