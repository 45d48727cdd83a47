// compute pipedomain/polygon in LAMMPS (serial): exact lattice results, agreement with the
// LAMMPS-free core on a random packing, a cavity, rebuild only on topology change, the
// planarity test carried over between rebuilds, broken bonds keeping their pipes, restart
// keeping ids, and a domain too big for the ghost shell.
#include "domain_scenes.h"

#include "contact_search.h"
#include "disk_packing.h"
#include "domain_network.h"
#include "face_identity.h"

#include "force.h"
#include "library.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <unistd.h>

using namespace pipedomain;

namespace {

constexpr double R = 0.01;

std::string tmpdir()
{
  static std::string dir;
  if (dir.empty()) {
    char buf[] = "/tmp/pipedomain_polygon_XXXXXX";
    dir = mkdtemp(buf);
  }
  return dir;
}

std::string random_packing(int seed, double w, double h)
{
  const std::string path = tmpdir() + "/pack" + std::to_string(seed) + ".data";
  PackingSpec s;
  s.xhi = w;
  s.yhi = h;
  s.seed = seed;
  write_lammps_data(path, s, pack_disks(s), 2500.0, "polygon test");
  return path;
}

// The serial core on the positions LAMMPS holds now, with the same bonding rule.
struct CoreReference {
  DomainNetwork net;
  std::vector<double> domain_areas;
};

CoreReference core_reference(LammpsSession &s, double tol,
                             const std::vector<std::pair<int, int>> *only = nullptr)
{
  const int n = static_cast<int>(s.lmp->atom->natoms);
  std::vector<double> x(3 * n), r(n), px(n), py(n);
  lammps_gather_atoms(s.lmp, (char *)"x", 1, 3, x.data());
  lammps_gather_atoms(s.lmp, (char *)"radius", 1, 1, r.data());
  for (int i = 0; i < n; ++i) {
    px[i] = x[3 * i];
    py[i] = x[3 * i + 1];
  }
  std::vector<GraphEdge> edges;
  std::vector<EdgeRank> rank;
  const auto pairs = only ? *only : find_close_pairs(n, px.data(), py.data(), r.data(), tol);
  for (const auto &p : pairs) {
    edges.push_back({p.first, p.second});
    const double d = std::hypot(px[p.second] - px[p.first], py[p.second] - py[p.first]);
    rank.push_back({d / (r[p.first] + r[p.second]), pair_signature(p.first + 1, p.second + 1)});
  }
  CoreReference ref;
  ref.net = build_domain_network(px, py, edges, rank, VoidRule());
  for (int f = 0; f < ref.net.faces.num_faces(); ++f)
    if (ref.net.face_class[f] == DOMAIN) ref.domain_areas.push_back(ref.net.geometry[f].area);
  std::sort(ref.domain_areas.begin(), ref.domain_areas.end());
  return ref;
}

std::vector<double> sorted_areas(const std::vector<DomainRow> &rows)
{
  std::vector<double> a;
  for (const auto &r : rows) a.push_back(r.area);
  std::sort(a.begin(), a.end());
  return a;
}

void expect_same_areas(const std::vector<double> &a, const std::vector<double> &b)
{
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) EXPECT_NEAR(a[k], b[k], 1e-12 * b[k]);
}

void start(LammpsSession &s, const std::vector<std::string> &scene,
           const std::string &compute_args = "")
{
  s.cmds(scene);
  s.cmds(bonded_model());
  s.cmd("compute net all pipedomain/polygon " + compute_args);
  s.cmd("thermo_style custom step c_net[*] c_bp[5]");
  s.cmd("run 0");
}

} // namespace

TEST(PipedomainPolygon, HexLatticeExact)
{
  LammpsSession s;
  const int nx = 20, rows = 24;
  start(s, hex_scene(nx, rows / 2));
  EXPECT_EQ(s.eval("c_net[1]"), (rows - 1) * 2 * (nx - 1));
  EXPECT_EQ(s.eval("c_net[2]"), 1);
  EXPECT_EQ(s.eval("c_net[4]"), 2 * (nx - 1) + 2 * (rows - 1));
  EXPECT_EQ(s.eval("c_net[5]"), 0);
  EXPECT_EQ(s.eval("c_net[10]"), 3);
  // Euler, one component: bounded faces = E - V + 1; every bond is a pipe
  const double E = s.eval("c_bp[5]"), V = s.lmp->atom->natoms;
  EXPECT_EQ(s.eval("c_net[1]"), E - V + 1);
  EXPECT_EQ(s.eval("c_net[3]"), E);
  for (const auto &d : all_domains(network(s), MPI_COMM_WORLD)) {
    EXPECT_NEAR(d.area, std::sqrt(3.0) * R * R, 1e-12 * R * R);
    EXPECT_EQ(d.n, 3);
  }
  EXPECT_NEAR(s.eval("c_net[6]"), s.eval("c_net[8]"), 1e-12 * s.eval("c_net[8]"));
}

TEST(PipedomainPolygon, RandomPackingMatchesSerialCore)
{
  for (int seed : {4, 9}) {
    LammpsSession s;
    start(s, data_scene(random_packing(seed, 0.3, 0.3)));
    const CoreReference ref = core_reference(s, 1e-6);
    EXPECT_EQ(s.eval("c_net[1]"), ref.net.domains);
    EXPECT_EQ(s.eval("c_net[2]"), ref.net.cavities + ref.net.outer);
    EXPECT_EQ(s.eval("c_net[3]"), ref.net.pipes);
    EXPECT_EQ(s.eval("c_net[4]"), ref.net.boundary_pipes);
    EXPECT_EQ(s.eval("c_net[12]"), ref.net.inner_edges);
    expect_same_areas(sorted_areas(all_domains(network(s), MPI_COMM_WORLD)), ref.domain_areas);
    // domains and cavities tile the area inside the outer boundary
    EXPECT_NEAR(s.eval("c_net[6]+c_net[7]"), s.eval("c_net[8]"), 1e-12 * s.eval("c_net[8]"));
    EXPECT_GT(s.eval("c_net[1]"), 100);
  }
}

TEST(PipedomainPolygon, HoleIsOneCavityWithBoundaryPipes)
{
  LammpsSession s;
  auto scene = hex_scene(40, 24);
  scene.push_back("region hole cylinder z 0.4 0.42 0.25 INF INF units box");
  scene.push_back("delete_atoms region hole");
  start(s, scene);
  EXPECT_EQ(s.eval("c_net[2]"), 2);
  EXPECT_GT(s.eval("c_net[11]"), 60); // the cavity's vertex count: well above void/vertices
  EXPECT_EQ(s.eval("c_net[10]"), 3);  // and every domain a triangle
  EXPECT_NEAR(s.eval("c_net[6]") / (std::sqrt(3.0) * R * R), s.eval("c_net[1]"), 1e-9);
  EXPECT_NEAR(s.eval("c_net[6]+c_net[7]"), s.eval("c_net[8]"), 1e-12 * s.eval("c_net[8]"));
  EXPECT_GT(s.eval("c_net[7]"), M_PI * 0.25 * 0.25);
  // boundary pipes: the outer rim of 48 rows of 40 disks plus one per cavity edge
  EXPECT_EQ(s.eval("c_net[4]"), 2 * 39 + 2 * 47 + s.eval("c_net[11]"));
}

TEST(PipedomainPolygon, RebuildsOnlyWhenPipesChange)
{
  LammpsSession s;
  start(s, data_scene(random_packing(3, 0.3, 0.3)));
  auto *net = network(s);
  const auto before = all_domains(net, MPI_COMM_WORLD);
  const auto bonded = core_reference(s, 1e-6).net;
  std::vector<std::pair<int, int>> bond_pairs;
  for (const auto &e : bonded.edges) bond_pairs.emplace_back(e.u, e.v);
  ASSERT_EQ(s.eval("c_net[9]"), 1);

  // particles move, lists are rebuilt, the pipes stay: no rebuild, ids kept, areas follow
  s.cmd("displace_atoms all random 2e-5 2e-5 0 4711 units box");
  s.cmd("run 0");
  const auto moved = all_domains(net, MPI_COMM_WORLD);
  EXPECT_EQ(s.eval("c_net[9]"), 1);
  ASSERT_EQ(moved.size(), before.size());
  double change = 0.0;
  for (std::size_t k = 0; k < moved.size(); ++k) {
    EXPECT_EQ(moved[k].id, before[k].id);
    change = std::max(change, std::fabs(moved[k].area - before[k].area));
  }
  EXPECT_GT(change, 0.0);
  expect_same_areas(sorted_areas(moved), core_reference(s, 0.0, &bond_pairs).domain_areas);

  // removing bonds merges domains: one rebuild, faces away from the change keep their ids
  s.cmd("region cut block 0.1 0.2 0.1 0.2 INF INF units box");
  s.cmd("group cut region cut");
  s.cmd("delete_bonds cut multi remove");
  s.cmd("run 0");
  EXPECT_EQ(s.eval("c_net[9]"), 2);
  const auto after = all_domains(net, MPI_COMM_WORLD);
  EXPECT_LT(after.size(), before.size());
  EXPECT_GT(s.eval("c_net[10]"), 12); // the cut region is one large domain now
  EXPECT_NEAR(s.eval("c_net[6]+c_net[7]"), s.eval("c_net[8]"), 1e-12 * s.eval("c_net[8]"));
  int kept = 0;
  for (const auto &a : after) kept += std::binary_search(before.begin(), before.end(), a);
  EXPECT_GT(kept, static_cast<int>(after.size()) * 9 / 10);

  // bonds that break stay pipes: same network, no rebuild
  s.cmd("bond_coeff 1 20e9 2.5 1 1 1 1 80");
  s.cmd("run 1");
  EXPECT_GT(s.eval("c_bp[2]+c_bp[3]"), 0.0);
  EXPECT_EQ(s.eval("c_net[9]"), 2);
  EXPECT_EQ(all_domains(net, MPI_COMM_WORLD).size(), after.size());

  // built after breakage, the broken bonds' pipes keep their material (bond type 1)
  s.cmds({"compute net2 all pipedomain/polygon", "thermo_style custom step c_net2[1]", "run 0"});
  auto *fresh = network(s, "net2");
  EXPECT_EQ(fresh->num_domains(), net->num_domains());
  for (int t : fresh->side_type) EXPECT_EQ(t, 1);
}

// A rebuild after bonds are deleted carries the planarity test over while the particles stay
// near where the last full test saw them (output 14 counts the full tests), and tests in full
// once some have moved further; either way the network is the one a fresh build makes.
TEST(PipedomainPolygon, PlanarityTestCarriedOverWhileParticlesStayNear)
{
  LammpsSession s;
  start(s, data_scene(random_packing(3, 0.3, 0.3)));
  ASSERT_EQ(s.eval("c_net[14]"), 1);
  int fresh_builds = 0;
  auto expect_fresh_network = [&] {
    const std::string id = "fresh" + std::to_string(++fresh_builds);
    s.cmds({"compute " + id + " all pipedomain/polygon",
            "thermo_style custom step c_net[*] c_" + id + "[*]", "run 0"});
    EXPECT_EQ(s.eval("c_" + id + "[14]"), 1); // its own network, tested in full
    for (int k : {1, 2, 3, 4, 5, 12}) {
      const std::string v = "[" + std::to_string(k) + "]";
      EXPECT_EQ(s.eval("c_net" + v), s.eval("c_" + id + v)) << "output " << k;
    }
    expect_same_areas(sorted_areas(all_domains(network(s), MPI_COMM_WORLD)),
                      sorted_areas(all_domains(network(s, id), MPI_COMM_WORLD)));
    s.cmds({"thermo_style custom step c_net[*]", "uncompute " + id});
  };
  // particles moved by at most 3e-5 m, far within the cache's reach (0.45 of the clearance)
  s.cmd("displace_atoms all random 2e-5 2e-5 0 4711 units box");
  s.cmds({"region cut1 block 0.1 0.15 0.1 0.15 INF INF units box", "group cut1 region cut1",
          "delete_bonds cut1 multi remove", "run 0"});
  EXPECT_EQ(s.eval("c_net[9]"), 2);
  EXPECT_EQ(s.eval("c_net[14]"), 1);
  expect_fresh_network();
  // particles 2 mm from where the full test saw them, beyond the cache's reach (0.45 of a
  // clearance of at most twice a 16th of the longest pipe, ~4 mm here): tested in full
  s.cmds({"region inner block 0.05 0.25 0.05 0.25 INF INF units box", "group inner region inner",
          "displace_atoms inner move 0.002 0 0 units box",
          "region cut2 block 0.2 0.25 0.2 0.25 INF INF units box", "group cut2 region cut2",
          "delete_bonds cut2 multi remove", "run 0"});
  EXPECT_EQ(s.eval("c_net[9]"), 3);
  EXPECT_EQ(s.eval("c_net[14]"), 2);
  expect_fresh_network();
}

// Without newton_bond every bond is stored on both of its atoms; the network must be the one
// built from bonds stored once: the same domains (ids, areas, vertex counts) and counts. Also
// across a periodic boundary, where atoms near it hold bonds to partners' images.
TEST(PipedomainPolygon, BondsStoredTwiceGiveTheSameNetwork)
{
  const std::vector<std::vector<std::string>> scenes = {data_scene(random_packing(5, 0.3, 0.3)),
                                                        hex_scene(20, 12, "p f p"),
                                                        hex_scene(20, 12, "p p p")};
  for (const auto &scene : scenes) {
    std::vector<std::vector<DomainRow>> rows;
    std::vector<std::vector<double>> counts;
    for (const char *newton : {"on", "on off"}) {
      LammpsSession s;
      s.cmds(with_newton(scene, newton));
      s.cmds(harmonic_bonded_model());
      s.cmds({"compute net all pipedomain/polygon", "thermo_style custom step c_net[*]", "run 0"});
      const int newton_bond = s.lmp->force->newton_bond;
      ASSERT_EQ(newton_bond, std::string(newton) == "on" ? 1 : 0);
      LAMMPS_NS::bigint stored = 0; // one rank: every bond on one end, or on both
      for (int i = 0; i < s.lmp->atom->nlocal; ++i) stored += s.lmp->atom->num_bond[i];
      ASSERT_GT(s.lmp->atom->nbonds, 0);
      ASSERT_EQ(stored, (newton_bond ? 1 : 2) * s.lmp->atom->nbonds);
      rows.push_back(all_domains(network(s), MPI_COMM_WORLD));
      std::vector<double> c;
      for (int k = 1; k <= 12; ++k) c.push_back(s.eval("c_net[" + std::to_string(k) + "]"));
      counts.push_back(c);
    }
    ASSERT_GT(rows[0].size(), 100u);
    ASSERT_EQ(rows[1].size(), rows[0].size());
    for (std::size_t k = 0; k < rows[0].size(); ++k) {
      EXPECT_EQ(rows[1][k].id, rows[0][k].id);
      EXPECT_EQ(rows[1][k].n, rows[0][k].n);
      EXPECT_EQ(rows[1][k].area, rows[0][k].area);
    }
    EXPECT_EQ(counts[1], counts[0]);
  }
}

TEST(PipedomainPolygon, RestartKeepsIds)
{
  const std::string restart = tmpdir() + "/net.restart";
  std::vector<DomainRow> before;
  {
    LammpsSession s;
    start(s, data_scene(random_packing(6, 0.3, 0.3)));
    // a topology change first, so that ids are not just what a fresh build would give
    s.cmds(cut_bonds(0.1, 0.14, 0.1, 0.14));
    before = all_domains(network(s), MPI_COMM_WORLD);
    s.cmd("write_restart " + restart);
  }
  LammpsSession s;
  s.cmds(restarted_scene(restart));
  const auto after = all_domains(network(s), MPI_COMM_WORLD);
  ASSERT_EQ(after.size(), before.size());
  for (std::size_t k = 0; k < after.size(); ++k) {
    EXPECT_EQ(after[k].id, before[k].id);
    EXPECT_EQ(after[k].area, before[k].area);
  }
}

TEST(PipedomainPolygon, WritesVtk)
{
  LammpsSession s;
  start(s, hex_scene(6, 3));
  const std::string path = tmpdir() + "/net.vtk";
  s.cmd("write_pipedomain net " + path);
  FILE *fp = fopen(path.c_str(), "r");
  ASSERT_NE(fp, nullptr);
  char line[256];
  int polygons = -1, lines = -1;
  while (fgets(line, sizeof(line), fp)) {
    sscanf(line, "POLYGONS %d", &polygons);
    sscanf(line, "LINES %d", &lines);
  }
  fclose(fp);
  EXPECT_EQ(polygons, s.eval("c_net[1]"));
  EXPECT_EQ(lines, 1);
}

TEST(PipedomainPolygonDeath, DomainLargerThanGhostShell)
{
  if (std::getenv("OMPI_COMM_WORLD_SIZE") && std::atoi(std::getenv("OMPI_COMM_WORLD_SIZE")) > 1)
    GTEST_SKIP() << "death tests run serially";
  // periodic in x: a 16-vertex pore across x = 0 is traced through ghost images and does not
  // fit in a 0.1 m shell: on one rank it is split over its periodic images, which needs a box
  // not periodic in x or y
  auto scene = hex_scene(30, 10, "p f p", 0.1);
  scene.push_back("region hole cylinder z 0 0.17 0.05 INF INF units box");
  scene.push_back("delete_atoms region hole");
  EXPECT_DEATH(
      {
        LammpsSession s(MPI_COMM_WORLD, "/dev/stderr");
        start(s, scene);
      },
      "a domain of [0-9]+ vertices spans .* more than the ghost shell \\(cutoff 0.1\\) holds; a "
      "domain split over ranks or periodic images needs a box that is not periodic in x or y; "
      "use comm_modify cutoff 0.2");
}

TEST(PipedomainPolygon, ContactsKeywordMakesTouchingPairsPipes)
{
  // the same packing bonded, and unbonded with contacts as pipes: the same network
  const std::string data = random_packing(8, 0.3, 0.3);
  LammpsSession bonded;
  start(bonded, data_scene(data));
  const auto ref = all_domains(network(bonded), MPI_COMM_WORLD);
  LammpsSession touching;
  touching.cmds(data_scene(data));
  touching.cmds({"mass * 1.0", "set type * density/disc 2500", "pair_style zero 0.03",
                 "pair_coeff * *", "bond_style zero", "bond_coeff *",
                 "compute net all pipedomain/polygon contacts yes tol 1e-6",
                 "thermo_style custom step c_net[*]", "run 0"});
  const auto got = all_domains(network(touching), MPI_COMM_WORLD);
  ASSERT_EQ(got.size(), ref.size());
  expect_same_areas(sorted_areas(got), sorted_areas(ref));
  EXPECT_EQ(touching.eval("c_net[3]"), bonded.eval("c_net[3]"));
}
