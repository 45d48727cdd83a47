#include "domain_network.h"

#include "network_build.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace pipedomain {

namespace {
  int find_root(std::vector<int> &parent, int v)
  {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  }

  // the whole graph as one rank's: every vertex a complete seed, tags = indices
  RankGraph whole_graph(const std::vector<double> &x, const std::vector<double> &y,
                        const std::vector<GraphEdge> &edges, const std::vector<EdgeRank> &rank)
  {
    RankGraph g;
    const int nv = static_cast<int>(x.size());
    g.tag.resize(nv);
    std::iota(g.tag.begin(), g.tag.end(), 0);
    g.x = x;
    g.y = y;
    g.complete.assign(nv, 1);
    g.seed.assign(nv, 1);
    g.edges = edges;
    g.edge_type.assign(edges.size(), 1);
    g.rank = rank;
    std::vector<std::vector<std::int64_t>> adj(nv);
    for (const auto &e : edges) {
      adj[e.u].push_back(e.v);
      adj[e.v].push_back(e.u);
    }
    g.partner_first.assign(1, 0);
    for (auto &a : adj) {
      std::sort(a.begin(), a.end());
      g.partners.insert(g.partners.end(), a.begin(), a.end());
      g.partner_first.push_back(static_cast<int>(g.partners.size()));
    }
    return g;
  }
} // namespace

DomainNetwork build_domain_network(const std::vector<double> &x, const std::vector<double> &y,
                                   const std::vector<GraphEdge> &edges,
                                   const std::vector<EdgeRank> &rank, const VoidRule &rule)
{
  const RankGraph g = whole_graph(x, y, edges, rank);
  NetworkBuildParams params;
  params.rule = rule;
  params.slots = 3;
  for (std::size_t v = 0; v < x.size(); ++v)
    params.slots = std::max(params.slots, g.partner_first[v + 1] - g.partner_first[v]);
  params.shell.cutoff = params.shell.edge_max = INFINITY;
  params.face_geometry = true;
  SerialExchange serial;
  MemoryFaceRecords records;
  RankNetwork rn = build_rank_network(g, params, serial, records);

  DomainNetwork net;
  net.planarity = std::move(rn.planarity);
  net.edge_index = std::move(rn.kept_index);
  net.edges = std::move(rn.kept);
  net.faces = std::move(rn.faces);
  net.geometry = std::move(rn.face_geometry);
  const int nf = net.faces.num_faces();
  net.face_class.resize(nf);
  for (int f = 0; f < nf; ++f) {
    net.face_class[f] = static_cast<FaceClass>(rn.face_class[f]);
    net.domains += net.face_class[f] == DOMAIN;
    net.cavities += net.face_class[f] == CAVITY;
    net.outer += net.face_class[f] == OUTER;
  }

  std::vector<int> parent(x.size());
  std::iota(parent.begin(), parent.end(), 0);
  for (const auto &e : net.edges) parent[find_root(parent, e.u)] = find_root(parent, e.v);
  for (std::size_t v = 0; v < x.size(); ++v)
    net.components += find_root(parent, static_cast<int>(v)) == static_cast<int>(v);

  const int ne = static_cast<int>(net.edges.size());
  net.left.resize(ne);
  net.right.resize(ne);
  // pipes counted per edge from the face labels, not from the pipeline's side arrays: the
  // MPI tests compare the two
  for (int k = 0; k < ne; ++k) {
    const int l = net.left[k] = net.faces.face_of[2 * k];
    const int r = net.right[k] = net.faces.face_of[2 * k + 1];
    const bool dl = net.face_class[l] == DOMAIN, dr = net.face_class[r] == DOMAIN;
    if (l == r) {
      if (dl) ++net.inner_edges;
    } else if (dl || dr) {
      ++net.pipes;
      net.boundary_pipes += !(dl && dr);
    }
  }
  return net;
}

} // namespace pipedomain
