// Serial pipe networks of hexagonal lattices for the seepage and solver tests (test helper).
#ifndef PIPEDOMAIN_TEST_SEEPAGE_LATTICE_H
#define PIPEDOMAIN_TEST_SEEPAGE_LATTICE_H

#include "contact_search.h"
#include "domain_network.h"
#include "face_identity.h"
#include "pressure_update.h"

#include <cmath>
#include <vector>

namespace seepage_lattice {

using namespace pipedomain;

// The pipe network of a serial domain network: every domain's sides, each with the index of
// the domain across it (-1: a void), all pipes of equal aperture a and length 2R.
struct Network {
  std::vector<int> first{0}, other;
  std::vector<double> cond, volume, storage, cy;
  std::vector<char> fixed;
  std::vector<int> face_to_domain;
  DomainSet set() const
  {
    DomainSet s;
    s.n = static_cast<int>(volume.size());
    s.first = first.data();
    s.cond = cond.data();
    s.volume = volume.data();
    s.storage = storage.data();
    s.fixed = fixed.data();
    return s;
  }
  void fill_other(const std::vector<double> &p, std::vector<double> &po) const
  {
    po.resize(other.size());
    for (std::size_t k = 0; k < other.size(); ++k) po[k] = other[k] >= 0 ? p[other[k]] : 0.0;
  }
};

struct Lattice {
  std::vector<double> x, y, r;
  DomainNetwork net;
};

// Equal disks of radius R; columns run along y (straight side walls), rows zig-zag.
inline Lattice hex_columns(int ncol, int nrow, double R)
{
  Lattice l;
  for (int i = 0; i < ncol; ++i)
    for (int j = 0; j < nrow; ++j) {
      l.x.push_back(std::sqrt(3.0) * R * i);
      l.y.push_back(2 * R * j + (i % 2) * R);
      l.r.push_back(R);
    }
  std::vector<GraphEdge> e;
  std::vector<EdgeRank> rank;
  for (auto p :
       find_close_pairs(static_cast<int>(l.x.size()), l.x.data(), l.y.data(), l.r.data(), 1e-9)) {
    e.push_back({p.first, p.second});
    rank.push_back({1.0, pair_signature(p.first, p.second)});
  }
  l.net = build_domain_network(l.x, l.y, e, rank, VoidRule());
  return l;
}

inline Network pipes_of(const Lattice &l, double a, double mu, double R, double S)
{
  Network n;
  const auto &net = l.net;
  n.face_to_domain.assign(net.faces.num_faces(), -1);
  for (int f = 0; f < net.faces.num_faces(); ++f)
    if (net.face_class[f] == DOMAIN) {
      n.face_to_domain[f] = static_cast<int>(n.volume.size());
      n.volume.push_back(net.geometry[f].area);
      n.cy.push_back(net.geometry[f].cy);
      n.storage.push_back(S);
      n.fixed.push_back(0);
    }
  const HalfEdgeGraph g(l.x, l.y, net.edges);
  for (int f = 0; f < net.faces.num_faces(); ++f) {
    if (net.face_class[f] != DOMAIN) continue;
    for (int k = 0; k < net.faces.size(f); ++k) {
      const int h = net.faces.cycle(f)[k];
      const int o = n.face_to_domain[net.faces.face_of[HalfEdgeGraph::twin(h)]];
      n.other.push_back(o);
      n.cond.push_back(o >= 0 ? conductance(a, mu, 2 * R) : 0.0); // impermeable rim
    }
    n.first.push_back(static_cast<int>(n.other.size()));
  }
  return n;
}

} // namespace seepage_lattice

#endif
