// Unimation Puma 560: Armstrong, Khatib and Burdick (1986) link parameters in the standard-DH form
// of Corke's Robotics Toolbox (mdl_puma560.m).
#include <cmath>

#include "internal/builtin_util.h"
#include "sotp/models/builtin_models.h"

namespace sotp::models {

using internal::DiagonalInertia;
using internal::kDeg;
using internal::kPi;
using internal::Row;

DhTable Puma560DhTable() {
  const double h = kPi / 2.0;
  DhTable t;
  t.name = "puma560";
  t.description =
      "Unimation Puma 560, Armstrong-Khatib-Burdick 1986 parameters (Corke mdl_puma560), with "
      "motor armature and friction reflected to the links";
  t.convention = DhConvention::kStandard;
  t.links = {Row("joint1", 0.0, h, 0.0, 0.0),         Row("joint2", 0.4318, 0.0, 0.0, 0.0),
             Row("joint3", 0.0203, -h, 0.15005, 0.0), Row("joint4", 0.0, h, 0.4318, 0.0),
             Row("joint5", 0.0, -h, 0.0, 0.0),        Row("joint6", 0.0, 0.0, 0.0, 0.0)};
  // Link 1's mass is not identified (it does not matter: the link only turns about joint 1), and
  // only its inertia about the joint axis (y1) is: Corke's diag(0, 0.35, 0).
  t.links[0].inertia = DiagonalInertia(0.0, {0, 0, 0}, 0.0, 0.35, 0.0);
  t.links[1].inertia = DiagonalInertia(17.4, {-0.3638, 0.006, 0.2275}, 0.13, 0.524, 0.539);
  t.links[2].inertia = DiagonalInertia(4.8, {-0.0203, -0.0141, 0.070}, 0.066, 0.086, 0.0125);
  t.links[3].inertia = DiagonalInertia(0.82, {0.0, 0.019, 0.0}, 1.8e-3, 1.3e-3, 1.8e-3);
  t.links[4].inertia = DiagonalInertia(0.34, {0.0, 0.0, 0.0}, 0.3e-3, 0.4e-3, 0.3e-3);
  t.links[5].inertia = DiagonalInertia(0.09, {0.0, 0.0, 0.032}, 0.15e-3, 0.15e-3, 0.04e-3);
  // Motor side (Corke): rotor inertia Jm, gear ratio G, viscous B, Coulomb [Tc+, Tc-].
  const double Jm[6] = {200e-6, 200e-6, 200e-6, 33e-6, 33e-6, 33e-6};
  const double G[6] = {-62.6111, 107.815, -53.7063, 76.0364, 71.923, 76.686};
  const double B[6] = {1.48e-3, 0.817e-3, 1.38e-3, 71.2e-6, 82.6e-6, 36.7e-6};
  const double TcP[6] = {0.395, 0.126, 0.132, 11.2e-3, 9.26e-3, 3.96e-3};
  const double TcN[6] = {-0.435, -0.071, -0.105, -16.9e-3, -14.5e-3, -10.5e-3};
  const double lower[6] = {-160, -45, -225, -110, -100, -266};
  const double upper[6] = {160, 225, 45, 170, 100, 266};
  const double effort[6] = {97.6, 186.4, 89.4, 24.2, 20.1, 21.3};
  for (int i = 0; i < 6; ++i) {
    DhLink& row = t.links[i];
    row.drive.armature = G[i] * G[i] * Jm[i];
    row.drive.viscous = G[i] * G[i] * B[i];
    row.drive.coulomb = std::fabs(G[i]) * 0.5 * (TcP[i] - TcN[i]);
    row.drive.coulomb_smoothing = 1e-2;
    row.limits.lower = lower[i] * kDeg;
    row.limits.upper = upper[i] * kDeg;
    row.limits.effort = effort[i];
  }
  t.sources = {
      {"DH table, masses, COMs, inertias",
       "B. Armstrong, O. Khatib, J. Burdick, 'The explicit dynamic model and inertial parameters "
       "of the PUMA 560 arm', IEEE ICRA 1986, in the standard-DH form of P. Corke, Robotics "
       "Toolbox, mdl_puma560.m"},
      {"link 1 inertia",
       "Corke: mass 0, diag(0, 0.35, 0) kg m^2 (only the axis term matters). Note "
       "that link 1's and link 3's published inertias violate the triangle "
       "inequality; sotp accepts them (it requires only positive semidefinite)"},
      {"armature", "G^2 Jm per joint (Corke's Jm and G)"},
      {"friction", "viscous G^2 B; Coulomb |G| (Tc+ - Tc-)/2, symmetric, smoothed by tanh(qd/0.01) "
                   "(Corke's B, Tc; symmetrisation is an assumption)"},
      {"position limits",
       "Corke qlim: [-160 160; -45 225; -225 45; -110 170; -100 100; -266 266] deg"},
      {"torque limits", "[97.6, 186.4, 89.4, 24.2, 20.1, 21.3] N m: values commonly used for the "
                        "Puma 560 in the trajectory-planning literature (not checked against a "
                        "primary source here)"},
      {"velocity, acceleration limits", "none (not part of the published parameter set)"},
  };
  return t;
}

RobotModel MakePuma560() { return BuildFromDh(Puma560DhTable()); }

}  // namespace sotp::models
