#pragma once
// What a material update sees of one element block: component-major arrays of width
// kBlockWidth ([component][lane]), so the lane loops vectorise. Nothing else goes in.
//
// Symmetric tensors are stored as 6 components in the order xx, yy, zz, xy, yz, zx
// (tensor components, not engineering shear). The spin is stored as its three
// independent components w_xy, w_yz, w_zx of W = (L - L^T)/2.

#include <cstdint>

namespace hbm::materials {

inline constexpr int kBlockWidth = 64;  // lanes per element block (measure before changing)

struct BlockStrain {
  int n = 0;                    // lanes in use
  double dt = 0.0;              // time step of this update
  double time = 0.0;            // time at the end of the step
  const double* d = nullptr;    // [6][W] rate of deformation D
  const double* w = nullptr;    // [3][W] spin W
  const double* F = nullptr;    // [9][W] deformation gradient (row-major), null unless requested
  const double* volume_ratio = nullptr;  // [W] J = V / V0
  // F is the element's deformation gradient (tetrahedron: from x; ELFORM 1: integrated from
  // the element's L, solid_hex8.cpp); given to laws with Material::uses_deformation_gradient.
};

struct BlockStress {
  double* sigma = nullptr;        // [6][W] Cauchy stress, in: at t_n (already rotated for hypoelastic laws), out: t_n+1
  double* sound_speed = nullptr;  // [W] out: stable wave speed for the time step
  double* alive = nullptr;        // [W] in/out: 1, or 0 once the law erodes the element (FAIL)
};

struct BlockHistory {
  double* values = nullptr;  // [n_history][W]
  int n_history = 0;
};

}  // namespace hbm::materials
