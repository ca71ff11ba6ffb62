// ELFORM 1: one-point uniform strain hexahedron with Flanagan-Belytschko hourglass control.
//
// Hourglass control (LS-DYNA *HOURGLASS IHQ, theory manual section on hourglass control;
// Flanagan & Belytschko 1981):
//   base vectors Gamma_alpha (the modes eta*zeta, zeta*xi, xi*eta, xi*eta*zeta);
//   FB vectors   gamma_alpha,I = Gamma_alpha,I - (1/V) b_iI sum_J x_iJ Gamma_alpha,J
//   (orthogonal to every linear velocity field, so the patch test is kept);
//   IHQ 1     f_iI = -a_h sum_alpha h_i,alpha Gamma_alpha,I,  h = sum_I v_iI Gamma_alpha,I
//   IHQ 2, 3  f_iI = -a_h sum_alpha q_i,alpha gamma_alpha,I,  q = sum_I v_iI gamma_alpha,I
//             a_h = QM rho V^(2/3) c / 4
//   IHQ 4, 5  Q_i,alpha += dt kappa q_i,alpha, f_iI = -sum_alpha Q_i,alpha gamma_alpha,I
//             kappa = QM 2 G (sum_jJ b_jJ^2) / (8 V), the form of the element's own
//             stiffness (modulus x V |grad N|^2) with the shear modulus G: hourglass modes
//             are bending/shear deformations, and a bulk-dominated modulus would lock nearly
//             incompressible tissue. With it QM = 0.1 gives about 0.7 of the exact bending
//             stiffness of a cube's hourglass mode (E V / (48 a^2)), so the usual QM of
//             0.03-0.1 stabilises without stiffening coarse meshes in bending.
// IHQ 3 and 5 are LS-DYNA's exact-volume-integration variants; here they use the same
// one-point gamma vectors as 2 and 4 (the difference matters only for strongly warped
// elements); compile says so in a note.
// Not done: rotation of the accumulated stiffness hourglass forces with the element.
//
// Layout for speed: every loop below runs over the lanes innermost, with the node,
// component and mode loops outside, so each statement is one vector operation over the
// block (STYLE section 4).

#include <algorithm>
#include <cmath>

#include "hbm/core/hex_geometry.hpp"
#include "hbm/elements/solid_common.hpp"
#include "hbm/elements/solid_kernels.hpp"

namespace hbm::elements {

namespace {

// The base vectors Gamma_a,I; hourglass_projections and _distribution apply them.
[[maybe_unused]] constexpr double kGamma[4][8] = {{1, 1, -1, -1, -1, -1, 1, 1},
                                                  {1, -1, -1, 1, -1, 1, 1, -1},
                                                  {1, -1, 1, -1, 1, -1, 1, -1},
                                                  {-1, 1, -1, 1, 1, -1, 1, -1}};

// out[I][l] = dV/da_I for the coordinate a with (a, b, c) cyclic; see hex_geometry.hpp.
inline void gradient_component(const double (&b)[8][W], const double (&c)[8][W], double (&out)[8][W]) {
  for (int I = 0; I < 8; ++I) {
    const int* p = kHexPermutation[I];
    const double *b1 = b[p[1]], *b2 = b[p[2]], *b3 = b[p[3]], *b4 = b[p[4]], *b5 = b[p[5]], *b7 = b[p[7]];
    const double *c1 = c[p[1]], *c2 = c[p[2]], *c3 = c[p[3]], *c4 = c[p[4]], *c5 = c[p[5]], *c7 = c[p[7]];
    double* o = out[I];
#pragma omp simd
    for (int l = 0; l < W; ++l)
      o[l] = (1.0 / 12.0) * (b1[l] * ((c5[l] - c2[l]) - (c3[l] - c4[l])) + b2[l] * (c1[l] - c3[l]) +
                             b3[l] * ((c2[l] - c7[l]) - (c4[l] - c1[l])) + b4[l] * ((c7[l] - c5[l]) - (c1[l] - c3[l])) +
                             b5[l] * (c4[l] - c1[l]) + b7[l] * (c3[l] - c4[l]));
  }
}

// out[a][l] = sum_I kGamma[a][I] v[I][l], by sums and differences of node pairs (18
// additions instead of 32 multiply-adds).
inline void hourglass_projections(const double (&v)[8][W], double (&out)[4][W]) {
#pragma omp simd
  for (int l = 0; l < W; ++l) {
    const double s01 = v[0][l] + v[1][l], s23 = v[2][l] + v[3][l], s45 = v[4][l] + v[5][l], s67 = v[6][l] + v[7][l];
    const double d01 = v[0][l] - v[1][l], d23 = v[2][l] - v[3][l], d45 = v[4][l] - v[5][l], d67 = v[6][l] - v[7][l];
    const double r = d01 + d23, t = d45 + d67;
    out[0][l] = (s01 - s23) + (s67 - s45);
    out[1][l] = (d01 - d23) + (d67 - d45);
    out[2][l] = r + t;
    out[3][l] = t - r;
  }
}

// g[I][l] = sum_a kGamma[a][I] f[a][l], the transpose of the above (12 additions).
inline void hourglass_distribution(const double (&f)[4][W], double (&g)[8][W]) {
#pragma omp simd
  for (int l = 0; l < W; ++l) {
    const double A = f[0][l] + f[1][l], B = f[0][l] - f[1][l], C = f[2][l] + f[3][l], D = f[2][l] - f[3][l];
    g[0][l] = A + D;
    g[1][l] = B - D;
    g[2][l] = D - A;
    g[3][l] = -B - D;
    g[4][l] = C - A;
    g[5][l] = -B - C;
    g[6][l] = A + C;
    g[7][l] = B - C;
  }
}

}  // namespace

SolidStepResult hex8_one_point(const model::Model& model, const model::SolidBlock& block,
                               model::SolidBlockState& st, const SolidStepInput& in, double* node_force) {
  const model::Part& part = model.parts[block.part];
  const model::Material& material = model.materials[block.material];
  const double dt = in.dt;
  const int n = block.n;

  // Gather coordinates and velocities, component-major [k][node][lane].
  alignas(64) double X[3][8][W];
  alignas(64) double V[3][8][W];
  const double* __restrict px = in.x;
  const double* __restrict pv = in.v;
  for (int I = 0; I < 8; ++I) {
    const NodeIndex* conn = block.conn[I].data();
#pragma omp simd
    for (int l = 0; l < W; ++l) {
      const int base = 3 * conn[l];
      X[0][I][l] = px[base];
      X[1][I][l] = px[base + 1];
      X[2][I][l] = px[base + 2];
      V[0][I][l] = pv[base];
      V[1][I][l] = pv[base + 1];
      V[2][I][l] = pv[base + 2];
    }
  }

  // Uniform gradients b = dV/dx and the volume V = sum_I b_xI x_I.
  alignas(64) double B[3][8][W];
  gradient_component(X[1], X[2], B[0]);
  gradient_component(X[2], X[0], B[1]);
  gradient_component(X[0], X[1], B[2]);
  alignas(64) double volume[W] = {};
  for (int I = 0; I < 8; ++I)
#pragma omp simd
    for (int l = 0; l < W; ++l) volume[l] += B[0][I][l] * X[0][I][l];
  alignas(64) double inv_volume[W];
#pragma omp simd
  for (int l = 0; l < W; ++l) inv_volume[l] = volume[l] > 0.0 ? 1.0 / volume[l] : 0.0;

  // Characteristic length V / A_max, A of a face = |d1 x d2| / 2 with its diagonals.
  // (Faces inside the lane loop and a plain ternary: with the faces outside and std::max
  // on the array element GCC left this loop scalar, 10 % of the kernel.)
  alignas(64) double area2[W];
#pragma omp simd
  for (int l = 0; l < W; ++l) {
    double largest = 0.0;
    for (const auto& f : kHexFaces) {
      const double ax = X[0][f[2]][l] - X[0][f[0]][l], ay = X[1][f[2]][l] - X[1][f[0]][l],
                   az = X[2][f[2]][l] - X[2][f[0]][l];
      const double bx = X[0][f[3]][l] - X[0][f[1]][l], by = X[1][f[3]][l] - X[1][f[1]][l],
                   bz = X[2][f[3]][l] - X[2][f[1]][l];
      const double cx = ay * bz - az * by, cy = az * bx - ax * bz, cz = ax * by - ay * bx;
      const double a2 = cx * cx + cy * cy + cz * cz;
      largest = largest > a2 ? largest : a2;
    }
    area2[l] = largest;
  }

  // Velocity gradient L_ij = (1/V) sum_I v_iI b_jI.
  alignas(64) double L[3][3][W] = {};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int I = 0; I < 8; ++I)
#pragma omp simd
        for (int l = 0; l < W; ++l) L[i][j][l] += V[i][I][l] * B[j][I][l];

  // Rate of deformation and spin; objective stress update: the Jaumann rotation, then the
  // material law; the stress power before the update for the energy.
  alignas(64) double d[6][W];
  alignas(64) double w[3][W];
  alignas(64) double power_old[W];
  double* sigma = st.stress.data();
#pragma omp simd
  for (int l = 0; l < W; ++l) {
    const double inv = inv_volume[l];
    d[0][l] = L[0][0][l] * inv;
    d[1][l] = L[1][1][l] * inv;
    d[2][l] = L[2][2][l] * inv;
    d[3][l] = 0.5 * (L[0][1][l] + L[1][0][l]) * inv;
    d[4][l] = 0.5 * (L[1][2][l] + L[2][1][l]) * inv;
    d[5][l] = 0.5 * (L[2][0][l] + L[0][2][l]) * inv;
    w[0][l] = 0.5 * (L[0][1][l] - L[1][0][l]) * inv;
    w[1][l] = 0.5 * (L[1][2][l] - L[2][1][l]) * inv;
    w[2][l] = 0.5 * (L[2][0][l] - L[0][2][l]) * inv;
    double s[6] = {sigma[l], sigma[W + l], sigma[2 * W + l], sigma[3 * W + l], sigma[4 * W + l], sigma[5 * W + l]};
    power_old[l] = s[0] * d[0][l] + s[1] * d[1][l] + s[2] * d[2][l] +
                   2.0 * (s[3] * d[3][l] + s[4] * d[4][l] + s[5] * d[5][l]);
    jaumann_rotate(s, w[0][l], w[1][l], w[2][l], dt);
    sigma[l] = s[0];
    sigma[W + l] = s[1];
    sigma[2 * W + l] = s[2];
    sigma[3 * W + l] = s[3];
    sigma[4 * W + l] = s[4];
    sigma[5 * W + l] = s[5];
  }
  alignas(64) double sound_speed[W];
  alignas(64) double volume_ratio[W];
#pragma omp simd
  for (int l = 0; l < W; ++l) volume_ratio[l] = volume[l] / block.volume0[l];
  // Laws that take F get F integrated from the element's own velocity gradient,
  //   F_n = (I - dt L_n)^-1 F_n-1,   L_n = sum_I v_I b_I(x_n) / V_n,
  // exact for any homogeneous motion (x_n = x_n-1 + dt v, so x_n-1 = (I - dt L_n) x_n), so it
  // equals the mean F = sum_I x_I b0_I / V0 of an undistorted element. It follows the L of
  // the stress power and of the volume (dV/dt = V tr L), so the law's stress does work
  // W(F) and det F stays near V / V0 when hourglass modes distort the element; the mean F
  // reaches det F = 0 at V / V0 = 1 there (a hub edge in PR 0.49998 flesh), and the
  // isochoric det F^(-1/3) then blew up. det(I - dt L) <= 0: inverted within the step.
  alignas(64) double Fg[9][W];
  alignas(64) double inverted[W] = {};
  const bool uses_f = material.uses_deformation_gradient;
  if (uses_f) {
    double* Fs = st.deformation.data();  // [9][W]
#pragma omp simd
    for (int l = 0; l < W; ++l) {
      const double h = dt * inv_volume[l];
      double a[3][3];
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) a[i][j] = (i == j ? 1.0 : 0.0) - h * L[i][j][l];
      const double c00 = a[1][1] * a[2][2] - a[1][2] * a[2][1], c01 = a[1][2] * a[2][0] - a[1][0] * a[2][2],
                   c02 = a[1][0] * a[2][1] - a[1][1] * a[2][0];
      const double det = a[0][0] * c00 + a[0][1] * c01 + a[0][2] * c02;
      inverted[l] = det > 0.0 ? 0.0 : 1.0;
      const double r = det > 0.0 ? 1.0 / det : 0.0;
      // (I - dt L)^-1 = adjugate / det.
      const double inv[3][3] = {{c00 * r, (a[0][2] * a[2][1] - a[0][1] * a[2][2]) * r, (a[0][1] * a[1][2] - a[0][2] * a[1][1]) * r},
                                {c01 * r, (a[0][0] * a[2][2] - a[0][2] * a[2][0]) * r, (a[0][2] * a[1][0] - a[0][0] * a[1][2]) * r},
                                {c02 * r, (a[0][1] * a[2][0] - a[0][0] * a[2][1]) * r, (a[0][0] * a[1][1] - a[0][1] * a[1][0]) * r}};
      double f[9];
      for (int c = 0; c < 9; ++c) f[c] = Fs[c * W + l];
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
          const double v = inv[i][0] * f[j] + inv[i][1] * f[3 + j] + inv[i][2] * f[6 + j];
          // An inverted lane keeps its F (the block stops on it; the law sees no garbage).
          Fg[3 * i + j][l] = det > 0.0 ? v : f[3 * i + j];
        }
      for (int c = 0; c < 9; ++c) Fs[c * W + l] = Fg[c][l];
    }
  }
  materials::BlockStrain strain{n, dt, in.time, &d[0][0], &w[0][0], uses_f ? &Fg[0][0] : nullptr, volume_ratio};
  materials::BlockStress stress{sigma, sound_speed, st.alive.data()};
  materials::BlockHistory history{st.history.data(), material.n_history};
  update_material(material, strain, stress, history);

  // Bulk viscosity q, energy, stable step; the effective stress sigma - q I.
  alignas(64) double S[6][W];
  alignas(64) double rho[W];
  alignas(64) double energy[W];
  alignas(64) double root_volume[W];
  const double rho0 = material.density;
  const double step_factor = material.step_factor;
  const model::BulkViscosity bv = part.bulk_viscosity;
#pragma omp simd
  for (int l = 0; l < W; ++l) {
    rho[l] = rho0 / volume_ratio[l];
    const double trace = d[0][l] + d[1][l] + d[2][l];
    const double vol = std::max(volume[l], 0.0);
    const double lq = cube_root_near(vol, block.volume0[l], block.root_volume0[l]);
    root_volume[l] = lq;
    const double q = bulk_viscosity_pressure(rho[l], lq, sound_speed[l], trace, bv);
    const double s0 = sigma[l], s1 = sigma[W + l], s2 = sigma[2 * W + l];
    const double s3 = sigma[3 * W + l], s4 = sigma[4 * W + l], s5 = sigma[5 * W + l];
    const double power_new = s0 * d[0][l] + s1 * d[1][l] + s2 * d[2][l] + 2.0 * (s3 * d[3][l] + s4 * d[4][l] + s5 * d[5][l]);
    energy[l] = dt * volume[l] * (0.5 * (power_old[l] + power_new) - q * trace);
    S[0][l] = s0 - q;
    S[1][l] = s1 - q;
    S[2][l] = s2 - q;
    S[3][l] = s3;
    S[4][l] = s4;
    S[5][l] = s5;
    const double length = vol / (0.5 * std::sqrt(std::max(area2[l], 1e-300)));
    st.dt[l] = step_factor * solid_stable_step(length, sound_speed[l], trace, bv);
    st.volume[l] = volume[l];
  }

  // Internal forces f_iI = -sum_j (sigma_ij - q delta_ij) b_jI.
  alignas(64) double F[3][8][W];
  for (int I = 0; I < 8; ++I)
#pragma omp simd
    for (int l = 0; l < W; ++l) {
      const double bx = B[0][I][l], by = B[1][I][l], bz = B[2][I][l];
      F[0][I][l] = -(S[0][l] * bx + S[3][l] * by + S[5][l] * bz);
      F[1][I][l] = -(S[3][l] * bx + S[1][l] * by + S[4][l] * bz);
      F[2][I][l] = -(S[5][l] * bx + S[4][l] * by + S[2][l] * bz);
    }

  // Hourglass control, without forming gamma: with h = sum_I v_kI Gamma_aI and
  // xg = sum_I x_jI Gamma_aI, the FB hourglass velocities are
  //   q_ka = h_ka - (1/V) sum_j Lraw_kj xg_ja   (Lraw = sum_I v b, the unscaled gradient)
  // and the forces -sum_a f_ka gamma_aI are
  //   -sum_a f_ka Gamma_aI + sum_j P_kj b_jI,    P_kj = (1/V) sum_a f_ka xg_ja.
  // IHQ 1 uses Gamma itself: q = h and P = 0.
  alignas(64) double hg_energy[W] = {};
  const int ihq = part.hourglass.type;
  const double qm = part.hourglass.coefficient;
  if (qm > 0.0) {
    alignas(64) double q[3][4][W];
    alignas(64) double xg[3][4][W];
    for (int k = 0; k < 3; ++k) {
      hourglass_projections(V[k], q[k]);
      hourglass_projections(X[k], xg[k]);
    }
    const bool flanagan_belytschko = ihq != 1;
    if (flanagan_belytschko)
      for (int k = 0; k < 3; ++k)
        for (int a = 0; a < 4; ++a)
#pragma omp simd
          for (int l = 0; l < W; ++l)
            q[k][a][l] -= inv_volume[l] * (L[k][0][l] * xg[0][a][l] + L[k][1][l] * xg[1][a][l] + L[k][2][l] * xg[2][a][l]);
    // Generalised hourglass forces f[k][a]; their work over the step uses the mean of
    // the old and new accumulated forces for the stiffness forms (the trapezoidal rule,
    // so the stored energy 1/2 Q^2 / kappa is booked without drift).
    alignas(64) double f[3][4][W];
    if (ihq >= 4) {
      alignas(64) double kappa[W] = {};
      for (int k = 0; k < 3; ++k)
        for (int I = 0; I < 8; ++I)
#pragma omp simd
          for (int l = 0; l < W; ++l) kappa[l] += B[k][I][l] * B[k][I][l];
      const double scale = qm * 2.0 * material.shear_modulus / 8.0;
      double* Q = st.hourglass.data();  // [3][4][W]
      for (int k = 0; k < 3; ++k)
        for (int a = 0; a < 4; ++a) {
          double* acc = Q + (k * 4 + a) * W;
#pragma omp simd
          for (int l = 0; l < W; ++l) {
            const double old = acc[l];
            acc[l] += dt * scale * kappa[l] * inv_volume[l] * q[k][a][l];
            f[k][a][l] = acc[l];
            hg_energy[l] += dt * 0.5 * (old + acc[l]) * q[k][a][l];
          }
        }
    } else {
      alignas(64) double ah[W];
#pragma omp simd
      for (int l = 0; l < W; ++l) ah[l] = qm * rho[l] * root_volume[l] * root_volume[l] * sound_speed[l] / 4.0;
      for (int k = 0; k < 3; ++k)
        for (int a = 0; a < 4; ++a)
#pragma omp simd
          for (int l = 0; l < W; ++l) {
            f[k][a][l] = ah[l] * q[k][a][l];
            hg_energy[l] += dt * f[k][a][l] * q[k][a][l];
          }
    }
    for (int k = 0; k < 3; ++k) {
      alignas(64) double P[3][W];
      alignas(64) double g[8][W];
      for (int j = 0; j < 3; ++j)
#pragma omp simd
        for (int l = 0; l < W; ++l)
          P[j][l] = flanagan_belytschko ? inv_volume[l] * (f[k][0][l] * xg[j][0][l] + f[k][1][l] * xg[j][1][l] +
                                                           f[k][2][l] * xg[j][2][l] + f[k][3][l] * xg[j][3][l])
                                        : 0.0;
      hourglass_distribution(f[k], g);
      for (int I = 0; I < 8; ++I)
#pragma omp simd
        for (int l = 0; l < W; ++l)
          F[k][I][l] += -g[I][l] + P[0][l] * B[0][I][l] + P[1][l] * B[1][I][l] + P[2][l] * B[2][I][l];
    }
  }

  return finish_solid_block(block, st, n, &F[0][0][0], 8, energy, hg_energy, node_force, uses_f ? inverted : nullptr);
}

}  // namespace hbm::elements
