// Specimen generator: geometric validity, porosity of the paper's column, reproducibility.
#include "contact_search.h"
#include "disk_packing.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace pipedomain;

namespace {
void expect_valid(const PackingSpec &s, const std::vector<Disk> &d)
{
  std::vector<double> x, y, r;
  for (const auto &k : d) {
    ASSERT_GE(k.r, s.rmin);
    ASSERT_LE(k.r, s.rmax);
    ASSERT_GE(k.x - k.r, s.xlo - 1e-9 * k.r);
    ASSERT_LE(k.x + k.r, s.xhi + 1e-9 * k.r);
    ASSERT_GE(k.y - k.r, s.ylo - 1e-9 * k.r);
    ASSERT_LE(k.y + k.r, s.yhi + 1e-9 * k.r);
    for (const auto &h : s.holes)
      ASSERT_GE(std::hypot(k.x - h.x, k.y - h.y), (h.r + k.r) * (1 - 1e-9));
    x.push_back(k.x);
    y.push_back(k.y);
    r.push_back(k.r);
  }
  // no overlap beyond round-off: every pair closer than (1 - 1e-9)(ri + rj) is an error
  for (auto [i, j] :
       find_close_pairs(static_cast<int>(d.size()), x.data(), y.data(), r.data(), 0.0))
    ASSERT_GE(std::hypot(x[j] - x[i], y[j] - y[i]), (r[i] + r[j]) * (1 - 1e-9)) << i << " " << j;
}
} // namespace

TEST(DiskPacking, PaperColumnReachesPorosity018)
{
  PackingSpec s; // 1 m x 2 m, radii 0.01-0.015 m
  s.xhi = 1;
  s.yhi = 2;
  for (std::uint64_t seed : {1, 2, 3}) {
    s.seed = seed;
    PackingStats st;
    const auto d = pack_disks(s, &st);
    expect_valid(s, d);
    EXPECT_NEAR(st.porosity, 0.18, 0.01) << "seed " << seed;
    EXPECT_GT(st.mean_coordination, 3.5); // each disk placed touching two others
    EXPECT_LT(st.seconds, 120.0);
    // radii stay close to uniform: mean within 2 % of (rmin + rmax) / 2
    double mean = 0;
    for (const auto &k : d) mean += k.r;
    EXPECT_NEAR(mean / d.size(), 0.0125, 0.02 * 0.0125);
  }
}

TEST(DiskPacking, HoleAndZonesAreHonoured)
{
  PackingSpec s;
  s.xhi = 1.5;
  s.yhi = 1.5;
  s.holes.push_back({0.75, 0.75, 0.3});
  Zone ring;
  ring.type = 3;
  ring.cx = ring.cy = 0.75;
  ring.r_in = 0.3;
  ring.r_out = 0.36;
  Zone band;
  band.type = 2;
  band.polygon = {0, 1.2, 1.5, 1.3, 1.5, 1.4, 0, 1.3};
  s.zones = {band, ring};
  const auto d = pack_disks(s);
  expect_valid(s, d);
  int n2 = 0, n3 = 0;
  for (const auto &k : d) {
    const double rc = std::hypot(k.x - 0.75, k.y - 0.75);
    if (k.type == 3) {
      ++n3;
      EXPECT_TRUE(rc >= 0.3 && rc < 0.36);
    } else if (k.type == 2) {
      ++n2;
      EXPECT_TRUE(band.contains(k.x, k.y));
    } else {
      EXPECT_FALSE(band.contains(k.x, k.y) || (rc >= 0.3 && rc < 0.36));
    }
  }
  EXPECT_GT(n2, 50);
  EXPECT_GT(n3, 50);
}

TEST(DiskPacking, ReproducibleFromSeed)
{
  PackingSpec s;
  s.xhi = 0.4;
  s.yhi = 0.4;
  s.seed = 9;
  const auto a = pack_disks(s), b = pack_disks(s);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].x, b[i].x);
    EXPECT_EQ(a[i].r, b[i].r);
  }
  s.seed = 10;
  const auto c = pack_disks(s);
  EXPECT_TRUE(c.size() != a.size() || c[5].x != a[5].x);
}

TEST(DiskPacking, BadSpecIsRejected)
{
  PackingSpec s;
  s.rmin = 0.02;
  s.rmax = 0.01;
  EXPECT_THROW(pack_disks(s), std::invalid_argument);
  s = PackingSpec();
  s.xhi = s.xlo;
  EXPECT_THROW(pack_disks(s), std::invalid_argument);
}

// Specs that would hang, overflow or give a porosity above 1 are refused before packing.
TEST(DiskPacking, SpecsThatCannotGiveASensiblePackingAreRefusedWithTheReason)
{
  auto reason = [](const pipedomain::PackingSpec &s) {
    return s.validate();
  };
  pipedomain::PackingSpec ok;
  EXPECT_EQ(reason(ok), "");
  pipedomain::PackingSpec tiny = ok;
  tiny.rmin = 1e-6; // gap filling down to 1e-6 m in a 1 m box: 3e11 disks
  EXPECT_NE(reason(tiny).find("raise rmin"), std::string::npos) << reason(tiny);
  pipedomain::PackingSpec unbounded = ok;
  unbounded.xhi = INFINITY;
  EXPECT_NE(reason(unbounded).find("finite"), std::string::npos);
  pipedomain::PackingSpec outside = ok;
  outside.holes.push_back({5.0, 5.0, 0.2});
  EXPECT_NE(reason(outside).find("hole 1 reaches outside the box"), std::string::npos);
  pipedomain::PackingSpec overlap = ok;
  overlap.holes.push_back({0.5, 0.5, 0.2});
  overlap.holes.push_back({0.6, 0.5, 0.2});
  EXPECT_NE(reason(overlap).find("holes 1 and 2 overlap"), std::string::npos);
  // a hole inside the box: the porosity is that of the disks in the box minus the hole
  pipedomain::PackingSpec holed = ok;
  holed.holes.push_back({0.5, 0.5, 0.2});
  pipedomain::PackingStats st;
  pack_disks(holed, &st);
  EXPECT_GT(st.porosity, 0.0);
  EXPECT_LT(st.porosity, 0.3);
}
