#pragma once
// A JSBSim aircraft's contacts as FGLGear and FGAccelerations compute them (JSBSim aircraft only;
// native aircraft keep gear_wrench's regularised tyre). In two parts, as JSBSim runs them:
//   jsbsim_contacts         FGLGear: the normal force of each contact on the ground (strut
//                           compression and its speed, clamped to compression / dt) and the
//                           bounds of its friction (a BOGEY's braked rolling coefficient and its
//                           side force of the slip angle; a STRUCTURE's static or dynamic one);
//   jsbsim_contact_friction FGAccelerations: the friction forces within those bounds that stop
//                           the contact points relative to the ground within one frame, given the
//                           accelerations of every other force (a projected Gauss-Seidel
//                           resolution), added to the gear's force and moment.
// No allocation once the scratch is sized (Workspace(model)).
#include "fdmkit/dynamics/derivatives.hpp"
#include "fdmkit/env/earth.hpp"

namespace fdmkit {

// The normal forces into `out` (force and moment about cg_B, per contact normal, compression and
// compression speed as FGLGear's compressLength and compressSpeed) and this instant's friction
// rows into `cs`. Arguments as gear_wrench's; u: the contacts' controls (jsbsim_contact_controls).
void jsbsim_contacts(const AircraftModel& model, const Vec3& cg_B, const Mat3& R_NB, double height_agl,
                     const Vec3& v_EB_N, const Vec3& w_EB_B, const Controls& u, const GearNormalFunction* normal,
                     JsbContactScratch& cs, GearOutput& out);

// The friction of the rows jsbsim_contacts left in `cs`, from ev's forces and accelerations of
// this instant (ev.a_IB_I, ev.w_dot_B, ev.mass): added to ev.gear.f_B and ev.gear.m_B. The caller
// then recomputes the accelerations with them.
void jsbsim_contact_friction(const AircraftModel& model, const EarthModel& earth, const State& x,
                             JsbContactScratch& cs, Evaluation& ev);

// FGLGear's side-force coefficient of a slip angle (deg) for a tyre of static coefficient
// `peak`: Pacejka's magic formula D sin(C atan(B x - E (B x - atan(B x)))) with FGLGear's
// B = 0.06 /deg, C = 2.8, D = peak, E = 1.03.
double jsbsim_side_force_coefficient(double slip_deg, double peak);

}  // namespace fdmkit
