#pragma once
/// @file angles.hpp
/// π and the degree constants: the one copy (front angles, tilt bounds and reported deviations
/// are in degrees; the trigonometry is in radians).
namespace zome {

constexpr double kPi = 3.14159265358979323846264338327950288;  ///< the double nearest π (M_PI's)
constexpr double kHalfTurnDeg = 180.0;  ///< a straight front angle: below it a front node is concave
constexpr double kFullTurnDeg = 360.0;  ///< front angles lie in [0, 360)
constexpr double kRadToDeg = 57.295779513082320876798;  ///< 180 / π
constexpr double kDegToRad = 0.017453292519943295769;    ///< π / 180

/// Radians → degrees evaluated as (rad · 180) / π, two roundings: in about a quarter of all
/// angles the last bit differs from rad · kRadToDeg. The front angles (frontAngle) are computed
/// so: they are written to traces and choose the segments, and this keeps them as they were.
inline double frontAngleDegrees(double rad) { return rad * kHalfTurnDeg / kPi; }

}  // namespace zome
