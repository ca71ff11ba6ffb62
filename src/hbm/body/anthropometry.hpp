#pragma once
// Anthropometry tables of the 50th-percentile male seated occupant, retyped from
// ../shared/reference/anthropometry-m50.md and skeleton-geometry.md (values cited there;
// each row here carries its tag: S sourced, C computed from sourced numbers, E estimate).
//
// Landmarks are in the VIVA+ 50M seated frame (x forward, y left, z up, mm). The model is
// symmetric: right-side landmarks are stored (y < 0) and the left side is their mirror.

#include <string_view>
#include <vector>

#include "hbm/body/geometry.hpp"

namespace hbm::body {

struct Landmark {
  std::string_view name;
  double x, y, z;
  char tag;  // 'S', 'C' or 'E'
};

// All landmarks (right side for paired ones). Throws std::out_of_range for an unknown name.
const std::vector<Landmark>& landmarks();
Vec3 landmark(std::string_view name);
// A paired landmark on `side` (-1 right, +1 left).
Vec3 landmark(std::string_view name, int side);

// A mass or dimension target with its spread and source.
struct Target {
  std::string_view name;
  double value;
  double sd;
  std::string_view source;
};

// Whole-body targets (anthropometry-m50.md sections 2, 3, 5).
struct BodyTargets {
  double stature = 1753.0;            // S [VIVA]/[SCHN]
  double mass = 76.8;                 // C 25 x 1.753^2 (VIVA+ target)
  double sitting_height = 915.2;      // C ANSUR II matched subset, SD 23.9
  double sitting_height_sd = 23.9;
  double eye_height_sitting = 801.3;  // C ANSUR, SD 22.5
  double knee_height_sitting = 550.9; // C ANSUR, SD 12.9
  double popliteal_height = 431.7;    // C ANSUR, SD 13.2
  double buttock_knee_length = 610.6; // C ANSUR, SD 16.6
  double hip_breadth_sitting = 363.7; // C ANSUR, SD 13.8
  double ankle_height = 71.9;         // C ANSUR lateral malleolus height: ankle centre above the sole
};
const BodyTargets& body_targets();

// The ten body regions the mass distribution is judged on, with targets (kg) and the
// standard deviations used (see the .cpp for how each number is derived).
const std::vector<Target>& region_mass_targets();

// Lengths the generator chooses for the lower limb: the VIVA+ 50M limb is a morph of its
// 50F model and is too short for a 1753 mm stature. Thigh: E (with the buttock-knee length
// 610.6 mm [ANSUR]). Shank: C, the knee axis runs through the femoral epicondyles, so the
// knee centre stands at the lateral femoral epicondyle height 490.1 mm [ANSUR] and the
// ankle centre at the lateral malleolus height 71.9 mm [ANSUR]: 490.1 - 71.9 = 418.2 mm.
// (A 426 mm shank put the knee 8 mm high: popliteal height +1.7 %.)
inline constexpr double kThighLength = 432.0;  // hip joint centre -> knee joint centre
inline constexpr double kShankLength = 418.2;  // knee joint centre -> ankle joint centre

}  // namespace hbm::body
