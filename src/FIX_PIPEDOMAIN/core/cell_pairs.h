/* FIX_PIPEDOMAIN core: the pairs of one grid cell's edges that the planarity test examines
   exactly. Each cell of make_planar's grid lists the edges whose boxes cover it; a pair is a
   candidate where the two edges share no vertex, their boxes meet, and this cell holds the
   lower-left corner of the boxes' overlap (so that a pair is examined in one cell only).
   Almost every pair fails (in a bonded packing of 100,000 disks 1.7 million pairs are
   filtered for a few hundred candidates), so the filter is the cost: four pairs at a time in
   the lanes of SSE2 registers, from the cell's entries laid out field by field. The lanes
   make the decisions of the one-pair filter, NaN included (tests/test_cell_pairs.cpp), and
   give the candidates in the same order. */

#ifndef PIPEDOMAIN_CELL_PAIRS_H
#define PIPEDOMAIN_CELL_PAIRS_H

#include <algorithm>
#include <cstdint>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace pipedomain {

// One edge in one cell's list: its box (x lo, x hi, y lo, y hi), the cell of the box's
// lower-left corner, the edge and its ends. The box is in floats: it only filters pairs for
// the exact test, and rounding is monotone (a <= b gives float(a) <= float(b)), so boxes that
// meet still meet.
struct CellEntry {
  float box[4];
  std::uint32_t cx, cy;
  int edge, u, v;
};

// The one-pair filter of p and q, entries of cell (cx, cy).
inline bool candidate_pair(const CellEntry &p, const CellEntry &q, std::uint32_t cx,
                           std::uint32_t cy)
{
  // the three filters without branches (& not &&): almost every pair fails one, at random, so
  // one branch that is nearly always taken is cheaper than three
  const bool shared = (p.u == q.u) | (p.u == q.v) | (p.v == q.u) | (p.v == q.v);
  const bool boxes_meet = (std::max(p.box[0], q.box[0]) <= std::min(p.box[1], q.box[1])) &
                          (std::max(p.box[2], q.box[2]) <= std::min(p.box[3], q.box[3]));
  // the cell of the overlap's lower-left corner: the cell map is monotone, so its cell is the
  // larger of the two boxes' lower-left cells
  const bool here = (std::max(p.cx, q.cx) == cx) & (std::max(p.cy, q.cy) == cy);
  return !shared & boxes_meet & here;
}

// One cell's entries field by field (padded by three, for the last lanes' loads).
struct CellLanes {
  std::vector<float> xlo, xhi, ylo, yhi;
  std::vector<std::int32_t> u, v;
  std::vector<std::uint32_t> cx, cy;
  void load(const CellEntry *g0, const CellEntry *g1)
  {
    const std::size_t n = g1 - g0;
    auto fit = [n](auto &lane) {
      if (lane.size() < n + 3) lane.resize(n + 3);
    };
    fit(xlo);
    fit(xhi);
    fit(ylo);
    fit(yhi);
    fit(u);
    fit(v);
    fit(cx);
    fit(cy);
    for (std::size_t k = 0; k < n; ++k) {
      const CellEntry &e = g0[k];
      xlo[k] = e.box[0];
      xhi[k] = e.box[1];
      ylo[k] = e.box[2];
      yhi[k] = e.box[3];
      u[k] = e.u;
      v[k] = e.v;
      cx[k] = e.cx;
      cy[k] = e.cy;
    }
  }
  std::size_t bytes() const
  {
    return 4 * (xlo.capacity() + xhi.capacity() + ylo.capacity() + yhi.capacity() + u.capacity() +
                v.capacity() + cx.capacity() + cy.capacity());
  }
};

// visit(i, j) for every candidate pair g0[i], g0[j] (i < j) of the cell (cx, cy) whose
// entries are g0 .. g1, in order of i, then j. Every entry of a cell's list has its
// lower-left cell at or below and left of the cell (its box covers the cell), which the
// lanes' test of the cell reads: max(p.cx, q.cx) == cx is p.cx == cx or q.cx == cx.
template <class Visit>
void for_candidate_pairs(const CellEntry *g0, const CellEntry *g1, std::uint32_t cx,
                         std::uint32_t cy, CellLanes &lanes, Visit &&visit)
{
  const int n = static_cast<int>(g1 - g0);
#if defined(__SSE2__)
  if (n < 3) { // one pair at most: the lanes would cost more than they save
#else
  (void)lanes;
#endif
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j)
        if (candidate_pair(g0[i], g0[j], cx, cy)) visit(i, j);
#if defined(__SSE2__)
    return;
  }
  lanes.load(g0, g1);
  const __m128i cxs = _mm_set1_epi32(static_cast<int>(cx)),
                cys = _mm_set1_epi32(static_cast<int>(cy));
  const __m128i lane = _mm_set_epi32(3, 2, 1, 0), count = _mm_set1_epi32(n);
  auto load_i = [](const void *p) {
    return _mm_loadu_si128(static_cast<const __m128i *>(p));
  };
  for (int i = 0; i + 1 < n; ++i) {
    const __m128i pu = _mm_set1_epi32(lanes.u[i]), pv = _mm_set1_epi32(lanes.v[i]);
    const __m128i px_here = _mm_set1_epi32(lanes.cx[i] == cx ? -1 : 0),
                  py_here = _mm_set1_epi32(lanes.cy[i] == cy ? -1 : 0);
    const __m128 pxlo = _mm_set1_ps(lanes.xlo[i]), pxhi = _mm_set1_ps(lanes.xhi[i]),
                 pylo = _mm_set1_ps(lanes.ylo[i]), pyhi = _mm_set1_ps(lanes.yhi[i]);
    for (int j = i + 1; j < n; j += 4) {
      const __m128i qu = load_i(&lanes.u[j]), qv = load_i(&lanes.v[j]);
      const __m128i shared =
          _mm_or_si128(_mm_or_si128(_mm_cmpeq_epi32(pu, qu), _mm_cmpeq_epi32(pu, qv)),
                       _mm_or_si128(_mm_cmpeq_epi32(pv, qu), _mm_cmpeq_epi32(pv, qv)));
      // std::max(a, b) is (a < b) ? b : a, which _mm_max_ps(b, a) is; std::min(a, b) is
      // (b < a) ? b : a, which _mm_min_ps(b, a) is: the same picks, NaN included
      const __m128 meet_x = _mm_cmple_ps(_mm_max_ps(_mm_loadu_ps(&lanes.xlo[j]), pxlo),
                                         _mm_min_ps(_mm_loadu_ps(&lanes.xhi[j]), pxhi));
      const __m128 meet_y = _mm_cmple_ps(_mm_max_ps(_mm_loadu_ps(&lanes.ylo[j]), pylo),
                                         _mm_min_ps(_mm_loadu_ps(&lanes.yhi[j]), pyhi));
      const __m128i here =
          _mm_and_si128(_mm_or_si128(px_here, _mm_cmpeq_epi32(load_i(&lanes.cx[j]), cxs)),
                        _mm_or_si128(py_here, _mm_cmpeq_epi32(load_i(&lanes.cy[j]), cys)));
      const __m128i inside = _mm_cmplt_epi32(_mm_add_epi32(lane, _mm_set1_epi32(j)), count);
      const __m128i keep =
          _mm_andnot_si128(shared, _mm_and_si128(_mm_castps_si128(_mm_and_ps(meet_x, meet_y)),
                                                 _mm_and_si128(here, inside)));
      for (int bits = _mm_movemask_ps(_mm_castsi128_ps(keep)); bits != 0; bits &= bits - 1)
        visit(i, j + __builtin_ctz(static_cast<unsigned>(bits)));
    }
  }
#endif
}

} // namespace pipedomain

#endif
