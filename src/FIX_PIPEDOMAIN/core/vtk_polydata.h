/* FIX_PIPEDOMAIN core: legacy-VTK polydata (ASCII) of the domain network, readable by
   ParaView and VisIt and by tools/plot_domains.py. Domains are polygons, voids closed
   polylines (a void drawn filled would hide the network it surrounds); every cell carries
   the same named scalar fields. */

#ifndef PIPEDOMAIN_VTK_POLYDATA_H
#define PIPEDOMAIN_VTK_POLYDATA_H

#include <string>
#include <vector>

namespace pipedomain {

struct VtkCell {
  std::vector<double> x, y;   // vertex cycle
  std::vector<double> fields; // one value per field name
};

// Returns false (and writes nothing useful) if the file cannot be opened.
bool write_vtk_network(const std::string &path, const std::string &title,
                       const std::vector<std::string> &field_names,
                       const std::vector<VtkCell> &domains, const std::vector<VtkCell> &voids);

} // namespace pipedomain

#endif
