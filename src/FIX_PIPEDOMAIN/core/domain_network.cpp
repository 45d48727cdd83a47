#include "domain_network.h"

#include <numeric>

namespace pipedomain {

namespace {
  int find_root(std::vector<int> &parent, int v)
  {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  }
} // namespace

DomainNetwork build_domain_network(const std::vector<double> &x, const std::vector<double> &y,
                                   const std::vector<GraphEdge> &edges,
                                   const std::vector<EdgeRank> &rank, const VoidRule &rule)
{
  DomainNetwork net;
  net.planarity = make_planar(x, y, edges, rank);
  for (std::size_t k = 0; k < edges.size(); ++k)
    if (net.planarity.kept[k]) {
      net.edge_index.push_back(static_cast<int>(k));
      net.edges.push_back(edges[k]);
    }
  const HalfEdgeGraph g(x, y, net.edges);
  net.faces = trace_faces(g);

  std::vector<int> parent(x.size());
  std::iota(parent.begin(), parent.end(), 0);
  for (const auto &e : net.edges) parent[find_root(parent, e.u)] = find_root(parent, e.v);
  for (std::size_t v = 0; v < x.size(); ++v)
    net.components += find_root(parent, static_cast<int>(v)) == static_cast<int>(v);

  const int nf = net.faces.num_faces();
  net.geometry.resize(nf);
  net.face_class.resize(nf);
  std::vector<int> idx;
  for (int f = 0; f < nf; ++f) {
    idx.clear();
    for (int k = 0; k < net.faces.size(f); ++k) idx.push_back(g.origin(net.faces.cycle(f)[k]));
    net.geometry[f] = polygon_geometry_indexed(idx.size(), idx.data(), x.data(), y.data());
    net.face_class[f] =
        classify_face(net.faces.size(f), net.geometry[f].area, net.geometry[f].perimeter, rule);
    net.domains += net.face_class[f] == DOMAIN;
    net.cavities += net.face_class[f] == CAVITY;
    net.outer += net.face_class[f] == OUTER;
  }
  const int ne = static_cast<int>(net.edges.size());
  net.left.resize(ne);
  net.right.resize(ne);
  for (int k = 0; k < ne; ++k) {
    const int l = net.left[k] = net.faces.face_of[2 * k];
    const int r = net.right[k] = net.faces.face_of[2 * k + 1];
    const bool dl = net.face_class[l] == DOMAIN, dr = net.face_class[r] == DOMAIN;
    if (l == r) {
      if (dl) ++net.inner_edges;
    } else if (dl && dr) {
      ++net.pipes;
    } else if (dl || dr) {
      ++net.pipes;
      ++net.boundary_pipes;
    }
  }
  return net;
}

} // namespace pipedomain
