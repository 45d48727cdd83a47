#include "write_pipedomain.h"

#include "compute_pipedomain_polygon.h"
#include "fix_pipedomain.h"
#include "rank_exchange_mpi.h"
#include "vtk_polydata.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "modify.h"
#include "update.h"

#include <cstring>

using namespace LAMMPS_NS;

void WritePipedomain::command(int narg, char **arg)
{
  if (narg != 2 && narg != 4)
    error->all(FLERR,
               "Illegal write_pipedomain command: write_pipedomain compute-ID file [fix fix-ID]");
  const int icompute = modify->find_compute(arg[0]);
  if (icompute < 0) error->all(FLERR, "write_pipedomain: no compute with ID {}", arg[0]);
  auto *view = dynamic_cast<ComputePipedomainPolygon *>(modify->compute[icompute]);
  if (!view)
    error->all(FLERR, "write_pipedomain: compute {} is not a pipedomain/polygon compute", arg[0]);
  FixPipedomainNetwork *net = view->network();
  // the network needs ghost atoms and their bond lists, which exist once a run has set up
  if (update->first_update == 0 || !net->built())
    error->all(FLERR, "write_pipedomain needs a run (run 0 will do) first");
  // optional seepage fix: its domain pressures become a field
  FixPipedomain *flow = nullptr;
  if (narg == 4) {
    if (strcmp(arg[2], "fix") != 0)
      error->all(FLERR, "write_pipedomain: unknown keyword {}", arg[2]);
    const int ifix = modify->find_fix(arg[3]);
    if (ifix >= 0) flow = dynamic_cast<FixPipedomain *>(modify->fix[ifix]);
    if (!flow) error->all(FLERR, "write_pipedomain: {} is not a fix pipedomain", arg[3]);
  }
  net->geometry(true);

  // per owned domain: id, class, area, pressure, n, then n x and n y
  std::vector<double> mine;
  const double **x = const_cast<const double **>(atom->x);
  for (int d = 0; d < net->num_domains(); ++d) {
    const int n = net->dom_first[d + 1] - net->dom_first[d];
    const double p = flow && d < static_cast<int>(flow->domain_pressures().size())
                         ? flow->domain_pressures()[d]
                         : 0.0;
    mine.insert(mine.end(), {static_cast<double>(net->dom_id[d]), 1.0, net->dom_area[d], p,
                             static_cast<double>(n)});
    for (int c = 0; c < 2; ++c)
      for (int k = 0; k < n; ++k) mine.push_back(x[net->side_atom[net->dom_first[d] + k]][c]);
  }
  const std::vector<double> all = pipedomain::gather_on_root(world, mine);
  if (comm->me != 0) return;

  std::vector<pipedomain::VtkCell> domains, voids;
  for (std::size_t m = 0; m < all.size();) {
    pipedomain::VtkCell c;
    const int n = static_cast<int>(all[m + 4]);
    c.fields = {all[m], all[m + 1], all[m + 2], all[m + 4], all[m + 3]};
    c.x.assign(all.begin() + m + 5, all.begin() + m + 5 + n);
    c.y.assign(all.begin() + m + 5 + n, all.begin() + m + 5 + 2 * n);
    domains.push_back(std::move(c));
    m += 5 + 2 * n;
  }
  // split domains (the same on every rank): their cycle where it was at the last rebuild
  for (int sp = 0; sp < net->num_splits(); ++sp) {
    pipedomain::VtkCell c;
    c.x = net->splits[sp].x;
    c.y = net->splits[sp].y;
    const std::size_t row = net->num_domains() + sp; // the fix's rows: domains, then splits
    const double p = flow && row < flow->domain_pressures().size() ? flow->domain_pressures()[row]
                                                                   : 0.0;
    c.fields = {static_cast<double>(net->splits[sp].id), 1.0, net->split_area[sp],
                static_cast<double>(c.x.size()), p};
    domains.push_back(std::move(c));
  }
  for (const auto &v : net->voids) {
    pipedomain::VtkCell c;
    c.x = v.x;
    c.y = v.y;
    c.fields = {static_cast<double>(v.id), static_cast<double>(v.face_class), v.area,
                static_cast<double>(v.x.size()), 0.0};
    voids.push_back(std::move(c));
  }
  const std::string title =
      fmt::format("pipe-domain network of compute {} at step {}", arg[0], update->ntimestep);
  std::vector<std::string> fields = {"id", "class", "area", "vertices"};
  if (flow) fields.push_back("pressure");
  if (!pipedomain::write_vtk_network(arg[1], title, fields, domains, voids))
    error->one(FLERR, "write_pipedomain: cannot write {}", arg[1]);
}
