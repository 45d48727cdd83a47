// Bad input ends in a LAMMPS error naming the command and the problem (death tests, serial).
// One table row per case: the set-up, the offending command and the message it must give.
#include "lammps_session.h"

#include <gtest/gtest.h>

#include <cstdlib>

namespace {
bool parallel_run()
{
  const char *n = std::getenv("OMPI_COMM_WORLD_SIZE");
  return n && std::atoi(n) > 1;
}

// Two disks in a box; the variations are what the error cases need to get wrong.
enum Scene { PLAIN, BONDED, NO_RADIUS, THREE_D, NO_GHOST_VELOCITY, PERIODIC_BONDED };

std::vector<std::string> scene(Scene kind)
{
  const bool disks = kind != NO_RADIUS;
  std::vector<std::string> s = {"units si"};
  if (kind != THREE_D) s.push_back("dimension 2");
  s.push_back(kind == THREE_D           ? "boundary f f f"
              : kind == PERIODIC_BONDED ? "boundary p p p"
                                        : "boundary f f p");
  s.push_back(disks ? "atom_style hybrid sphere bond" : "atom_style bond");
  s.push_back("newton on");
  s.push_back(kind == NO_GHOST_VELOCITY ? "comm_modify vel no" : "comm_modify vel yes");
  s.push_back(kind == THREE_D ? "region box block -1 1 -1 1 -1 1"
                              : "region box block -1 1 -1 1 -0.5 0.5");
  s.push_back("create_box 1 box bond/types 1 extra/bond/per/atom 4 extra/special/per/atom 8");
  s.push_back("create_atoms 1 single 0 0 0");
  s.push_back("create_atoms 1 single 0.02 0 0");
  if (disks) s.push_back("set atom * diameter 0.02");
  if (kind != NO_RADIUS && kind != THREE_D) s.push_back("set atom * density/disc 2500");
  // the periodic scene keeps the default ghost cutoff (pair cutoff + skin) small
  s.insert(s.end(),
           {"mass * 1.0", kind == PERIODIC_BONDED ? "pair_style zero 0.03" : "pair_style zero 0.1",
            "pair_coeff * *"});
  if (kind != PLAIN) {
    s.insert(s.end(), {"bond_style parallel", "bond_coeff 1 20e9 2.5 1 1 2e8 1e8 80"});
    // create_bonds/contact needs radii and 2D: those scenes bond the pair by hand
    s.push_back(disks && kind != THREE_D ? "create_bonds/contact all btype 1"
                                         : "create_bonds single/bond 1 1 2");
  }
  return s;
}

struct ErrorCase {
  const char *name;
  Scene setup;
  std::string bad;     // the command that must fail
  const char *message; // regular expression the LAMMPS error must match
};

const std::string material_file = std::string(PIPEDOMAIN_POTENTIALS_DIR) + "/sun2022.parallel";

const ErrorCase cases[] = {
    {"BondCoeffArgumentCount", BONDED, "bond_coeff 1 20e9 2.5 1",
     "Bond_coeff for bond style parallel takes"},
    {"BondCoeffNonPositiveModulus", BONDED, "bond_coeff 1 -20e9 2.5 1 1 2e8 1e8 80",
     "bond style parallel: bond modulus must be > 0"},
    {"BondCoeffZeroStrength", BONDED, "bond_coeff 1 20e9 2.5 1 1 0 1e8 80",
     "tensile strength must be > 0"},
    {"BondCoeffMissingMaterial", BONDED, "bond_coeff 1 file " + material_file + " granite",
     "material 'granite' not found"},
    {"BondCoeffMissingFile", BONDED, "bond_coeff 1 file nope.parallel rock",
     "cannot open material file nope.parallel \\(tried nope.parallel, "
     ".*potentials/nope.parallel\\)"},
    {"BondStyleUnknownKeyword", PLAIN, "bond_style parallel smooth yes",
     "Bond style parallel: unknown keyword 'smooth'"},
    {"BondStyleNeedsRadius", NO_RADIUS, "run 0",
     "Bond style parallel requires atom attributes radius, omega and torque"},
    {"BondStyleIs2DOnly", THREE_D, "run 0", "Bond style parallel is 2D only"},
    {"BondStyleNeedsGhostVelocities", NO_GHOST_VELOCITY, "run 0", "comm_modify vel yes"},
    {"DampingCoefficientOutOfRange", PLAIN, "fix d all damping/local 1.2",
     "Fix damping/local: coefficients must be in"},
    {"DampingUnknownKeyword", PLAIN, "fix d all damping/local 0.7 torque 0.5",
     "Fix damping/local: unknown keyword 'torque'"},
    {"ComputeUnknownValue", BONDED, "compute c all bond/parallel strain",
     "Compute bond/parallel: unknown value or keyword 'strain'"},
    {"CreateBondsBadTolerance", PLAIN, "create_bonds/contact all btype 1 tol -1",
     "Create_bonds/contact: tol must be in"},
    {"CreateBondsBadBondType", PLAIN, "create_bonds/contact all btype 4",
     "Create_bonds/contact: bond type 4 is not in 1-1"},
    {"CreateBondsUnknownGroup", PLAIN, "create_bonds/contact rock btype 1",
     "Create_bonds/contact: group rock does not exist"},
    {"CreateBondsIs2DOnly", THREE_D, "create_bonds/contact all btype 1",
     "Create_bonds/contact is 2D only"},
    {"PolygonUnknownKeyword", BONDED, "compute n all pipedomain/polygon voids 3",
     "Unknown compute pipedomain/polygon keyword: voids"},
    {"PolygonBadVoidVertices", BONDED, "compute n all pipedomain/polygon void/vertices 2",
     "void/vertices must be in 3-2147483647, not 2"},
    {"PolygonKeywordWithoutValue", BONDED, "compute n all pipedomain/polygon contacts",
     "keyword contacts needs 1 value\\(s\\), 0 given"},
    {"PolygonIs2DOnly", THREE_D, "compute n all pipedomain/polygon", "requires a 2d simulation"},
    {"PolygonNeedsRadius", NO_RADIUS, "compute n all pipedomain/polygon",
     "requires atom attribute radius"},
    {"PolygonGroupWithoutBonds", PLAIN,
     "compute n all pipedomain/polygon\nthermo_style custom step c_n[1]\nrun 0",
     "group all has no bonds"},
    {"PolygonGhostCutoffTooSmall", PERIODIC_BONDED,
     "compute n all pipedomain/polygon\nthermo_style custom step c_n[1]\nrun 0",
     "ghost cutoff .* is too small for pipes up to .* use comm_modify cutoff"},
    {"FlowUnknownKeyword", BONDED,
     "compute n all pipedomain/polygon\nfix f all pipedomain n viscosity 1",
     "Unknown fix pipedomain keyword: viscosity"},
    {"FlowZeroViscosity", BONDED, "compute n all pipedomain/polygon\nfix f all pipedomain n mu 0",
     "mu must be > 0"},
    {"FlowNegativeKs", BONDED,
     "compute n all pipedomain/polygon\nfix f all pipedomain n storage -6e9 0.18 2e9",
     "Ks must be > 0"},
    {"FlowZeroKf", BONDED,
     "compute n all pipedomain/polygon\nfix f all pipedomain n storage 6e9 0.18 0",
     "Kf must be > 0"},
    {"FlowPorosityOutOfRange", BONDED,
     "compute n all pipedomain/polygon\nfix f all pipedomain n storage 6e9 1.2 2e9",
     "porosity must be in \\(0, 1\\)"},
    {"FlowMissingCompute", BONDED, "fix f all pipedomain nope", "no compute with ID nope"},
    {"FlowWrongCompute", BONDED, "compute c all bond/parallel\nfix f all pipedomain c",
     "compute c is not a pipedomain/polygon compute"},
    {"FlowUnknownRegion", BONDED,
     "compute n all pipedomain/polygon\nfix f all pipedomain n pressure top 1e6",
     "region top does not exist"},
    {"FlowBadLaw", BONDED, "compute n all pipedomain/polygon\nfix f all pipedomain n law darcy",
     "law must be one of flow, incompressible, classic, not darcy"},
    {"FlowBadSolver", BONDED,
     "compute n all pipedomain/polygon\nfix f all pipedomain n solver newton",
     "solver must be one of explicit, implicit, steady, auto, not newton"},
    {"FlowUnknownLinearSolver", BONDED,
     "compute n all pipedomain/polygon\nfix f all pipedomain n linear petsc",
     "linear petsc is unknown; choose one of: auto, eigen, eigen/cg, hypre"},
    {"FlowBadTolerance", BONDED,
     "compute n all pipedomain/polygon\nfix f all pipedomain n tolerance 0",
     "tolerance must be in \\(0, 1\\)"},
    {"FlowBadMaxiter", BONDED, "compute n all pipedomain/polygon\nfix f all pipedomain n maxiter 0",
     "maxiter must be in 1-2147483647, not 0"},
    {"FlowBadNonconverged", BONDED,
     "compute n all pipedomain/polygon\nfix f all pipedomain n nonconverged stop",
     "nonconverged must be one of warn, error, not stop"},
    {"FlowBadOrder", BONDED, "compute n all pipedomain/polygon\nfix f all pipedomain n order 3",
     "order \\(1 backward Euler, 2 BDF2\\) must be in 1-2, not 3"},
    {"FlowErrorNeedsBdf2", BONDED,
     "compute n all pipedomain/polygon\nfix f all pipedomain n solver implicit error 1e-3",
     "error \\(adaptive BDF2 sub-steps\\) needs solver implicit or auto with order 2"},
    {"FlowErrorOutOfRange", BONDED,
     "compute n all pipedomain/polygon\nfix f all pipedomain n solver implicit order 2 error 0.5",
     "error \\(relative to the largest pressure\\) must be in"},
    {"FlowZeroFluidStep", BONDED,
     "compute n all pipedomain/polygon\nfix f all pipedomain n fluid/dt 0", "fluid/dt must be > 0"},
    {"FlowStageNotAVariable", BONDED,
     "compute n all pipedomain/polygon\nfix f all pipedomain n stage settled",
     "stage needs v_name of an equal-style variable"},
    {"FlowStageVariableMissing", BONDED,
     "compute n all pipedomain/polygon\nfix f all pipedomain n stage v_nope\nrun 0",
     "stage variable nope does not exist"},
    {"FlowBadStageMax", BONDED,
     "compute n all pipedomain/polygon\nfix f all pipedomain n stage/max 0",
     "stage/max must be in 1-2147483647, not 0"},
    {"FlowBadSubstepsMax", BONDED,
     "compute n all pipedomain/polygon\nfix f all pipedomain n substeps/max 0",
     "substeps/max must be in 1-2147483647, not 0"},
    {"WriteNeedsPolygonCompute", BONDED, "compute c all bond/parallel\nwrite_pipedomain c x.vtk",
     "compute c is not a pipedomain/polygon compute"},
    // numbers that overflow, values in the wrong place, things that do not exist
    {"FlowInfiniteViscosity", BONDED,
     "compute n all pipedomain/polygon\nfix f all pipedomain n mu 1e400",
     "mu must be a finite number, not 1e400"},
    {"FlowInfinitePressure", BONDED,
     "region r block INF INF INF INF INF INF\ncompute n all pipedomain/polygon\nfix f all "
     "pipedomain n pressure r 1e400",
     "pressure must be a finite number, not 1e400"},
    {"FlowInfiniteStorageModulus", BONDED,
     "compute n all pipedomain/polygon\nfix f all pipedomain n storage 1e400 0.18 2e9",
     "Ks must be a finite number, not 1e400"},
    {"FlowValueWhereKeywordExpected", BONDED,
     "compute n all pipedomain/polygon\nfix f all pipedomain n aperture 1e-5 1e6 0.1 1e-6",
     "'1e-6' stands where a keyword is expected; is it one value too many for keyword aperture\\?"},
    {"FlowBondTypeThatDoesNotExist", BONDED,
     "compute n all pipedomain/polygon\nfix f all pipedomain n aperture/type 3 1e-4",
     "aperture/type bond type 3 does not exist \\(bond types are 1-1\\)"},
    {"FlowStorageBondTypeThatDoesNotExist", BONDED,
     "compute n all pipedomain/polygon\nfix f all pipedomain n storage/type 2 6e9 0.18 2e9",
     "storage/type bond type 2 does not exist"},
    {"FlowMonitorOutsideBox", BONDED,
     "compute n all pipedomain/polygon\nfix f all pipedomain n monitor 5 0",
     "monitor point \\(5, 0\\) is outside the box"},
    {"FlowIntegerOverflow", BONDED,
     "compute n all pipedomain/polygon\nfix f all pipedomain n every 99999999999",
     "every must be in 1-2147483647, not 99999999999"},
    {"BondCoeffInfiniteModulus", BONDED, "bond_coeff 1 1e400 2.5 1 1 2e8 1e8 80",
     "bond modulus must be a finite number"},
    // atom 2 bonded to 1, 3, 4 and 5: three bonds stored on it (each on the smaller tag), the
    // fourth on atom 1; with maxpipes 3 its stored row fits and its partners do not
    {"PolygonMorePartnersThanMaxpipes", PLAIN,
     "create_atoms 1 single 0.04 0 0\ncreate_atoms 1 single 0.02 0.02 0\n"
     "create_atoms 1 single 0.02 -0.02 0\nset atom * diameter 0.02\n"
     "set atom * density/disc 2500\nbond_style parallel\n"
     "bond_coeff 1 20e9 2.5 1 1 2e8 1e8 80\ncreate_bonds/contact all btype 1\n"
     "compute n all pipedomain/polygon maxpipes 3\nthermo_style custom step c_n[1]\nrun 0",
     "atom 2 has more than 3 pipes; raise maxpipes"},
    {"PolygonMaxpipesTooLarge", BONDED, "compute n all pipedomain/polygon maxpipes 2000000000",
     "maxpipes must be in 3-64, not 2000000000"},
    {"CoincidentAtomsAreNotBonded", PLAIN,
     "create_atoms 1 single 0 0 0\nset atom 3 diameter 0.02\n"
     "create_bonds/contact all btype 1",
     "atoms 1 and 3 coincide"},
    {"ZeroLengthBondInARun", PLAIN,
     "bond_style parallel\nbond_coeff 1 20e9 2.5 1 1 2e8 1e8 80\ncreate_atoms 1 single 0 0 0\n"
     "set atom 3 diameter 0.02\ncreate_bonds single/bond 1 1 3\nrun 0",
     "bond 1-3 has zero length"},
    {"BondLongerThanTheGhostCutoff", PLAIN,
     "bond_style parallel\nbond_coeff 1 20e9 2.5 1 1 2e8 1e8 80\ncreate_atoms 1 single 0.9 0 0\n"
     "set atom 3 diameter 0.02\ncreate_bonds single/bond 1 1 3\nrun 0",
     "bond 1-3 is 0.9 long, more than the ghost cutoff .*Check the data file"},
    {"BondStyleParallelInHybrid", PLAIN,
     "bond_style hybrid parallel harmonic\nbond_coeff 1 parallel 20e9 2.5 1 1 2e8 1e8 80\n"
     "create_bonds single/bond 1 1 2\nrun 0",
     "cannot be a sub-style of bond_style hybrid"},
    {"BondStyleParallelWithBondBreak", BONDED, "fix bb all bond/break 1 1 0.05\nrun 0",
     "fix bb \\(bond/break\\) cannot be used with it"},
    {"PolygonInfiniteVoidArea", BONDED, "compute n all pipedomain/polygon void/area 1e400",
     "void/area must be a finite number, not 1e400"},
};

void run_until_error(const ErrorCase &c)
{
  LammpsSession s(MPI_COMM_WORLD, "/dev/stderr");
  s.cmds(scene(c.setup));
  // several commands, one per line
  std::size_t start = 0, end;
  while ((end = c.bad.find('\n', start)) != std::string::npos) {
    s.cmd(c.bad.substr(start, end - start));
    start = end + 1;
  }
  s.cmd(c.bad.substr(start));
}
} // namespace

class Errors : public ::testing::TestWithParam<ErrorCase> {};

// Where LAMMPS 2025 (the plugin build) refuses the same input itself, before the package's
// check, with a message of its own: bond_style hybrid checks its sub-styles first, and
// fix bond/break is in the MC package, not built there.
bool refused_first_by_lammps_2025(const std::string &name)
{
#ifdef PIPEDOMAIN_LAMMPS_2025
  return name == "BondStyleParallelInHybrid" || name == "BondStyleParallelWithBondBreak";
#else
  (void)name;
  return false;
#endif
}

TEST_P(Errors, EndInANamedLammpsError)
{
  if (parallel_run()) GTEST_SKIP() << "death tests run serially";
  const ErrorCase &c = GetParam();
  if (refused_first_by_lammps_2025(c.name))
    GTEST_SKIP() << "LAMMPS 2025 refuses this input itself, with its own message";
  EXPECT_DEATH(run_until_error(c), c.message);
}

INSTANTIATE_TEST_SUITE_P(BadInput, Errors, ::testing::ValuesIn(cases),
                         [](const ::testing::TestParamInfo<ErrorCase> &info) {
                           return info.param.name;
                         });
