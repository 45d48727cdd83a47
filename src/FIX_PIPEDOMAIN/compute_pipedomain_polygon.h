/* -*- c++ -*- ----------------------------------------------------------
   FIX_PIPEDOMAIN: compute pipedomain/polygon

   The pipe-domain network of the bond graph of a group, for output: global counts (domains,
   voids, pipes, areas, rebuilds) as a vector and one row per domain and void as a local
   array. The network itself lives in an internal fix (fix_pipedomain_network.h) made here,
   which rebuilds or re-maps it where LAMMPS re-neighbours; flow fixes and write_pipedomain
   read it through network(). See doc/compute_pipedomain_polygon.rst.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(pipedomain/polygon,ComputePipedomainPolygon);
// clang-format on
#else

#ifndef LMP_COMPUTE_PIPEDOMAIN_POLYGON_H
#define LMP_COMPUTE_PIPEDOMAIN_POLYGON_H

#include "compute.h"

#include "fix_pipedomain_network.h"

#include <string>

namespace LAMMPS_NS {

class ComputePipedomainPolygon : public Compute {
 public:
  using Output = FixPipedomainNetwork::Output;

  ComputePipedomainPolygon(class LAMMPS *, int, char **);
  ~ComputePipedomainPolygon() override;
  void init() override;
  void compute_vector() override;
  void compute_local() override;
  double memory_usage() override;

  // the network (valid once a run has set up: check built())
  FixPipedomainNetwork *network() const { return net; }

 private:
  std::string network_id;
  FixPipedomainNetwork *net;
  double values[FixPipedomainNetwork::NOUTPUT];
  int maxrows_local;
  double **local_rows;
};

} // namespace LAMMPS_NS

#endif
#endif
