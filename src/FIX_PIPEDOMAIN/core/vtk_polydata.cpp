#include "vtk_polydata.h"

#include <cstdio>

namespace pipedomain {

bool write_vtk_network(const std::string &path, const std::string &title,
                       const std::vector<std::string> &field_names,
                       const std::vector<VtkCell> &domains, const std::vector<VtkCell> &voids)
{
  FILE *fp = std::fopen(path.c_str(), "w");
  if (!fp) return false;
  std::size_t npoints = 0, nd = 0, nv = 0;
  for (const auto &c : domains) nd += c.x.size();
  for (const auto &c : voids) nv += c.x.size();
  npoints = nd + nv;
  std::fprintf(fp, "# vtk DataFile Version 3.0\n%s\nASCII\nDATASET POLYDATA\n", title.c_str());
  std::fprintf(fp, "POINTS %zu double\n", npoints);
  for (const auto *set : {&voids, &domains})
    for (const auto &c : *set)
      for (std::size_t k = 0; k < c.x.size(); ++k)
        std::fprintf(fp, "%.17g %.17g 0\n", c.x[k], c.y[k]);
  std::size_t base = 0;
  if (!voids.empty()) {
    std::fprintf(fp, "LINES %zu %zu\n", voids.size(), voids.size() * 2 + nv);
    for (const auto &c : voids) {
      std::fprintf(fp, "%zu", c.x.size() + 1);
      for (std::size_t k = 0; k < c.x.size(); ++k) std::fprintf(fp, " %zu", base + k);
      std::fprintf(fp, " %zu\n", base);
      base += c.x.size();
    }
  }
  if (!domains.empty()) {
    std::fprintf(fp, "POLYGONS %zu %zu\n", domains.size(), domains.size() + nd);
    for (const auto &c : domains) {
      std::fprintf(fp, "%zu", c.x.size());
      for (std::size_t k = 0; k < c.x.size(); ++k) std::fprintf(fp, " %zu", base + k);
      std::fprintf(fp, "\n");
      base += c.x.size();
    }
  }
  std::fprintf(fp, "CELL_DATA %zu\n", voids.size() + domains.size());
  for (std::size_t f = 0; f < field_names.size(); ++f) {
    std::fprintf(fp, "SCALARS %s double 1\nLOOKUP_TABLE default\n", field_names[f].c_str());
    for (const auto *set : {&voids, &domains})
      for (const auto &c : *set)
        std::fprintf(fp, "%.17g\n", f < c.fields.size() ? c.fields[f] : 0.0);
  }
  const bool ok = std::ferror(fp) == 0;
  std::fclose(fp);
  return ok;
}

} // namespace pipedomain
