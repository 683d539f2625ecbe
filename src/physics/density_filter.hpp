#pragma once
// Periodic re-initialisation of the resin's density from its neighbours (Colagrossi & Landrini 2003):
// every few steps rho_i is replaced by the kernel interpolation of the density field at x_i,
//   shepard: f_i = sum_j V_j f_j W_ij / sum_j V_j W_ij            (zeroth order)
//   mls:     f_i = sum_j V_j f_j W^MLS_ij,  W^MLS_ij = (b0 + b . (x_i - x_j)) W_ij, with b0, b chosen
//            so that a linear field is reproduced (first order, Dilts 1999),
// f = rho* / s, the intrinsic density (docs/model.md, "Porosity that varies in space"), the sum over
// every neighbour (resin, walls, gate and vent buffers, whose densities carry their imposed pressures)
// and the particle itself. The weakly compressible closure (eq. 13) turns density noise of 1e-4 rho_0
// into kPa of pressure; the symmetric pressure gradient barely sees noise of a spacing's wavelength,
// so nothing in the momentum equation removes it, and it lasts. The filter removes it. The first order
// keeps a linear field, as the Darcy flow's pressure is, where the support is cut by the front (where
// the zeroth order would pull the pressure towards the interior's); where the moment matrix is nearly
// singular (a particle with few neighbours) it falls back to the zeroth order.
#include <vector>

#include "case/case.hpp"
#include "physics/flow_fields.hpp"
#include "sph/kernel.hpp"
#include "sph/neighbour_search.hpp"
#include "sph/pair_kernels.hpp"

namespace lcmsph {

// Replaces P.rho of the resin by the filtered density; `kernels` hold W_ij for `lists` at the current
// positions (or within a small fraction of a spacing of them), `self_weight` = W(0). The fields give
// the porosity scale s (porous cases) and a scratch vector for the new densities. A particle whose
// support the front cuts is never filtered; with `spare_front_band` neither is one whose support
// reaches such a particle: where a capillary force acts at the front (the CSF method), the density of
// that band balances it, and a fit reaching into it breaks the balance (case 3 at -0.1 MPa diverged).
void filter_density(Particles& particles, const NeighbourLists& lists, const PairKernels& kernels, double self_weight,
                    DensityFilter filter, FlowFields& fields, bool spare_front_band = false);

}  // namespace lcmsph
