// The build pipeline of network_build.h, phase by phase.
#include "network_build.h"

#include "group_by_key.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <string>
#include <unordered_set>

namespace pipedomain {

namespace {

  std::uint64_t pair_key(std::int64_t a, std::int64_t b)
  {
    return (static_cast<std::uint64_t>(a) << 32) ^ static_cast<std::uint32_t>(b);
  }

  std::string fmt_g(double v)
  {
    char b[32];
    std::snprintf(b, sizeof(b), "%.6g", v);
    return b;
  }

  struct ClosedFace {
    FaceKey key;
    FaceClass cls;
  };

  struct OwnedFace {
    int face;       // traced face, or -1 for a void
    int void_index; // or -1
    FaceKey key;
    FaceClass cls;
    std::int64_t id;
  };

  struct CornerCandidate {
    int prev, corner, next;
  };

  // The state the phases share: the input, the network being filled, caches
  class Pipeline {
   public:
    Pipeline(const RankGraph &g, const NetworkBuildParams &p, RankExchange &ex,
             FaceRecordStore &rec, NetworkBuildBuffers &buf) :
        g(g),
        params(p), ex(ex), records(rec), buffers(buf)
    {
    }
    RankNetwork run()
    {
      planar_faces();
      stitch_voids();
      assign_ids();
      separate_splits();
      fill_domain_arrays();
      fill_split_sides();
      count_globals();
      return std::move(net);
    }

   private:
    const RankGraph &g;
    const NetworkBuildParams &params;
    RankExchange &ex;
    FaceRecordStore &records;
    NetworkBuildBuffers &buffers;
    RankNetwork net;
    std::vector<ClosedFace> closed;         // classified faces, by traced face (cls 0: not yet)
    std::vector<std::int64_t> scratch_tags; // closed_face's buffers, reused
    std::vector<double> scratch_x, scratch_y;
    std::unordered_map<std::uint64_t, int> void_of_half_edge; // (origin, target) tags -> void
    std::vector<FaceKey> void_keys;
    std::vector<char> demoted; // per traced face: closed here as a domain, but split
    // this rank's stitched half-edges (those leaving its seeds), and which stitched face each
    // is on; after separate_splits, a stitched face's index among the voids (>= 0) or the
    // splits (-1 - s)
    std::vector<int> stitched_half_edge, stitched_face_of;
    std::vector<int> stitched_as;
    std::vector<OwnedFace> owned;
    std::vector<std::int64_t> id_by_face; // ids given here, by traced face (-1: not anchored here)
    // counts of this rank, summed over the ranks at the end (one collective: each waits for
    // the slowest rank); the largest domain over all ranks
    double pipes_here = 0.0, boundary_here = 0.0, inner_here = 0.0, dropped_here = 0.0;
    double planarity_in_full = 1.0; // 0 where the last full test was carried over
    int largest = 0;

    // The seeds with these tags (-1 where none), in one pass over the vertices: few tags are
    // asked for (voids, faces traced from a periodic image), so no table of all seeds is built
    std::vector<int> owned_vertices(const std::vector<std::int64_t> &tags) const
    {
      std::vector<std::pair<std::int64_t, int>> asked(tags.size());
      for (std::size_t n = 0; n < tags.size(); ++n) asked[n] = {tags[n], static_cast<int>(n)};
      std::sort(asked.begin(), asked.end());
      std::vector<int> seed(tags.size(), -1);
      if (asked.empty()) return seed;
      for (int v = 0; v < g.num_vertices(); ++v) {
        if (!g.seed[v] || g.tag[v] < asked.front().first || g.tag[v] > asked.back().first) continue;
        auto it = std::lower_bound(asked.begin(), asked.end(), std::make_pair(g.tag[v], -1));
        for (; it != asked.end() && it->first == g.tag[v]; ++it) seed[it->second] = v;
      }
      return seed;
    }

    // Crossing pipes dropped, the planar graph of the rest and the faces traced from the
    // seeds. A dropped pipe is counted once: by the rank owning its smaller tag.
    void planar_faces()
    {
      PlanarityCache &cache = buffers.planarity_cache;
      if (params.planarity_margin > 0.0 && cache.holds_for(g.tag, g.x, g.y, g.edges)) {
        net.planarity = all_edges_kept(g.edges.size());
        planarity_in_full = 0.0;
      } else {
        net.planarity =
            make_planar(g.x, g.y, g.edges, g.rank, buffers.planarity, params.planarity_margin);
        cache.remember(g.tag, g.x, g.y, g.edges, net.planarity.clearance);
      }
      for (std::size_t e = 0; e < g.edges.size(); ++e) {
        if (net.planarity.kept[e]) {
          net.kept_index.push_back(static_cast<int>(e));
          net.kept.push_back(g.edges[e]);
          net.kept_type.push_back(g.edge_type[e]);
        } else if (net.planarity.reason[e] == PlanarityReport::CONFLICT) {
          const int u = g.edges[e].u, v = g.edges[e].v;
          if (g.seed[g.tag[u] < g.tag[v] ? u : v]) dropped_here += 1.0;
        }
      }
      net.graph.emplace(g.x, g.y, net.kept);
      net.faces = trace_faces(*net.graph, g.complete, g.seed);
      net.face_class.assign(net.faces.num_faces(), 0);
      if (params.face_geometry) net.face_geometry.resize(net.faces.num_faces());
      closed.assign(net.faces.num_faces(), ClosedFace{FaceKey{}, {}});
    }

    // a face closed here: its key (anchor, cycle hash) and class, computed once
    ClosedFace closed_face(int f)
    {
      if (f < static_cast<int>(closed.size()) && closed[f].cls != 0) return closed[f];
      const int n = net.faces.size(f);
      std::vector<std::int64_t> &cyc = scratch_tags;
      std::vector<double> &px = scratch_x, &py = scratch_y;
      cyc.resize(n);
      px.resize(n);
      py.resize(n);
      for (int k = 0; k < n; ++k) {
        const int v = net.graph->origin(net.faces.cycle(f)[k]);
        cyc[k] = g.tag[v];
        px[k] = g.x[v];
        py[k] = g.y[v];
      }
      FaceClass cls;
      if (params.face_geometry) {
        if (f >= static_cast<int>(net.face_geometry.size())) net.face_geometry.resize(f + 1);
        const PolygonGeometry &geo = net.face_geometry[f] =
            polygon_geometry(n, px.data(), py.data());
        cls = classify_face(n, geo.area, geo.perimeter, params.rule);
      } else {
        cls = classify_polygon(n, px.data(), py.data(), params.rule);
      }
      const ClosedFace c{face_key(n, cyc.data()), cls};
      if (f >= static_cast<int>(net.face_class.size())) // traced after planar_faces
        net.face_class.resize(f + 1, 0);
      net.face_class[f] = static_cast<char>(c.cls);
      if (f >= static_cast<int>(closed.size())) closed.resize(f + 1, ClosedFace{FaceKey{}, {}});
      closed[f] = c;
      return c;
    }

    // whether traced face f is closed here as a domain: from the byte per face once it is
    // classified (the face records are 40 bytes apart, read at random here)
    bool closed_domain(int f)
    {
      if (!net.faces.closed[f] || (f < static_cast<int>(demoted.size()) && demoted[f]))
        return false;
      const char c = f < static_cast<int>(net.face_class.size()) ? net.face_class[f] : 0;
      return (c != 0 ? static_cast<FaceClass>(c) : closed_face(f).cls) == DOMAIN;
    }

    // The open half-edges leaving the seeds: those on faces not closed here as domains.
    std::vector<OpenHalfEdge> open_half_edges(std::vector<CornerCandidate> &candidates)
    {
      const HalfEdgeGraph &graph = *net.graph;
      std::vector<OpenHalfEdge> mine;
      for (int v = 0; v < g.num_vertices(); ++v) {
        if (!g.seed[v]) continue;
        const int *out = graph.outgoing(v);
        for (int k = 0; k < graph.degree(v); ++k) {
          const int h = out[k], f = net.faces.face_of[h];
          if (closed_domain(f)) continue;
          const int t = graph.target(h);
          if (!g.complete[t])
            throw NetworkBuildError("pipe partner of atom " + std::to_string(g.tag[v]) +
                                        " beyond the ghost shell",
                                    false);
          add_open(h, mine, candidates);
        }
      }
      return mine;
    }

    // half-edge h (leaving a seed) as a stitching record, and the corner it makes
    void add_open(int h, std::vector<OpenHalfEdge> &mine, std::vector<CornerCandidate> &candidates)
    {
      const HalfEdgeGraph &graph = *net.graph;
      const int v = graph.origin(h), t = graph.target(h), w = graph.target(graph.next(h));
      mine.push_back(
          {g.tag[v], g.tag[t], g.tag[w], g.x[v], g.y[v], g.x[t] - g.x[v], g.y[t] - g.y[v]});
      candidates.push_back({v, t, w});
      stitched_half_edge.push_back(h);
    }

    // The faces beside this rank's sides that it cannot close (they reach beyond its shell)
    // and whose half-edge beside the side leaves another rank's atom and is not in the stitch
    // yet: that half-edge is asked for, into the next stitch. Its face is then a void, or a
    // domain another rank closed, which becomes split (demote_split_faces); either way its id
    // reaches this rank. This rank's sides: every side of a domain anchored here, and the
    // sides leaving its atoms of the faces it demoted. Such a half-edge leaves a ghost, so
    // only the ghosts' half-edges are looked at.
    void unresolved_faces_across(const std::unordered_set<std::uint64_t> &open_keys,
                                 std::vector<OpenHalfEdge> &asked)
    {
      const HalfEdgeGraph &graph = *net.graph;
      for (int t = 0; t < g.num_vertices(); ++t) {
        if (g.seed[t]) continue;
        const int *out = graph.outgoing(t);
        for (int q = 0; q < graph.degree(t); ++q) {
          const int tw = out[q], u = graph.target(tw);
          const int f = net.faces.face_of[HalfEdgeGraph::twin(tw)]; // the side u -> t's face
          if (f < 0) continue;
          const bool split = f < static_cast<int>(demoted.size()) && demoted[f];
          if (split ? !g.seed[u] : !side_of_anchored_domain(f)) continue;
          const std::uint64_t key = pair_key(g.tag[t], g.tag[u]);
          if (open_keys.count(key)) continue;
          int across = net.faces.face_of[tw];
          if (across < 0) across = trace_face_from(net.faces, graph, g.complete, tw);
          if (closed_domain(across)) continue;
          const int w = graph.target(graph.next(tw));
          asked.push_back(
              {g.tag[t], g.tag[u], g.tag[w], g.x[t], g.y[t], g.x[u] - g.x[t], g.y[u] - g.y[t]});
        }
      }
    }

    // a domain closed here and anchored at a seed (owned here)
    bool side_of_anchored_domain(int f)
    {
      return closed_domain(f) &&
             g.seed[net.graph->origin(net.faces.cycle(f)[closed_face(f).key.start])];
    }

    // each half-edge once (several ranks may send it), the same on every rank
    static void unique_records(std::vector<OpenHalfEdge> &rec)
    {
      auto less = [](const OpenHalfEdge &a, const OpenHalfEdge &b) {
        return a.origin < b.origin || (a.origin == b.origin && a.target < b.target);
      };
      std::stable_sort(rec.begin(), rec.end(), less);
      rec.erase(std::unique(rec.begin(), rec.end(),
                            [](const OpenHalfEdge &a, const OpenHalfEdge &b) {
                              return a.origin == b.origin && a.target == b.target;
                            }),
                rec.end());
    }

    // A face this rank closed as a domain whose cycle other ranks could not hold (their open
    // half-edges lie on it): it is split, and its half-edges leaving the seeds here complete
    // the stitch. Every rank that closed it finds this, since each holds the whole cycle.
    std::vector<OpenHalfEdge> demote_split_faces(const std::unordered_set<std::uint64_t> &open_keys,
                                                 std::vector<CornerCandidate> &candidates)
    {
      const HalfEdgeGraph &graph = *net.graph;
      demoted.resize(net.faces.num_faces(), 0);
      std::unordered_set<std::uint64_t> added; // a periodic image traces a face twice
      std::vector<OpenHalfEdge> more;
      for (int f = 0; f < net.faces.num_faces(); ++f) {
        if (!closed_domain(f)) continue;
        const int *cyc = net.faces.cycle(f);
        bool split = false;
        for (int k = 0; k < net.faces.size(f) && !split; ++k)
          split =
              open_keys.count(pair_key(g.tag[graph.origin(cyc[k])], g.tag[graph.target(cyc[k])]));
        if (!split) continue;
        demoted[f] = 1;
        for (int k = 0; k < net.faces.size(f); ++k) {
          const int h = cyc[k];
          if (g.seed[graph.origin(h)] &&
              added.insert(pair_key(g.tag[graph.origin(h)], g.tag[graph.target(h)])).second)
            add_open(h, more, candidates);
        }
      }
      return more;
    }

    // The faces no rank can close alone are voids (cavities, the outer boundary, faces around
    // a periodic box) or split domains: every rank stitches the same cycles from all ranks'
    // open half-edges. Then, in rounds until no rank adds a record (one collective each;
    // none in a build without split faces): a chain that breaks is a face some rank closed
    // as a domain, and those ranks add its half-edges (demote_split_faces); a face beside a
    // domain here that this rank cannot close is asked for (unresolved_faces_across). The
    // stitched faces are kept with the voids until their ids are given (separate_splits).
    void stitch_voids()
    {
      std::vector<CornerCandidate> candidates;
      std::vector<OpenHalfEdge> mine = open_half_edges(candidates);
      std::vector<OpenHalfEdge> open = ex.gather(mine);
      std::vector<StitchedFace> stitched = stitch_faces(open);
      demoted.assign(net.faces.num_faces(), 0);
      for (;;) {
        const bool broken =
            std::any_of(stitched.begin(), stitched.end(), [](const StitchedFace &f) {
              return !f.closed;
            });
        std::unordered_set<std::uint64_t> open_keys;
        for (const OpenHalfEdge &r : open) open_keys.insert(pair_key(r.origin, r.target));
        std::vector<OpenHalfEdge> add;
        if (broken) add = demote_split_faces(open_keys, candidates);
        mine.insert(mine.end(), add.begin(), add.end());
        unresolved_faces_across(open_keys, add);
        std::int64_t any = add.empty() ? 0 : 1;
        ex.max(&any, 1);
        if (!any) break;
        std::vector<OpenHalfEdge> all_add = ex.gather(add);
        open.insert(open.end(), all_add.begin(), all_add.end());
        unique_records(open);
        stitched = stitch_faces(open);
      }
      for (const auto &s : stitched) {
        const int n = static_cast<int>(s.members.size());
        if (!s.closed) shell_too_small(s, open);
        const FaceClass cls =
            s.wraps ? OUTER : classify_face(n, s.geometry.area, s.geometry.perimeter, params.rule);
        std::vector<std::int64_t> tags(n);
        VoidFace vd;
        vd.face_class = cls;
        double px = open[s.members.front()].x, py = open[s.members.front()].y;
        for (int k = 0; k < n; ++k) {
          const OpenHalfEdge &r = open[s.members[k]];
          tags[k] = r.origin;
          void_of_half_edge[pair_key(r.origin, r.target)] = static_cast<int>(net.voids.size());
          vd.x.push_back(px);
          vd.y.push_back(py);
          px += r.dx;
          py += r.dy;
        }
        vd.id = -1;
        vd.wraps = s.wraps;
        vd.area = s.geometry.area;
        vd.cx = s.geometry.cx;
        vd.cy = s.geometry.cy;
        vd.perimeter = s.geometry.perimeter;
        void_keys.push_back(face_key(n, tags.data()));
        net.voids.push_back(std::move(vd));
      }
      for (const auto &cr : candidates) {
        auto it = void_of_half_edge.find(pair_key(g.tag[cr.prev], g.tag[cr.corner]));
        stitched_face_of.push_back(it == void_of_half_edge.end() ? -1 : it->second);
        if (it == void_of_half_edge.end()) continue;
        net.corner_vertex.insert(net.corner_vertex.end(), {cr.prev, cr.corner, cr.next});
        net.corner_void.push_back(it->second);
      }
    }

    // A chain that still breaks after the split faces completed it has a half-edge no rank
    // holds with its face: the shell is too small for the build itself. The error says what
    // cutoff would do.
    [[noreturn]] void shell_too_small(const StitchedFace &s, const std::vector<OpenHalfEdge> &open)
    {
      const OpenHalfEdge &first = open[s.members.front()];
      double xlo = INFINITY, xhi = -INFINITY, ylo = INFINITY, yhi = -INFINITY, px = first.x,
             py = first.y;
      for (int m : s.members) {
        xlo = std::min(xlo, px);
        xhi = std::max(xhi, px);
        ylo = std::min(ylo, py);
        yhi = std::max(yhi, py);
        px += open[m].dx;
        py += open[m].dy;
      }
      const ShellLimits &sh = params.shell;
      const double span = std::hypot(xhi - xlo, yhi - ylo);
      // a broken chain is only a piece of the face: its span says little, double the shell
      const double need = std::max(span + 3.0 * sh.edge_max + 2.0 * sh.skin, 2.0 * sh.cutoff);
      throw NetworkBuildError(
          "a face near atom " + std::to_string(first.origin) +
              " is not held whole by any rank within the ghost shell (cutoff " + fmt_g(sh.cutoff) +
              "): only a piece of it (" + std::to_string(s.members.size()) + " vertices spanning " +
              fmt_g(span) + ") is stitched; use comm_modify cutoff " + fmt_g(need) + " or more",
          true);
    }

    // The faces anchored at each seed, grouped by anchor vertex (first[v] .. first[v+1]-1 of
    // the list): closed domains once (periodic images trace a face twice), and the voids
    struct AnchorGroups {
      std::vector<int> first;
      std::vector<OwnedFace> faces;
    };
    AnchorGroups faces_by_anchor()
    {
      // (anchor, traced face f, or -1 - v for void v), in the order found
      std::vector<std::pair<int, int>> found;
      found.reserve(net.faces.num_faces() + net.voids.size());
      // anchors that are no seed here, by tag: found[at[n]] waits for the seed of tags[n]
      std::vector<std::int64_t> tags;
      std::vector<std::size_t> at;
      for (int f = 0; f < net.faces.num_faces(); ++f) {
        if (!closed_domain(f)) continue;
        const ClosedFace c = closed_face(f);
        // the anchor's vertex in the cycle, if a seed (the only one with its tag), or the
        // seed of its tag (a periodic image's face)
        const int v = net.graph->origin(net.faces.cycle(f)[c.key.start]);
        if (!g.seed[v]) {
          tags.push_back(c.key.origin);
          at.push_back(found.size());
        }
        found.push_back({v, f});
      }
      for (std::size_t vi = 0; vi < net.voids.size(); ++vi) {
        tags.push_back(void_keys[vi].origin);
        at.push_back(found.size());
        found.push_back({-1, -1 - static_cast<int>(vi)});
      }
      const std::vector<int> seed = owned_vertices(tags);
      for (std::size_t n = 0; n < tags.size(); ++n) found[at[n]].first = seed[n];
      found.erase(std::remove_if(found.begin(), found.end(),
                                 [](const std::pair<int, int> &fa) {
                                   return fa.first < 0;
                                 }),
                  found.end());
      return group_by_anchor(found);
    }

    OwnedFace owned_face(int index) const
    {
      if (index >= 0) return {index, -1, closed[index].key, closed[index].cls, -1};
      const int vi = -1 - index;
      return {-1, vi, void_keys[vi], static_cast<FaceClass>(net.voids[vi].face_class), -1};
    }

    // found as groups by anchor, each in the order found (a counting sort); periodic images
    // trace a face twice: the first traced of each (anchor, target) stays
    AnchorGroups group_by_anchor(const std::vector<std::pair<int, int>> &found) const
    {
      std::vector<int> at, fill, sorted;
      group_by_key(
          g.num_vertices(),
          [&](auto &&emit) {
            for (const auto &fa : found) emit(fa.first, fa.second);
          },
          at, fill, sorted);
      AnchorGroups groups;
      groups.first.reserve(g.num_vertices() + 1);
      groups.first.push_back(0);
      groups.faces.reserve(sorted.size());
      for (int v = 0; v < g.num_vertices(); ++v) {
        for (int k = at[v]; k < at[v + 1]; ++k) {
          const OwnedFace o = owned_face(sorted[k]);
          bool twice = false;
          for (std::size_t q = groups.first.back(); q < groups.faces.size() && !twice; ++q)
            twice = groups.faces[q].key.target == o.key.target;
          if (!twice) groups.faces.push_back(o);
        }
        groups.first.push_back(static_cast<int>(groups.faces.size()));
      }
      return groups;
    }

    // Ids kept from the anchor's records while a face's cycle is unchanged (face_identity.h);
    // the new records replace the old, and every void gets the id its anchor's rank gave it.
    // The owned domains end in the order of their anchors (the memory order of the atoms: the
    // per-step loops then walk the atom arrays nearly in order).
    void assign_ids()
    {
      AnchorGroups groups = faces_by_anchor();
      id_by_face.assign(net.faces.num_faces(), -1);
      std::vector<std::int64_t> void_id(net.voids.size(), -1);
      AnchoredFaceLists published;
      std::vector<FaceRecord> now, before; // per anchor; buffers reused over the anchors
      std::vector<std::int64_t> ids;
      published.faces.reserve(groups.faces.size());
      owned.reserve(groups.faces.size());
      for (int v = 0; v < g.num_vertices(); ++v) {
        if (groups.first[v] == groups.first[v + 1]) continue;
        OwnedFace *list = groups.faces.data() + groups.first[v];
        const std::size_t nlist = groups.first[v + 1] - groups.first[v];
        std::sort(list, list + nlist, [](const OwnedFace &p, const OwnedFace &q) {
          return p.key.target < q.key.target;
        });
        if (static_cast<int>(nlist) > params.slots)
          throw NetworkBuildError("atom " + std::to_string(g.tag[v]) + " anchors more than " +
                                      std::to_string(params.slots) + " faces; raise maxpipes",
                                  false);
        now.clear();
        for (std::size_t k = 0; k < nlist; ++k)
          now.push_back({list[k].key.target, list[k].key.hash, -1});
        records.previous(g.tag[v], before);
        const std::int64_t *partners = g.partners.data() + g.partner_first[v];
        assign_face_ids(g.tag[v], params.slots, before, now, partners,
                        g.partner_first[v + 1] - g.partner_first[v], ids);
        const std::size_t first_owned = owned.size();
        published.tag.push_back(g.tag[v]);
        for (std::size_t k = 0; k < nlist; ++k) {
          list[k].id = ids[k];
          published.faces.push_back({list[k].key.target, list[k].key.hash, ids[k], list[k].cls});
          if (list[k].void_index >= 0) {
            void_id[list[k].void_index] = ids[k];
          } else {
            owned.push_back(list[k]);
            id_by_face[list[k].face] = ids[k];
          }
        }
        published.first.push_back(static_cast<int>(published.faces.size()));
        // anchors come in vertex order; one anchor's domains by id
        std::sort(owned.begin() + static_cast<std::ptrdiff_t>(first_owned), owned.end(),
                  [](const OwnedFace &p, const OwnedFace &q) {
                    return p.id < q.id;
                  });
      }
      records.replace(published);
      // each void's id from its anchor's rank, and the largest domain: one reduction
      std::int64_t largest_here = 0;
      for (const OwnedFace &o : owned)
        largest_here = std::max<std::int64_t>(largest_here, net.faces.size(o.face));
      void_id.push_back(largest_here);
      ex.max(void_id.data(), static_cast<int>(void_id.size()));
      for (std::size_t v = 0; v < net.voids.size(); ++v) net.voids[v].id = void_id[v];
      largest = static_cast<int>(void_id.back());
    }

    // the id of a traced face: given here (its anchor is a seed), or from its anchor's
    // records (the same ids for the seeds' faces, and a periodic image's second trace);
    // -1 if it is not known here
    std::int64_t id_of_face(int f)
    {
      if (f < static_cast<int>(id_by_face.size()) && id_by_face[f] >= 0) return id_by_face[f];
      if (!net.faces.closed[f]) return -1;
      const ClosedFace c = closed_face(f);
      return records.id_of(c.key.origin, c.key.target);
    }

    // one side of an owned domain: the face across it, a void or a domain
    void add_side(std::int64_t dom, int h)
    {
      const HalfEdgeGraph &graph = *net.graph;
      const int u = graph.origin(h), t = graph.target(h);
      net.side_vertex.push_back(u);
      net.side_tag.push_back(g.tag[u]);
      net.side_type.push_back(net.kept_type[HalfEdgeGraph::edge(h)]);
      // a void's half-edges lie on faces not closed here as domains (open_half_edges, and
      // the other ranks' alike, or the stitch fails): across a traced domain no lookup
      const int tw = net.faces.face_of[HalfEdgeGraph::twin(h)];
      const bool domain_across = tw >= 0 && closed_domain(tw);
      auto vit = domain_across ? void_of_half_edge.end()
                               : void_of_half_edge.find(pair_key(g.tag[t], g.tag[u]));
      if (vit != void_of_half_edge.end()) {
        const int as = stitched_as[vit->second];
        if (as < 0) { // a split domain across: a pipe between two domains
          const std::int64_t other = net.splits[-1 - as].id;
          net.side_void.push_back(0);
          net.side_other.push_back(other);
          net.side_split.push_back(-1 - as);
          count_pipe(dom, other);
          return;
        }
        net.side_void.push_back(1);
        net.side_other.push_back(net.voids[as].id);
        net.side_split.push_back(-1);
        pipes_here += 1.0;
        boundary_here += 1.0;
        return;
      }
      // traced already nearly always (from a seed); else traced now
      const int across =
          tw >= 0 ? tw : trace_face_from(net.faces, graph, g.complete, HalfEdgeGraph::twin(h));
      const std::int64_t other = id_of_face(across);
      if (other < 0)
        throw NetworkBuildError("the face beside domain " + std::to_string(dom) + " at atom " +
                                    std::to_string(g.tag[u]) +
                                    " is not resolved here (ghost cutoff " +
                                    fmt_g(params.shell.cutoff) + "); raise comm_modify cutoff",
                                false);
      net.side_void.push_back(0);
      net.side_other.push_back(other);
      net.side_split.push_back(-1);
      count_pipe(dom, other);
    }

    // a pipe between two domains is counted by the side in the domain of the smaller id; an
    // edge with one domain on both sides by its two sides
    void count_pipe(std::int64_t dom, std::int64_t other)
    {
      if (other == dom)
        inner_here += 0.5;
      else if (other > dom)
        pipes_here += 1.0;
    }

    // The owned domains as flat arrays (CSR over their sides), each from its anchor.
    void fill_domain_arrays()
    {
      std::size_t sides = 0;
      for (const OwnedFace &o : owned) sides += net.faces.size(o.face);
      net.dom_id.reserve(owned.size());
      net.dom_first.reserve(owned.size() + 1);
      net.side_vertex.reserve(sides);
      net.side_type.reserve(sides);
      net.side_tag.reserve(sides);
      net.side_other.reserve(sides);
      net.side_void.reserve(sides);
      net.side_split.reserve(sides);
      net.dom_first.assign(1, 0);
      for (const OwnedFace &o : owned) {
        const int f = o.face, n = net.faces.size(f), first = net.faces.first[f];
        net.dom_id.push_back(o.id);
        // the cycle from its anchor: two runs, not an index modulo n per side (a division);
        // by index, since add_side may trace a face (half_edges has room for all: no move)
        for (int k = o.key.start; k < n; ++k) add_side(o.id, net.faces.half_edges[first + k]);
        for (int k = 0; k < o.key.start; ++k) add_side(o.id, net.faces.half_edges[first + k]);
        net.dom_first.push_back(static_cast<int>(net.side_vertex.size()));
      }
    }

    // The stitched faces that classify as domains leave the voids for the splits (ids are
    // given alike to both); void indices and corners are renumbered.
    void separate_splits()
    {
      std::vector<VoidFace> stitched = std::move(net.voids);
      net.voids.clear();
      stitched_as.resize(stitched.size());
      for (std::size_t i = 0; i < stitched.size(); ++i) {
        const bool split = stitched[i].face_class == DOMAIN;
        std::vector<VoidFace> &to = split ? net.splits : net.voids;
        stitched_as[i] = split ? -1 - static_cast<int>(to.size()) : static_cast<int>(to.size());
        to.push_back(std::move(stitched[i]));
      }
      std::vector<int> corner_vertex, corner_void;
      for (std::size_t c = 0; c < net.corner_void.size(); ++c) {
        const int as = stitched_as[net.corner_void[c]];
        const int *v = net.corner_vertex.data() + 3 * c;
        if (as >= 0) {
          corner_vertex.insert(corner_vertex.end(), v, v + 3);
          corner_void.push_back(as);
        } else {
          net.split_corner_vertex.insert(net.split_corner_vertex.end(), v, v + 3);
          net.split_corner_split.push_back(-1 - as);
        }
      }
      net.corner_vertex = std::move(corner_vertex);
      net.corner_void = std::move(corner_void);
    }

    // This rank's sides of the split domains (its stitched half-edges on them), grouped by
    // split, after the owned domains' sides
    void fill_split_sides()
    {
      const HalfEdgeGraph &graph = *net.graph;
      std::vector<std::pair<int, int>> by_split; // (split, stitched half-edge)
      for (std::size_t j = 0; j < stitched_half_edge.size(); ++j) {
        const int f = stitched_face_of[j];
        if (f >= 0 && stitched_as[f] < 0)
          by_split.push_back({-1 - stitched_as[f], static_cast<int>(j)});
      }
      std::sort(by_split.begin(), by_split.end());
      net.split_first.assign(1, static_cast<int>(net.side_vertex.size()));
      std::size_t at = 0;
      for (int sp = 0; sp < net.num_splits(); ++sp) {
        for (; at < by_split.size() && by_split[at].first == sp; ++at) {
          const int h = stitched_half_edge[by_split[at].second];
          add_side(net.splits[sp].id, h);
          net.split_next.push_back(graph.target(h));
        }
        net.split_first.push_back(static_cast<int>(net.side_vertex.size()));
      }
    }

    void count_globals()
    {
      double sums[6] = {static_cast<double>(net.num_domains()),
                        pipes_here,
                        boundary_here,
                        inner_here,
                        dropped_here,
                        planarity_in_full};
      ex.sum(sums, 6);
      NetworkCounts &c = net.counts;
      c.domains = sums[0] + static_cast<double>(net.num_splits());
      c.pipes = sums[1];
      c.boundary_pipes = sums[2];
      c.inner_edges = sums[3];
      c.dropped = sums[4];
      c.planarity_in_full = sums[5] > 0.0;
      c.largest_domain = largest;
      for (const auto &sp : net.splits)
        c.largest_domain = std::max(c.largest_domain, static_cast<int>(sp.x.size()));
      int smallest = INT_MAX;
      for (const auto &v : net.voids) {
        if (v.face_class == CAVITY) {
          c.cavity_area += v.area;
          smallest = std::min(smallest, static_cast<int>(v.x.size()));
        } else if (!v.wraps) {
          c.outer_area += -v.area;
        }
      }
      c.smallest_void = smallest == INT_MAX ? 0 : smallest;
    }
  };

} // namespace

RankNetwork build_rank_network(const RankGraph &g, const NetworkBuildParams &params,
                               RankExchange &exchange, FaceRecordStore &records,
                               NetworkBuildBuffers &buffers)
{
  return Pipeline(g, params, exchange, records, buffers).run();
}

RankNetwork build_rank_network(const RankGraph &g, const NetworkBuildParams &params,
                               RankExchange &exchange, FaceRecordStore &records)
{
  NetworkBuildBuffers buffers;
  return build_rank_network(g, params, exchange, records, buffers);
}

// ---- records in memory ----

void MemoryFaceRecords::previous(std::int64_t tag, std::vector<FaceRecord> &out)
{
  out.clear();
  auto it = by_tag.find(tag);
  if (it != by_tag.end())
    for (const auto &a : it->second) out.push_back({a.target, a.hash, a.id});
}

void MemoryFaceRecords::replace(const AnchoredFaceLists &faces)
{
  by_tag.clear();
  for (std::size_t n = 0; n < faces.size(); ++n)
    by_tag[faces.tag[n]].assign(faces.faces.begin() + faces.first[n],
                                faces.faces.begin() + faces.first[n + 1]);
}

std::int64_t MemoryFaceRecords::id_of(std::int64_t origin, std::int64_t target) const
{
  auto it = by_tag.find(origin);
  if (it == by_tag.end()) return -1;
  for (const auto &a : it->second)
    if (a.target == target) return a.id;
  return -1;
}

} // namespace pipedomain
