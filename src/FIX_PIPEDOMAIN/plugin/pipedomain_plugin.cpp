// The package as a LAMMPS plugin (LAMMPS 2025 with the PLUGIN package): `plugin load
// pipedomainplugin.so` registers every style of the package's table (pipedomain_register.cpp)
// with LAMMPS's own plugin registry. Built only by the plugin mode of CMakeLists.txt.
#include "lammpsplugin.h"
#include "pipedomain_register.h"
#include "version.h"

using pipedomain::StyleInfo;

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  auto register_plugin = reinterpret_cast<lammpsplugin_regfunc>(regfunc);
  for (const StyleInfo &s : pipedomain::package_styles()) {
    lammpsplugin_t p;
    p.version = LAMMPS_VERSION;
    p.style = s.kind_name();
    p.name = s.name;
    p.info = s.summary ? s.summary : "internal style of FIX_PIPEDOMAIN";
    p.author = "FIX_PIPEDOMAIN developers";
    // LAMMPS casts the factory back to the creator type of the style kind
    switch (s.kind) {
      case StyleInfo::BOND:
        p.creator.v1 = reinterpret_cast<lammpsplugin_factory1 *>(s.create.bond);
        break;
      case StyleInfo::COMMAND:
        p.creator.v1 = reinterpret_cast<lammpsplugin_factory1 *>(s.create.command);
        break;
      case StyleInfo::FIX:
        p.creator.v2 = reinterpret_cast<lammpsplugin_factory2 *>(s.create.fix);
        break;
      case StyleInfo::COMPUTE:
        p.creator.v2 = reinterpret_cast<lammpsplugin_factory2 *>(s.create.compute);
        break;
    }
    p.handle = handle;
    (*register_plugin)(&p, lmp);
  }
}
