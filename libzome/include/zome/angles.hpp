#pragma once
/// @file angles.hpp
/// Degree ↔ radian factors: the one copy (front angles, tilt bounds and reported deviations are
/// in degrees; the trigonometry is in radians).
namespace zome {

constexpr double kRadToDeg = 57.295779513082320876798;  ///< 180 / π
constexpr double kDegToRad = 0.017453292519943295769;    ///< π / 180

}  // namespace zome
