#pragma once
/** @file
 * Unit constants used across bioloco. Code works in SI units (m, kg, s, N, rad); files and reports may use degrees
 * (keys ending in `_deg`), converted with these constants so that values round-trip exactly between them.
 */
namespace bioloco {

/** π as a double (the value of SimTK::Pi). */
constexpr double kPi = 3.14159265358979323846;
/** Radians per degree: rad = deg · kRadPerDeg (every loader uses this product, so degrees round-trip). */
constexpr double kRadPerDeg = kPi / 180.0;

}  // namespace bioloco
