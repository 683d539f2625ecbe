#pragma once
// Particle storage as a structure of arrays. Walls, gate and vent buffers and resin live in the same
// arrays so that one neighbour search and one set of loops serves them all; `kind` tells them apart.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "common/state_stream.hpp"
#include "common/vec3.hpp"

namespace lcmsph {

enum class ParticleKind : std::uint8_t {
  resin = 0,  // moves with eq. (10); counts towards the wetted fraction
  wall = 1,   // fixed mold wall particle, pressure and velocity from the resin (Adami et al. 2012)
  inlet = 2,  // gate buffer particle, moves at the infusion velocity; becomes resin at the gate line
  air = 3,    // Darcy solver only, within a step: a ghost node of the unwetted cavity or behind a vent,
              // carrying the pressure of the free surface continued beyond it (never seen outside step())
  outlet = 4, // weakly compressible solver: vent buffer particle, resin that crossed a vent line, moving on
              // with the resin's velocity and carrying the pressure continued to p = 0 at the line
};

inline constexpr std::int32_t kWallTag = -1;  // the tag of every wall particle

struct Particles {
  // state
  std::vector<double> x, y, z;    // position, m (z: 0 in 2D)
  std::vector<double> vx, vy, vz;  // interstitial velocity, m/s
  std::vector<double> rho;     // density, kg/m^3
  std::vector<double> p;       // solver pressure, Pa: relative to ModelParameters::pressure_datum (eq. 13)
  std::vector<double> m;       // mass per unit depth, kg/m
  std::vector<ParticleKind> kind;
  std::vector<std::int32_t> tag;  // inlet: gate (column) index; outlet: vent index; wall: kWallTag;
                                  // resin: gate it came from

  std::size_t size() const { return x.size(); }
  bool empty() const { return x.empty(); }

  void push_back(double px, double py, double pvx, double pvy, double prho, double pm,
                 ParticleKind k, std::int32_t t) {
    push_back(Vec3{px, py, 0.0}, Vec3{pvx, pvy, 0.0}, prho, pm, k, t);
  }
  void push_back(Vec3 position, Vec3 velocity, double prho, double pm, ParticleKind k, std::int32_t t) {
    x.push_back(position.x);
    y.push_back(position.y);
    z.push_back(position.z);
    vx.push_back(velocity.x);
    vy.push_back(velocity.y);
    vz.push_back(velocity.z);
    rho.push_back(prho);
    p.push_back(0.0);
    m.push_back(pm);
    kind.push_back(k);
    tag.push_back(t);
  }

  // Reorders the particles: the new i-th is the old order[i] (order: a permutation of 0..size()-1).
  void permute(const std::vector<std::uint32_t>& order) {
    auto apply = [&order](auto& v) {
      auto old = v;
      for (std::size_t i = 0; i < order.size(); ++i) v[i] = old[order[i]];
    };
    for (auto* v : {&x, &y, &z, &vx, &vy, &vz, &rho, &p, &m}) apply(*v);
    apply(kind);
    apply(tag);
  }

  // Every array, in storage order (the order is part of the state: sums over neighbours run in it).
  void serialise(StateArchive& a) {
    a.section("particles");
    for (auto* v : {&x, &y, &z, &vx, &vy, &vz, &rho, &p, &m}) a.values(*v);
    a.values(kind);
    a.values(tag);
    const std::size_t n = x.size();
    bool same_length = kind.size() == n && tag.size() == n;
    for (const auto* v : {&y, &z, &vx, &vy, &vz, &rho, &p, &m}) same_length = same_length && v->size() == n;
    a.require(same_length, "particle arrays of different lengths");
  }

  // Removes the particles whose flag is set, keeping the order of the others.
  template <class Pred>
  std::size_t remove_if(Pred remove) {
    std::size_t out = 0;
    const std::size_t n = size();
    for (std::size_t i = 0; i < n; ++i) {
      if (remove(i)) continue;
      if (out != i) {
        x[out] = x[i]; y[out] = y[i]; z[out] = z[i]; vx[out] = vx[i]; vy[out] = vy[i]; vz[out] = vz[i];
        rho[out] = rho[i]; p[out] = p[i]; m[out] = m[i]; kind[out] = kind[i]; tag[out] = tag[i];
      }
      ++out;
    }
    const std::size_t removed = n - out;
    for (auto* v : {&x, &y, &z, &vx, &vy, &vz, &rho, &p, &m}) v->resize(out);
    kind.resize(out);
    tag.resize(out);
    return removed;
  }
};

// The particles of one kind, in storage order (the particles a pass of sum_pairs runs over).
inline void indices_of(const Particles& particles, ParticleKind kind, std::vector<std::uint32_t>& out) {
  out.clear();
  for (std::size_t i = 0; i < particles.size(); ++i)
    if (particles.kind[i] == kind) out.push_back(static_cast<std::uint32_t>(i));
}
inline std::vector<std::uint32_t> indices_of(const Particles& particles, ParticleKind kind) {
  std::vector<std::uint32_t> out;
  indices_of(particles, kind, out);
  return out;
}

}  // namespace lcmsph
