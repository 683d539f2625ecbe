#pragma once
// The anisotropic SPH Laplacian div(k grad p) with a tensor mobility k, kept a sum of positive pair
// conductances (so the pressure matrix stays a symmetric M-matrix, which IC(0) and AMG rely on).
// The pair of direction e gets the directional mobility k(e) = (e . B . e)^-2 in place of the isotropic
// k. In the continuum, B = (det k)^(1/4) k^-1 makes the operator's second moment exactly k (the affine
// image of the isotropic one); the Espanol & Revenga (2003) form 4 e.k.e - tr k instead turns negative
// for K1/K2 > 3. On the particle lattice the peaked weight is sampled by a few directions only (4:1 at
// 0 degrees would conduct 4.64:0.90 instead of 4:1), so B is calibrated on the lattice: Newton's method
// on the three equations kappa sum_j dx^2 F(r_j) r_j^2 (e_j.B.e_j)^-2 e_j (x) e_j = k, the same
// normalisation as the isotropic kappa (darcy_pressure_system.hpp). Isotropic k gives B = k^(-1/2) I.
#include <optional>

#include "physics/permeability_tensor.hpp"
#include "sph/kernel.hpp"

namespace lcmsph {

// B for the mobility tensor k; nullopt when no positive definite B reproduces k on the lattice (an
// anisotropy too strong for the kernel's directions: at h = 1.5 dx, K1/K2 above about 10 at some angles).
std::optional<Tensor2> calibrate_directional_mobility(const Kernel& kernel, double spacing, Tensor2 mobility);

// The lattice second moment of the weight (e.B.e)^-2 (what calibrate_directional_mobility matches).
Tensor2 lattice_directional_moment(const Kernel& kernel, double spacing, Tensor2 B);

inline double directional_mobility(Tensor2 B, double ex, double ey) {
  const double q = quadratic_form(B, ex, ey);
  return 1.0 / (q * q);
}

}  // namespace lcmsph
