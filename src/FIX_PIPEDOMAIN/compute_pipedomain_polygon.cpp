#include "compute_pipedomain_polygon.h"
#include "pipedomain_citation.h"

#include "comm.h"
#include "domain.h"
#include "error.h"
#include "group.h"
#include "memory.h"
#include "modify.h"
#include "update.h"

#include <algorithm>

using namespace LAMMPS_NS;
using Network = FixPipedomainNetwork;

ComputePipedomainPolygon::ComputePipedomainPolygon(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), net(nullptr), maxrows_local(0), local_rows(nullptr)
{
  cite_pipedomain_paper(lmp);
  // the keywords are the network's: passed on as given
  network_id = std::string(id) + "_NETWORK";
  std::string cmd =
      fmt::format("{} {} PIPEDOMAIN/NETWORK {}", network_id, group->names[igroup], id);
  for (int i = 3; i < narg; ++i) cmd += std::string(" ") + arg[i];
  modify->add_fix(cmd);
  net = dynamic_cast<Network *>(modify->fix[modify->find_fix(network_id)]);

  vector_flag = 1;
  size_vector = Network::NOUTPUT;
  extvector = 0;
  local_flag = 1;
  size_local_rows = 0;
  size_local_cols = 6;
  std::fill(values, values + Network::NOUTPUT, 0.0);
  vector = values;
}

ComputePipedomainPolygon::~ComputePipedomainPolygon()
{
  if (modify && modify->find_fix(network_id) >= 0) modify->delete_fix(network_id);
  memory->destroy(local_rows);
}

void ComputePipedomainPolygon::init()
{
  const int ifix = modify->find_fix(network_id);
  if (ifix < 0) error->all(FLERR, "Compute pipedomain/polygon {} lost its fix {}", id, network_id);
  net = dynamic_cast<Network *>(modify->fix[ifix]);
}

void ComputePipedomainPolygon::compute_vector()
{
  invoked_vector = update->ntimestep;
  if (!net->built())
    error->all(FLERR, "Compute pipedomain/polygon {} has no network before a run (run 0 will do)",
               id);
  net->geometry(false);
  std::copy(net->global, net->global + Network::NOUTPUT, values);
  // the total area is output only: summed here, not on the per-step path
  double area = 0.0;
  for (double a : net->dom_area) area += a;
  if (comm->me == 0) // the split domains' areas are the same on every rank
    for (double a : net->split_area) area += a;
  MPI_Allreduce(&area, &values[Network::DOMAIN_AREA], 1, MPI_DOUBLE, MPI_SUM, world);
}

// one row per owned domain, and the split domains and voids once (on rank 0): id, centroid,
// area, vertices, class
void ComputePipedomainPolygon::compute_local()
{
  invoked_local = update->ntimestep;
  if (!net->built())
    error->all(FLERR, "Compute pipedomain/polygon {} has no network before a run (run 0 will do)",
               id);
  net->geometry(true);
  const int nd = net->num_domains();
  const int nv = comm->me == 0 ? static_cast<int>(net->voids.size()) : 0;
  const int ns = comm->me == 0 ? net->num_splits() : 0;
  const int nrows = nd + ns + nv;
  if (nrows > maxrows_local) {
    maxrows_local = nrows;
    memory->destroy(local_rows);
    memory->create(local_rows, maxrows_local, size_local_cols, "pipedomain/polygon:local");
  }
  for (int d = 0; d < nd; ++d) {
    double *r = local_rows[d];
    r[0] = static_cast<double>(net->dom_id[d]);
    r[1] = net->dom_cx[d];
    r[2] = net->dom_cy[d];
    r[3] = net->dom_area[d];
    r[4] = net->dom_first[d + 1] - net->dom_first[d];
    r[5] = pipedomain::DOMAIN;
  }
  for (int sp = 0; sp < ns; ++sp) {
    double *r = local_rows[nd + sp];
    r[0] = static_cast<double>(net->splits[sp].id);
    r[1] = net->split_cx[sp];
    r[2] = net->split_cy[sp];
    r[3] = net->split_area[sp];
    r[4] = static_cast<double>(net->splits[sp].x.size());
    r[5] = pipedomain::DOMAIN;
  }
  for (int v = 0; v < nv; ++v) {
    const auto &vd = net->voids[v];
    double *r = local_rows[nd + ns + v];
    r[0] = static_cast<double>(vd.id);
    r[1] = vd.cx;
    r[2] = vd.cy;
    r[3] = vd.area;
    r[4] = static_cast<double>(vd.x.size());
    r[5] = vd.face_class;
  }
  size_local_rows = nrows;
  array_local = local_rows;
}

double ComputePipedomainPolygon::memory_usage()
{
  return static_cast<double>(maxrows_local) * size_local_cols * sizeof(double);
}
