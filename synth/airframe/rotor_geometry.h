#pragma once
// Rotor positions from arm angle and arm length (the usual way multicopter layouts are given,
// e.g. the RotorS Firefly: arms at 30, 90, 150, -150, -90, -30 deg, 0.215 m):
//
//     [x y z] = [d cos(a)  d sin(a)  h],    a from the body x axis (forward), positive towards
//                                          +y (left), i.e. anticlockwise seen from above (FLU).
//
// Sine and cosine are taken in degrees and are exact at multiples of 30 and 45 degrees
// (sin 30 = 0.5, cos 90 = 0, sin 60 = sqrt(3)/2 rounded once), so that symmetric layouts give
// exactly symmetric matrices and the paper's entries d/2, d sqrt(3)/2, 0 of eq. 4 come out as
// the correctly rounded doubles (no 6e-17 residues where the paper has 0).

#include <array>

namespace ftc::airframe {

struct SinCos {
  double sin;
  double cos;
};

// sin and cos of `degrees` (finite), exact at multiples of 30 and 45 degrees.
SinCos SinCosDegrees(double degrees);

// [d cos a, d sin a, height] for the arm angle a in degrees and arm length d.
std::array<double, 3> PositionFromArm(double angle_degrees, double arm_length, double height);

}  // namespace ftc::airframe
