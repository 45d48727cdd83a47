#include "fix_pipedomain.h"
#include "lammps_compat.h"
#include "pipedomain_citation.h"

#include "bond_load_source.h"
#include "compute_pipedomain_polygon.h"
#include "fix_pipedomain_network.h"
#include "fix_pipedomain_pressure.h"
#include "input_reader.h"

#include "fluid_force.h"
#include "pipe_aperture.h"
#include "pressure_update.h"

#include "atom.h"
#include "bond.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "input.h"
#include "memory.h"
#include "modify.h"
#include "neighbor.h"
#include "output.h"
#include "region.h"
#include "update.h"
#include "utils.h"
#include "variable.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <unordered_map>

using namespace LAMMPS_NS;
using namespace FixConst;
using namespace pipedomain;

namespace {
constexpr int NOUT = 4; // per-atom scratch: pressure sum, domain count, fx, fy
}

FixPipedomain::FixPipedomain(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), compute_id(nullptr), net(nullptr), table(nullptr), mu(1e-3),
    law(UpdateLaw::FLOW), contact_kn(0.0), forces_on(1), every(1), safety(0.9), p_initial(0.0),
    local_pipes(0), tables_fresh(false), fluid_time(0.0), inflow_total(0.0), stored_added(0.0),
    dvolume_total(0.0), dt_bound(0.0), substeps(0), comm_mode(COMM_TABLE), nslot(0), nmax_loads(0),
    loads(nullptr), nmax_out(0), out(nullptr), out_atom(nullptr), nrows(0), rows(nullptr)
{
  cite_pipedomain_paper(lmp);
  if (narg < 4)
    error->all(FLERR, "Illegal fix pipedomain command: fix ID group pipedomain compute-ID ...");
  if (domain->dimension != 2) error->all(FLERR, "Fix pipedomain requires a 2d simulation");
  compute_id = utils::strdup(arg[3]);
  int local_every = 0;

  parse_keywords(narg, arg, local_every);
  if (step_error > 0.0 && (order != 2 || solver == EXPLICIT || solver == STEADY))
    error->all(FLERR, "Fix pipedomain: error (adaptive BDF2 sub-steps) needs solver implicit or "
                      "auto with order 2");

  tables_complete = false;
  load_width = 1;
  vector_flag = 1;
  // the last value: pipes whose aperture is at amax
  size_vector = NBASE + static_cast<int>(conditions.size() + monitors.size()) + 1;
  global_freq = 1;
  extvector = 0;
  peratom_flag = 1;
  size_peratom_cols = 3;
  peratom_freq = 1;
  if (local_every > 0) {
    local_flag = 1;
    size_local_cols = 6;
    local_freq = local_every;
  }
  restart_global = 1;
  // the halo's own communicator: its messages never meet LAMMPS's on world
  MPI_Comm_dup(world, &halo_comm);
}

// The keywords, one handler each; every value is checked as it is read (input_reader.h).
void FixPipedomain::parse_keywords(int narg, char **arg, int &local_every)
{
  InputReader in(lmp, "Fix pipedomain", narg, arg, 4);
  auto storage_of = [&](InputReader &r) {
    const double ks = r.positive("Ks"), n = r.fraction("porosity"), kf = r.positive("Kf");
    return Storage{ks, n, kf};
  };
  auto condition = [&](InputReader &r, BcKind kind) {
    Condition c;
    c.kind = kind;
    c.region = r.word();
    if (!compat::find_region(domain, c.region))
      error->all(FLERR, "Fix pipedomain: region {} does not exist", c.region);
    c.value = r.word();
    if (c.value.rfind("v_", 0) != 0)
      c.current =
          InputReader::finite(lmp, "Fix pipedomain", r.keyword_name().c_str(), c.value.c_str());
    conditions.push_back(c);
  };
  auto yes_no = [&](InputReader &r, const char *what) {
    return r.choice(what, {"yes", "no"}) == "yes";
  };
  const std::unordered_map<std::string, std::pair<int, std::function<void(InputReader &)>>>
      handlers = {
          {"mu",
           {1,
            [&](InputReader &r) {
              mu = r.positive("mu");
            }}},
          {"law",
           {1,
            [&](InputReader &r) {
              const std::string v = r.choice("law", {"flow", "incompressible", "classic"});
              law = v == "flow"      ? UpdateLaw::FLOW
                    : v == "classic" ? UpdateLaw::CLASSIC
                                     : UpdateLaw::INCOMPRESSIBLE;
            }}},
          {"aperture",
           {3,
            [&](InputReader &r) {
              aperture_law.a0 = r.positive("a0");
              aperture_law.f0 = r.positive("F0");
              aperture_law.lambda = r.nonnegative("lambda");
            }}},
          {"aperture/type",
           {2,
            [&](InputReader &r) {
              const int t = r.bond_type("aperture/type bond type");
              if (static_cast<int>(a0_type.size()) <= t) a0_type.resize(t + 1, -1.0);
              a0_type[t] = r.positive("a0");
            }}},
          {"amax",
           {1,
            [&](InputReader &r) {
              aperture_law.amax = r.positive("amax");
            }}},
          {"storage",
           {3,
            [&](InputReader &r) {
              storage_all = storage_of(r);
            }}},
          {"storage/type",
           {4,
            [&](InputReader &r) {
              const int t = r.bond_type("storage/type bond type");
              if (static_cast<int>(storage_type.size()) <= t)
                storage_type.resize(t + 1, Storage{-1, 0, 0});
              storage_type[t] = storage_of(r);
            }}},
          {"contact/kn",
           {1,
            [&](InputReader &r) {
              contact_kn = r.nonnegative("contact/kn");
            }}},
          {"pressure",
           {2,
            [&](InputReader &r) {
              condition(r, BC_DOMAIN);
            }}},
          {"boundary",
           {2,
            [&](InputReader &r) {
              condition(r, BC_VOID);
            }}},
          {"inject",
           {2,
            [&](InputReader &r) {
              condition(r, BC_INJECT);
            }}},
          {"forces",
           {1,
            [&](InputReader &r) {
              forces_on = yes_no(r, "forces");
            }}},
          {"every",
           {1,
            [&](InputReader &r) {
              every = r.integer("every", 1, INT_MAX);
            }}},
          {"safety",
           {1,
            [&](InputReader &r) {
              safety = r.real("safety", 0.0, 1.0);
              if (safety == 0.0) error->all(FLERR, "Fix pipedomain: safety must be > 0");
            }}},
          {"initial",
           {1,
            [&](InputReader &r) {
              p_initial = r.real("initial pressure");
            }}},
          {"monitor",
           {2,
            [&](InputReader &r) {
              const double mx = r.real("monitor x"), my = r.real("monitor y");
              if (mx < domain->boxlo[0] || mx > domain->boxhi[0] || my < domain->boxlo[1] ||
                  my > domain->boxhi[1])
                error->all(FLERR, "Fix pipedomain: monitor point ({}, {}) is outside the box", mx,
                           my);
              monitors.push_back({mx, my});
            }}},
          {"local",
           {2,
            [&](InputReader &r) {
              local_pipes = r.choice("local", {"domains", "pipes"}) == "pipes";
              local_every = r.integer("local output interval", 1, INT_MAX);
            }}},
          {"solver",
           {1,
            [&](InputReader &r) {
              const std::string v = r.choice("solver", {"explicit", "implicit", "steady", "auto"});
              solver = v == "explicit"   ? EXPLICIT
                       : v == "implicit" ? IMPLICIT
                       : v == "steady"   ? STEADY
                                         : AUTO;
            }}},
          {"substeps/max",
           {1,
            [&](InputReader &r) {
              substeps_max = r.integer("substeps/max", 1, INT_MAX);
            }}},
          {"fluid/dt",
           {1,
            [&](InputReader &r) {
              const std::string v = r.word();
              if (v.rfind("v_", 0) == 0)
                fluid_dt_var = v.substr(2); // evaluated at each update
              else
                fluid_dt = InputReader::finite(lmp, "Fix pipedomain", "fluid/dt", v.c_str());
              if (fluid_dt_var.empty() && !(fluid_dt > 0.0))
                error->all(FLERR, "Fix pipedomain: fluid/dt must be > 0, not {}", v);
            }}},
          {"stage",
           {1,
            [&](InputReader &r) {
              stage_var = r.word();
              if (stage_var.rfind("v_", 0) != 0)
                error->all(FLERR, "Fix pipedomain stage needs v_name of an equal-style variable");
              stage_var = stage_var.substr(2);
            }}},
          {"stage/max",
           {1,
            [&](InputReader &r) {
              stage_max = r.integer("stage/max", 1, INT_MAX);
            }}},
          {"order",
           {1,
            [&](InputReader &r) {
              order = r.integer("order (1 backward Euler, 2 BDF2)", 1, 2);
            }}},
          {"error",
           {1,
            [&](InputReader &r) {
              step_error = r.real("error (relative to the largest pressure)", 1e-12, 0.1);
            }}},
          {"linear",
           {1,
            [&](InputReader &r) {
              linear_name = r.word();
              if (linear_name != "auto" && !find_linear_solver(linear_name)) {
                std::string names = "auto";
                for (const auto &e : linear_solvers()) names += std::string(", ") + e.name;
                error->all(FLERR, "Fix pipedomain linear {} is unknown; choose one of: {}",
                           linear_name, names);
              }
            }}},
          {"tolerance",
           {1,
            [&](InputReader &r) {
              solve_settings.tolerance = r.fraction("tolerance");
            }}},
          {"maxiter",
           {1,
            [&](InputReader &r) {
              solve_settings.max_iterations = r.integer("maxiter", 1, INT_MAX);
            }}},
          {"nonconverged",
           {1,
            [&](InputReader &r) {
              nonconverged_error = r.choice("nonconverged", {"warn", "error"}) == "error";
            }}},
      };
  while (!in.done()) {
    const std::string kw = in.keyword();
    const auto it = handlers.find(kw);
    if (it == handlers.end()) {
      in.unknown_keyword();
      continue;
    }
    in.need(it->second.first);
    it->second.second(in);
  }
}

FixPipedomain::~FixPipedomain()
{
  if (modify && !table_id.empty() && modify->find_fix(table_id) >= 0) modify->delete_fix(table_id);
  if (modify && !history_table_id.empty() && modify->find_fix(history_table_id) >= 0)
    modify->delete_fix(history_table_id);
  delete[] compute_id;
  memory->destroy(loads);
  memory->destroy(out);
  memory->destroy(out_atom);
  memory->destroy(rows);
  halo = DomainHalo(); // before its communicator goes
  MPI_Comm_free(&halo_comm);
}

int FixPipedomain::setmask()
{
  return PRE_REVERSE | PRE_NEIGHBOR | (stage_var.empty() ? 0 : END_OF_STEP);
}

// Staging: the criterion is read at the end of a step, when the forces are complete, and the
// fluid advances at the next step. Energies or pressures the variable uses are tallied on
// the check steps (addstep_compute), as fix halt does.
void FixPipedomain::end_of_step()
{
  if (update->ntimestep % every != 0) return;
  modify->clearstep_compute();
  const int ivar = input->variable->find(stage_var.c_str());
  stage_ready = input->variable->compute_equal(ivar) != 0.0;
  modify->addstep_compute(update->ntimestep + every);
}

// Is this step a fluid update: every N steps, or with staging once the mechanics settled
bool FixPipedomain::fluid_update_due()
{
  if (stage_var.empty()) return update->ntimestep % every == 0;
  if (last_fluid_step < 0) last_fluid_step = update->ntimestep - 1;
  const bool forced = stage_max > 0 && update->ntimestep - last_fluid_step >= stage_max;
  if (!stage_ready && !forced) return false;
  if (!stage_ready) stages_forced += 1.0;
  stage_ready = false;
  return true;
}

// Explicit cost runs away when apertures grow (cracks) or the step is far above the bound:
// warn once above 1000 sub-steps per update with the numbers and the remedies, and end the
// run above substeps/max
void FixPipedomain::check_substeps(int n, double dtf, double bound)
{
  if (n <= 1000 && (substeps_max == 0 || n <= substeps_max)) return;
  const std::string msg = fmt::format(
      "Fix pipedomain: {} explicit sub-steps in the fluid update of step {} (fluid step {:.6g} s, "
      "stable "
      "step {:.6g} s); use solver implicit or auto, a smaller every or timestep, or amax",
      n, update->ntimestep, dtf, bound);
  if (substeps_max > 0 && n > substeps_max)
    error->all(FLERR, msg + fmt::format(" (substeps/max {})", substeps_max));
  if (!substeps_warned && comm->me == 0) error->warning(FLERR, msg);
  substeps_warned = true;
}

// the fluid time one update advances
double FixPipedomain::fluid_step_length() const
{
  if (!fluid_dt_var.empty()) {
    const double v = input->variable->compute_equal(input->variable->find(fluid_dt_var.c_str()));
    if (!(v > 0.0) || !std::isfinite(v))
      error->all(
          FLERR,
          "Fix pipedomain: fluid/dt variable {} is {} at step {}; it must be a finite number > 0",
          fluid_dt_var, v, update->ntimestep);
    return v;
  }
  if (fluid_dt > 0.0) return fluid_dt;
  if (!stage_var.empty()) return (update->ntimestep - last_fluid_step) * update->dt;
  return every * update->dt;
}

void FixPipedomain::attach()
{
  const int icompute = modify->find_compute(compute_id);
  if (icompute < 0) error->all(FLERR, "Fix pipedomain: no compute with ID {}", compute_id);
  auto *view = dynamic_cast<ComputePipedomainPolygon *>(modify->compute[icompute]);
  if (!view)
    error->all(FLERR, "Fix pipedomain: compute {} is not a pipedomain/polygon compute", compute_id);
  net = view->network();
  net->watch_rebuilds(id);
  // a compute defined anew has a network of its own, whose versions count from the start
  if (net != built_for_net) built_for = BuiltFor();
  built_for_net = net;
}

// The pressure tables live in an internal fix so that read_restart hands them back.
void FixPipedomain::post_constructor()
{
  attach();
  nslot = net->max_pipes();
  table_id = std::string(id) + "_PRESSURE";
  if (modify->find_fix(table_id) < 0)
    modify->add_fix(fmt::format("{} all PIPEDOMAIN/PRESSURE {}", table_id, nslot));
  table = dynamic_cast<FixPipedomainPressure *>(modify->fix[modify->find_fix(table_id)]);
  if (order == 2) {
    history_table_id = std::string(id) + "_PRESSURE_PREV";
    if (modify->find_fix(history_table_id) < 0)
      modify->add_fix(fmt::format("{} all PIPEDOMAIN/PRESSURE {}", history_table_id, nslot));
    history_table =
        dynamic_cast<FixPipedomainPressure *>(modify->fix[modify->find_fix(history_table_id)]);
  }
  comm_forward = std::max(1 + 2 * std::max(atom->bond_per_atom, 1), table->width());
  comm_reverse = std::max(NOUT, table->width());
}

void FixPipedomain::init()
{
  attach();
  report_due = true;
  table = dynamic_cast<FixPipedomainPressure *>(modify->fix[modify->find_fix(table_id)]);
  if (!history_table_id.empty())
    history_table =
        dynamic_cast<FixPipedomainPressure *>(modify->fix[modify->find_fix(history_table_id)]);
  if (!force->newton_pair) error->all(FLERR, "Fix pipedomain requires newton on");
  for (auto &c : conditions) {
    if (!compat::find_region(domain, c.region))
      error->all(FLERR, "Fix pipedomain: region {} does not exist", c.region);
    if (c.value.rfind("v_", 0) == 0) {
      const int ivar = input->variable->find(c.value.c_str() + 2);
      if (ivar < 0)
        error->all(FLERR, "Fix pipedomain: variable {} does not exist", c.value.substr(2));
      if (!input->variable->equalstyle(ivar))
        error->all(FLERR, "Fix pipedomain: variable {} is not equal-style", c.value.substr(2));
    }
  }
  if (!fluid_dt_var.empty()) {
    const int ivar = input->variable->find(fluid_dt_var.c_str());
    if (ivar < 0)
      error->all(FLERR, "Fix pipedomain: fluid/dt variable {} does not exist", fluid_dt_var);
    if (!input->variable->equalstyle(ivar))
      error->all(FLERR, "Fix pipedomain: fluid/dt variable {} is not equal-style", fluid_dt_var);
  }
  if (!stage_var.empty()) {
    const int ivar = input->variable->find(stage_var.c_str());
    if (ivar < 0) error->all(FLERR, "Fix pipedomain: stage variable {} does not exist", stage_var);
    if (!input->variable->equalstyle(ivar))
      error->all(FLERR, "Fix pipedomain: stage variable {} is not equal-style", stage_var);
    modify->addstep_compute(update->ntimestep + every - update->ntimestep % every);
  }
  if (solver != EXPLICIT && !linear) {
    std::string name = linear_name;
    if (name == "auto") name = comm->nprocs == 1 ? "eigen" : "hypre";
    const SolverEntry *e = find_linear_solver(name);
    if (!e->distributed && comm->nprocs > 1)
      error->all(
          FLERR,
          "Fix pipedomain linear {} runs on one rank; use linear hypre (or auto) on {} ranks", name,
          comm->nprocs);
    linear = e->create(world, solve_settings);
  }
  // per bond type, the default law where none is given and at 0 (a pipe without a bond type)
  law_type.assign(std::max<std::size_t>(1, a0_type.size()), aperture_law);
  for (std::size_t t = 0; t < a0_type.size(); ++t)
    if (a0_type[t] > 0.0) law_type[t].a0 = a0_type[t];
  load_source = dynamic_cast<const BondLoadSource *>(force->bond);
  if (force->bond && !load_source && comm->me == 0)
    error->warning(FLERR,
                   "Fix pipedomain: bond style gives no bond forces (bond_style parallel does); "
                   "apertures see contact forces only");
}

// boundary values at this step (variables may ramp); fixed domains take theirs
void FixPipedomain::apply_conditions()
{
  for (auto &c : conditions) c.current = value_of(c);
  for (std::size_t d = 0; d < fixed.size(); ++d)
    if (fixed[d]) pressure[d] = conditions[fixed_by[d]].current;
}

double FixPipedomain::value_of(const Condition &c)
{
  if (c.value.rfind("v_", 0) != 0) return c.current;
  return input->variable->compute_equal(input->variable->find(c.value.c_str() + 2));
}

/* ---------------------------------------------------------------------- */

// The network is about to be rebuilt (at a re-neighbouring, after atoms were exchanged and
// ghosts made anew) and will read every pressure back by domain id from the tables: they get
// every pressure now, while the old network still says where its domains' vertices are. A
// re-map keeps the domains and their pressures, and needs no tables: most re-neighbourings
// pass without this (each costs one pass over the sides, an atom lookup per side, and two
// communications of the tables).
void FixPipedomain::before_rebuild()
{
  if (built_for.state < 0) return; // the first network: setup_pre_neighbor sent the tables
  // owners' tables are current, ghosts' are not; or our rows are not this network's (it was
  // rebuilt where the fix does not run, in a minimization), and the tables keep what they hold
  if (tables_complete || built_for.state != net->topology_version()) {
    comm_mode = COMM_TABLE;
    compat::forward_comm(comm, this);
  } else {
    publish_by_tag();
  }
}

// Before a run, after the ghosts are made. The first (for this network): the tables hold what
// a restart file gave (or nothing), owners' rows only, and the ghosts get theirs. Later runs:
// the tables are filled where the network is rebuilt (before_rebuild); PRE_NEIGHBOR is set
// for this call alone (the per-step pre_neighbor is Fix's, which does nothing).
void FixPipedomain::setup_pre_neighbor()
{
  if (built_for.state >= 0) return;
  comm_mode = COMM_TABLE;
  compat::forward_comm(comm, this);
  if (history_from_restart && history_table) {
    comm_mode = COMM_HISTORY;
    compat::forward_comm(comm, this);
  }
}

void FixPipedomain::setup_pre_reverse(int eflag, int vflag)
{
  if (!net->built()) error->all(FLERR, "Fix pipedomain: compute {} built no network", compute_id);
  net->geometry(false);
  sync_state();
  prepare_update();
  // for output before the first update
  update_bound(std::min(pipedomain::stable_dt(domain_set()), split_setup_bound()));
  publish();
  pre_reverse_forces();
  (void)eflag;
  (void)vflag;
}

// what every fluid update starts from: boundary values, bond loads, conductances
void FixPipedomain::prepare_update()
{
  apply_conditions();
  fill_loads();
  update_conductances();
}

void FixPipedomain::pre_reverse(int /*eflag*/, int /*vflag*/)
{
  const bool fluid = fluid_update_due();
  // between fluid updates nothing moves the pressures: the state follows the network only
  // where it changed (re-map, rebuild), and the fluid forces of the last update are applied
  // again (local indices hold until re-neighbouring)
  const bool remapped = built_for.forces != net->mapping_version();
  if (fluid || remapped) {
    net->geometry(false);
    sync_state();
  }
  if (fluid) fluid_update();
  // every pressure in the tables before a restart file or the end of a run (a later run or
  // rebuild reads them); during a run the solvers read other ranks through the halo
  const bool restart_due = update->ntimestep == update->laststep ||
                           output->next_restart == update->ntimestep;
  if (!tables_complete && restart_due) publish();
  if (history_table && restart_due) publish_history();
  if (fluid || remapped)
    pre_reverse_forces();
  else if (forces_on)
    add_fluid_forces();
}

// One fluid update over the fluid step: explicit sub-steps or implicit solves, then one global
// sum of the volumes that crossed and were stored.
void FixPipedomain::fluid_update()
{
  if (built_for.halo != net->topology_version()) build_halo();
  prepare_update();
  // the flows at the pressures the update starts from give the stable step too: the first
  // explicit sub-step uses them (they do not depend on its length)
  const double bound = update_bound(measure_substep(true));
  const double dtf = fluid_step_length();
  const int nexp =
      std::isfinite(bound) ? std::max(1, static_cast<int>(std::ceil(dtf / (safety * bound)))) : 1;
  used = choose_solver(nexp);
  substeps = used == EXPLICIT ? nexp : 1;
  const int nr = num_rows();
  // the classic law's dV per sub-step: the change of the area since the last update
  if (law == UpdateLaw::CLASSIC)
    for (int d = 0; d < nr; ++d) {
      dvolume[d] = (area_of(d) - volume_prev[d]) / substeps;
      volume_prev[d] = area_of(d);
    }
  // per condition its volume in; then the volume stored, the classic law's dV, the storage
  // set by steady solves, the count of values that are not finite and of capped pipes
  const int nb = static_cast<int>(conditions.size());
  update_sums.assign(nb + 5, 0.0);
  if (used == EXPLICIT) {
    check_substeps(substeps, dtf, bound);
    for (int n = 0; n < substeps; ++n) {
      if (n > 0) measure_substep(false);
      advance_substep(dtf / substeps);
    }
    history_valid = false; // a BDF2 step needs an implicit step before it
  } else {
    implicit_update(dtf, used == STEADY);
  }
  // one global sum per update; the explicit update counted what is not finite as it went
  update_sums[nb + 3] = used == EXPLICIT ? substep_not_finite : count_not_finite();
  update_sums[nb + 4] = capped_here;
  std::vector<double> all(nb + 5);
  MPI_Allreduce(update_sums.data(), all.data(), nb + 5, MPI_DOUBLE, MPI_SUM, world);
  if (all[nb + 3] > 0.0) not_finite(all[nb + 3], dtf);
  capped_pipes = all[nb + 4];
  for (int b = 0; b < nb; ++b) {
    conditions[b].rate = all[b] / dtf; // mean rate over the update
    inflow_total += all[b];
  }
  stored_added += all[nb];
  dvolume_total += all[nb + 1];
  steady_jumps += all[nb + 2];
  fluid_time += dtf;
  stage_steps = static_cast<double>(update->ntimestep - last_fluid_step);
  last_fluid_step = update->ntimestep;
  tables_complete = false; // the tables hold the pressures before this update
}

// the rows counted here whose pressure or area is not finite
int FixPipedomain::count_not_finite() const
{
  int n = 0;
  for (int d = 0; d < counted_rows(); ++d)
    n += !std::isfinite(pressure[d]) || !std::isfinite(area_of(d));
  return n;
}

// A pressure or an area that is not finite ends the run with what can cause it, instead of
// running on with NaN energies.
void FixPipedomain::not_finite(double count, double dtf)
{
  double pmax = 0.0;
  for (const auto &c : conditions) pmax = std::max(pmax, std::fabs(c.current));
  error->all(
      FLERR,
      "Fix pipedomain: {} domain pressures or areas are not finite after the fluid update of "
      "step {} (fluid step {:.6g} s, boundary values up to {:.6g} Pa). Particles that fly apart "
      "(NaN positions) make NaN areas: check the boundary pressures against the bond strengths "
      "and the timestep; an explicit update beyond its bound makes NaN pressures: use solver "
      "implicit or auto",
      static_cast<bigint>(count), update->ntimestep, dtf, pmax);
}

// the forces of the last update again, on every step between updates: one pass over two
// blocks (LAMMPS's per-atom arrays are one block each), no row pointer loaded per atom
void FixPipedomain::add_fluid_forces()
{
  const int nlocal = atom->nlocal;
  if (nlocal == 0) return;
  double *f = atom->f[0];
  const double *o = out_atom[0];
  for (int i = 0; i < nlocal; ++i) {
    f[3 * i] += o[3 * i + 1];
    f[3 * i + 1] += o[3 * i + 2];
  }
}

// the stable explicit step over all ranks (doc/theory.md section 2), from each rank's
double FixPipedomain::update_bound(double here)
{
  double all = 0.0;
  MPI_Allreduce(&here, &all, 1, MPI_DOUBLE, MPI_MIN, world);
  dt_bound = all;
  return all;
}

/* ---------------------------------------------------------------------- */

DomainSet FixPipedomain::domain_set() const
{
  DomainSet s;
  s.n = net->num_domains();
  s.first = net->dom_first.data();
  s.cond = cond.data();
  s.volume = net->dom_area.data();
  s.storage = storage.data();
  s.fixed = fixed.data();
  return s;
}

// After a rebuild of the network the domains are new arrays: pressures come back by id from
// the tables. A domain that did not exist before (faces merged or split) starts at the mean
// of the pressures found on its vertices.
void FixPipedomain::sync_state()
{
  if (built_for.state == net->topology_version()) return;
  built_for.state = net->topology_version();
  const int nd = net->num_domains(), nr = num_rows();
  const int nside = net->num_sides();
  row_first.assign(net->dom_first.begin(), net->dom_first.end());
  row_first.insert(row_first.end(), net->split_first.begin() + 1, net->split_first.end());
  pressure.assign(nr, p_initial);
  volume_prev.resize(nr);
  for (int d = 0; d < nr; ++d) volume_prev[d] = area_of(d);
  storage.assign(nr, 0.0);
  inflow.assign(nr, 0.0);
  dvolume.assign(nr, 0.0);
  fixed.assign(nr, 0);
  fixed_by.assign(nr, -1);
  inject_by.assign(nr, -1);
  inject_share.assign(nr, 0.0);
  cond.assign(nside, 0.0);
  aperture.assign(keeps_pipe_rows() ? nside : 0, 0.0);
  side_flow.assign(keeps_pipe_rows() ? nside : 0, 0.0);
  void_bc.assign(nside, -1);
  own_slot.assign(nside, 0);
  tables_fresh = false;
  // neighbours on this rank are read directly (a split domain is on every rank); only
  // domains next to another rank's need their pressure sent on every sub-step
  {
    std::unordered_map<std::int64_t, int> local_of;
    for (int d = 0; d < nd; ++d) local_of[net->dom_id[d]] = d;
    other_local.assign(nside, -1);
    twin_side.assign(nside, -1);
    built_for.loads = -1;
    for (int k = 0; k < nside; ++k) {
      if (net->side_void[k]) continue;
      if (net->side_split[k] >= 0) {
        other_local[k] = nd + net->side_split[k];
        continue;
      }
      auto it = local_of.find(net->side_other[k]);
      if (it != local_of.end()) other_local[k] = it->second;
    }
    // the side of the same pipe in the other domain: u -> v here is v -> u there (split
    // domains' sides are evaluated on their own: no twins)
    for (int d = 0; d < nd; ++d)
      for (int k = net->dom_first[d]; k < net->dom_first[d + 1]; ++k) {
        const int o = other_local[k];
        if (o < 0 || o >= nd) continue;
        const int kn = k + 1 < net->dom_first[d + 1] ? k + 1 : net->dom_first[d];
        for (int q = net->dom_first[o]; q < net->dom_first[o + 1]; ++q) {
          const int qn = q + 1 < net->dom_first[o + 1] ? q + 1 : net->dom_first[o];
          if (net->side_tag[q] == net->side_tag[kn] && net->side_tag[qn] == net->side_tag[k])
            twin_side[k] = q;
        }
      }
  }
  for (int d = 0; d < nd; ++d) {
    bool found = false;
    double sum = 0.0, p;
    int nfound = 0;
    for (int k = net->dom_first[d]; k < net->dom_first[d + 1] && !found; ++k) {
      if (table->get(net->side_atom[k], net->dom_id[d], p)) {
        pressure[d] = p;
        found = true;
      }
    }
    if (found) continue;
    // a new domain: the mean of what its vertices knew (nothing on a first run)
    for (int k = net->dom_first[d]; k < net->dom_first[d + 1]; ++k) {
      const double *row = table->row(net->side_atom[k]);
      for (int q = 0; q < table->slots() && row[2 * q] != 0.0; ++q) {
        sum += row[2 * q + 1];
        ++nfound;
      }
    }
    if (nfound) pressure[d] = sum / nfound;
  }
  if (nr > nd) split_pressures_from_tables();
  if (history_from_restart && history_table) restore_history();
  classify_sides();
  double *radius = atom->radius;
  side_length.assign(nside, 0.0);
  cond_factor.assign(nside, 0.0);
  frac_prev.assign(nside, 0.0);
  frac_next.assign(nside, 0.0);
  for (int d = 0; d < nd; ++d) {
    const int k0 = net->dom_first[d], k1 = net->dom_first[d + 1];
    for (int k = k0; k < k1; ++k) {
      const int prev = k == k0 ? k1 - 1 : k - 1, next = k + 1 == k1 ? k0 : k + 1;
      const double ru = radius[net->side_atom[k]], rp = radius[net->side_atom[prev]],
                   rn = radius[net->side_atom[next]];
      side_length[k] = ru + rn;
      cond_factor[k] = 1.0 / (12.0 * mu * side_length[k]);
      frac_prev[k] = ru / (ru + rp);
      frac_next[k] = ru / (ru + rn);
    }
  }
  // a split side's pipe ends at the atom the network names (the corners are its own)
  for (int k = row_first[nd]; k < nside; ++k) {
    side_length[k] = radius[net->side_atom[k]] + radius[net->side_atom[net->split_end(k)]];
    cond_factor[k] = 1.0 / (12.0 * mu * side_length[k]);
  }
  list_pipes();
}

// Storage per domain (mean over its pipes' bond types), fixed-pressure and injection
// domains by centroid, boundary conditions of void sides by pipe midpoint.
void FixPipedomain::classify_sides()
{
  net->geometry(true); // centroids
  double **x = atom->x;
  const int nd = net->num_domains(), nr = num_rows();
  std::vector<double> region_area(conditions.size(), 0.0);
  for (auto &c : conditions) compat::find_region(domain, c.region)->prematch();
  for (int d = 0; d < nd; ++d) {
    double s = 0.0;
    int n = 0;
    for (int k = net->dom_first[d]; k < net->dom_first[d + 1]; ++k, ++n) s += side_storage(k);
    storage[d] = s / std::max(n, 1);
  }
  if (nr > nd) split_storage();
  for (int d = 0; d < nr; ++d) {
    for (std::size_t b = 0; b < conditions.size(); ++b) {
      const auto &c = conditions[b];
      Region *r = compat::find_region(domain, c.region);
      if (c.kind == BC_VOID || !r->match(cx_of(d), cy_of(d), 0.0)) continue;
      if (c.kind == BC_DOMAIN && !fixed[d]) {
        fixed[d] = 1;
        fixed_by[d] = static_cast<int>(b);
      } else if (c.kind == BC_INJECT && inject_by[d] < 0) {
        inject_by[d] = static_cast<int>(b);
        if (d < counted_rows()) region_area[b] += area_of(d);
      }
    }
  }
  std::vector<double> all_area(conditions.size(), 0.0);
  MPI_Allreduce(region_area.data(), all_area.data(), static_cast<int>(conditions.size()),
                MPI_DOUBLE, MPI_SUM, world);
  for (int d = 0; d < nr; ++d)
    if (inject_by[d] >= 0) inject_share[d] = area_of(d) / all_area[inject_by[d]];
  // the boundary condition of a void pipe between atoms i and j: the first region holding
  // its midpoint, -1 (impermeable) if none
  auto void_condition = [&](int i, int j) {
    const double mx = 0.5 * (x[i][0] + x[j][0]), my = 0.5 * (x[i][1] + x[j][1]);
    for (std::size_t b = 0; b < conditions.size(); ++b)
      if (conditions[b].kind == BC_VOID &&
          compat::find_region(domain, conditions[b].region)->match(mx, my, 0.0))
        return static_cast<int>(b);
    return -1;
  };
  for (int d = 0; d < nr; ++d)
    for (int k = row_first[d]; k < row_first[d + 1]; ++k)
      if (net->side_void[k]) void_bc[k] = void_condition(net->side_atom[k], end_of_side(d, k));
  // void corners: the conditions of their two void pipes
  const int nc = net->num_corners();
  corner_bc.assign(2 * nc, -1);
  for (int cn = 0; cn < nc; ++cn) {
    const int a = net->corner_atom[3 * cn], m = net->corner_atom[3 * cn + 1],
              b = net->corner_atom[3 * cn + 2];
    corner_bc[2 * cn] = void_condition(a, m);
    corner_bc[2 * cn + 1] = void_condition(m, b);
  }
  report_conditions();
}

// What each condition holds, once per run (at its first network) and as a warning whenever
// one holds nothing: a region that catches 2 of 257 boundary domains is then seen at once.
void FixPipedomain::report_conditions()
{
  const int nr = num_rows(), nb = static_cast<int>(conditions.size());
  // per condition its domains or void sides; then all void sides and the impermeable ones
  std::vector<double> hits(nb + 2, 0.0), all_hits(nb + 2, 0.0);
  for (int d = 0; d < nr; ++d) {
    const bool counted = d < counted_rows();
    if (fixed_by[d] >= 0 && counted) hits[fixed_by[d]] += 1.0;
    if (inject_by[d] >= 0 && counted) hits[inject_by[d]] += 1.0;
    for (int k = row_first[d]; k < row_first[d + 1]; ++k) {
      if (!net->side_void[k]) continue;
      hits[nb] += 1.0;
      if (void_bc[k] >= 0)
        hits[void_bc[k]] += 1.0;
      else
        hits[nb + 1] += 1.0;
    }
  }
  MPI_Allreduce(hits.data(), all_hits.data(), nb + 2, MPI_DOUBLE, MPI_SUM, world);
  if (comm->me != 0) return;
  static const char *kinds[] = {"pressure", "boundary", "inject"};
  if (report_due) {
    std::string msg = fmt::format(
        "Fix pipedomain {}: {} domains, {} void sides; conditions (where regions overlap "
        "the first listed wins):\n",
        id, static_cast<bigint>(net->global[FixPipedomainNetwork::DOMAINS]),
        static_cast<bigint>(all_hits[nb]));
    for (int b = 0; b < nb; ++b)
      msg += fmt::format("  {} {} {}: {} {}\n", kinds[conditions[b].kind], conditions[b].region,
                         conditions[b].value, static_cast<bigint>(all_hits[b]),
                         conditions[b].kind == BC_VOID ? "void sides" : "domains");
    msg += fmt::format("  impermeable (no boundary condition): {} void sides\n",
                       static_cast<bigint>(all_hits[nb + 1]));
    utils::logmesg(lmp, msg);
    report_due = false;
  }
  for (int b = 0; b < nb; ++b)
    if (all_hits[b] == 0.0)
      error->warning(FLERR, "Fix pipedomain: {} region {} matches no {}", kinds[conditions[b].kind],
                     conditions[b].region, conditions[b].kind == BC_VOID ? "void pipe" : "domain");
}

/* ---------------------------------------------------------------------- */

// The bonds' normal forces where the fluid reads them. A pipe's bond stored on an owned atom
// is read where the bond style keeps it (BondLoadSource::normal_force); one stored on a
// ghost in the loads table, whose rows (partner tag, force) per bond the owners send: the
// whole rows when the atoms were re-mapped, the forces alone otherwise, read straight from
// the bond style as they are packed.
void FixPipedomain::fill_loads()
{
  const int nlocal = atom->nlocal;
  if (built_for.loads == net->mapping_version()) {
    comm_mode = COMM_LOAD_FORCES;
    compat::forward_comm(comm, this);
    return;
  }
  // every rank must pack the same width; the most bonds on one atom changes only with the
  // bonds themselves (re-neighbouring steps, runs)
  int most = 0, most_all = 0;
  for (int i = 0; i < nlocal; ++i) most = std::max(most, atom->num_bond[i]);
  MPI_Allreduce(&most, &most_all, 1, MPI_INT, MPI_MAX, world);
  const int width = 1 + 2 * std::max(most_all, 1);
  if (atom->nmax > nmax_loads || width != load_width) {
    nmax_loads = std::max(nmax_loads, atom->nmax);
    load_width = width;
    memory->destroy(loads);
    memory->create(loads, nmax_loads, load_width, "pipedomain:loads");
  }
  const std::size_t slots = load_slots();
  slot_force.assign(static_cast<std::size_t>(nlocal) * slots, nullptr);
  for (int i = 0; i < nlocal; ++i) {
    double *row = loads[i];
    const double **force = slot_force.data() + static_cast<std::size_t>(i) * slots;
    row[0] = atom->num_bond[i];
    for (int m = 0; m < atom->num_bond[i]; ++m) {
      force[m] = load_source ? load_source->normal_force(i, m) : nullptr;
      row[1 + 2 * m] = ubuf(atom->bond_atom[i][m]).d;
      row[2 + 2 * m] = owned_load(i, m);
    }
  }
  comm_mode = COMM_LOADS;
  compat::forward_comm(comm, this);
}

// The pipes this rank evaluates, once per network: every side but the impermeable ones and
// those whose pipe the same rank already evaluates from the other domain (they copy it, in
// domain order, as the twin it copies from may itself be a copy).
void FixPipedomain::list_pipes()
{
  const int nd = net->num_domains(), nr = num_rows();
  const bool typed = !a0_type.empty();
  pipes = PipeList{};
  for (int d = 0; d < nr; ++d) {
    const int k0 = row_first[d], k1 = row_first[d + 1];
    for (int k = k0; k < k1; ++k) {
      if (net->side_void[k] && void_bc[k] < 0) continue; // impermeable: cond stays 0
      const int tw = twin_side[k];
      if (tw >= 0 && other_local[k] < d) {
        pipes.copy_side.push_back(k);
        pipes.copy_from.push_back(tw);
        continue;
      }
      const int t = net->side_type[k];
      pipes.side.push_back(k);
      pipes.next.push_back(d >= nd ? net->split_end(k) : k + 1 < k1 ? k + 1 : k0);
      pipes.law.push_back(typed && t > 0 && t < static_cast<int>(law_type.size()) ? t : 0);
      // each pipe counted once: a void side, one evaluated here (a twin copies it), or the
      // lower id across ranks; a split domain's pipes are evaluated from both sides
      const bool twins = other_local[k] >= 0 && other_local[k] < nd && d < nd;
      pipes.counted.push_back(net->side_void[k] || twins || id_of_row(d) < net->side_other[k]);
    }
  }
}

// The bond of every evaluated pipe, once per re-mapping: its normal force stored on u
// (partner v) or on v (partner u), where the bond style keeps it if that atom is owned, in
// the loads table where it is a ghost.
void FixPipedomain::find_pipe_loads()
{
  tagint *tag = atom->tag;
  const int nlocal = atom->nlocal;
  const std::size_t slots = load_slots(); // slot_force is fill_loads' of this mapping
  auto find_bond = [&](int i, tagint partner) -> const double * {
    const double *row = loads[i];
    const int n = static_cast<int>(row[0]);
    for (int q = 0; q < n; ++q)
      if (static_cast<tagint>(ubuf(row[1 + 2 * q]).i) == partner)
        return i < nlocal ? slot_force[i * slots + q] : row + 2 + 2 * q;
    return nullptr;
  };
  const int *vat = net->side_atom.data();
  const std::size_t np = pipes.side.size();
  pipes.load.resize(np);
  pipes.x_u.resize(np);
  pipes.x_v.resize(np);
  for (std::size_t p = 0; p < np; ++p) {
    const int u = vat[pipes.side[p]], v = vat[pipes.next[p]];
    const double *f = find_bond(u, tag[v]);
    pipes.load[p] = f ? f : find_bond(v, tag[u]);
    pipes.x_u[p] = 3 * u;
    pipes.x_v[p] = 3 * v;
  }
  built_for.loads = net->mapping_version();
}

// Apertures (Eqs. 3, 4) and conductances (Eq. 2) of every pipe from the current positions,
// each pipe evaluated once (list_pipes).
void FixPipedomain::update_conductances()
{
  if (built_for.loads != net->mapping_version()) find_pipe_loads();
  // the positions from atom->x, one block of 3 doubles per atom (no row pointer per pipe)
  const double *xb = atom->nmax > 0 ? atom->x[0] : nullptr;
  const int np = static_cast<int>(pipes.side.size());
  const bool keep_apertures = keeps_pipe_rows(); // 8 bytes per side written, else not
  // the arrays and constants in locals: the loop's stores of doubles could otherwise alias
  // the fix's own doubles (the contact stiffness, the count), which it would load again
  const int *side = pipes.side.data(), *x_u = pipes.x_u.data(), *x_v = pipes.x_v.data();
  const int *law = pipes.law.data();
  const char *counted = pipes.counted.data();
  const double *const *loads = pipes.load.data();
  const double *length = side_length.data(), *factor = cond_factor.data();
  double *c_side = cond.data(), *a_side = aperture.data();
  const ApertureLaw *laws = law_type.data(); // the default law at 0
  const double kn = contact_kn;
  // each pipe's ends, length, bond compression and law; a pipe without a bond (null) is not
  // compressed by one; a compressed bond's gap is not used (Eq. 3)
  auto load_of = [&](int p) -> PipeLoad {
    const double *load = loads[p];
    const double *xu = xb + x_u[p], *xv = xb + x_v[p];
    return {xv[0] - xu[0], xv[1] - xu[1], length[side[p]], load ? std::max(0.0, -*load) : 0.0,
            laws + law[p]};
  };
  double capped = 0.0;
  auto store = [&](int p, double a) {
    const int k = side[p];
    if (keep_apertures) a_side[k] = a;
    c_side[k] = a * a * a * factor[k]; // Eq. 2 with L = R1 + R2
    if (a >= laws[law[p]].amax && counted[p]) capped += 1.0;
  };
  // two pipes at a time (pipe_aperture.h): their chains of dependent operations overlap
  int p = 0;
  for (; p + 1 < np; p += 2) {
    // the bonds' records are far from the pipes' neighbours in memory: ask for them early
    if (p + 33 < np) {
      __builtin_prefetch(loads[p + 32]); // null (no bond) does not fault
      __builtin_prefetch(loads[p + 33]);
    }
    double a[2];
    pipe_aperture_pair(load_of(p), load_of(p + 1), kn, a);
    store(p, a[0]);
    store(p + 1, a[1]);
  }
  if (p < np) store(p, pipe_aperture(load_of(p), kn));
  capped_here = capped;
  for (std::size_t c = 0; c < pipes.copy_side.size(); ++c)
    cond[pipes.copy_side[c]] = cond[pipes.copy_from[c]];
  if (keep_apertures)
    for (std::size_t c = 0; c < pipes.copy_side.size(); ++c)
      aperture[pipes.copy_side[c]] = aperture[pipes.copy_from[c]];
}

/* ---------------------------------------------------------------------- */

// Every domain's pressure into the tables of all its vertices, then ghosts -> owners
// (merge), owners -> ghosts (copy): afterwards each vertex knows all its domains, which is
// what a rebuild reads back by id. Ghost tables are cleared first (they must carry only this
// rank's domains back); owned tables only when the set of domains changed, since every entry
// is rewritten in place otherwise. The solvers do not read the tables: they use the halo.
void FixPipedomain::publish()
{
  publish_values(pressure);
  tables_complete = true;
}

// publish() for any per-domain value; the tables then hold those values, not pressures
void FixPipedomain::publish_values(const std::vector<double> &value)
{
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  for (int i = tables_fresh ? nlocal : 0; i < nall; ++i) table->clear(i);
  const int nr = num_rows();
  for (int d = 0; d < nr; ++d)
    for (int k = row_first[d]; k < row_first[d + 1]; ++k)
      if (!table->put(net->side_atom[k], id_of_row(d), value[d], own_slot[k]))
        table_full(atom->tag[net->side_atom[k]]);
  comm_mode = COMM_TABLE;
  compat::reverse_comm(comm, this);
  compat::forward_comm(comm, this);
  tables_fresh = true;
  tables_complete = false;
}

// The halo of this network: the owner rank of every remote domain across a pipe comes once
// through the tables (each rank publishes its rank as the value of its domains), then the
// halo agrees with each neighbouring rank which values it sends (domain_halo.h).
void FixPipedomain::build_halo()
{
  const int nr = num_rows(), nside = net->num_sides();
  publish_values(std::vector<double>(nr, static_cast<double>(comm->me)));
  std::unordered_map<std::int64_t, int> slot_of;
  std::vector<std::int64_t> wanted;
  std::vector<int> owner;
  side_halo.assign(nside, -1);
  for (int d = 0; d < nr; ++d)
    for (int k = row_first[d]; k < row_first[d + 1]; ++k) {
      if (net->side_void[k] || other_local[k] >= 0) continue;
      const auto it = slot_of.emplace(net->side_other[k], static_cast<int>(wanted.size()));
      if (it.second) {
        int hint = 0;
        wanted.push_back(net->side_other[k]);
        owner.push_back(
            static_cast<int>(table_lookup(net->side_atom[k], net->side_other[k], hint)));
      }
      side_halo[k] = it.first->second;
    }
  try {
    halo = DomainHalo(halo_comm, net->dom_id, wanted, owner);
  } catch (std::exception &e) {
    error->one(FLERR, "Fix pipedomain: {}", e.what());
  }
  halo_pressure.assign(wanted.size(), 0.0);
  halo_value.assign(wanted.size(), 0.0);
  // where each side reads the pressure across (measure_flows): a domain here, a halo slot,
  // a boundary value, or (an impermeable void side, conductance 0) its own domain
  const int nw = static_cast<int>(wanted.size());
  side_source.assign(nside, 0);
  for (int d = 0; d < nr; ++d)
    for (int k = row_first[d]; k < row_first[d + 1]; ++k)
      side_source[k] = net->side_void[k]     ? (void_bc[k] >= 0 ? nr + nw + void_bc[k] : d)
                       : other_local[k] >= 0 ? other_local[k]
                                             : nr + side_halo[k];
  built_for.halo = net->topology_version();
}

// the pressures of the remote domains across this rank's pipes
void FixPipedomain::exchange_pressures()
{
  halo.exchange(pressure.data(), halo_pressure.data());
}

// After re-neighbouring and before the network re-maps (post_neighbor) the domains' vertex
// indices are stale; the pressures go to the vertices found by tag (any image: ghosts are
// merged).
void FixPipedomain::publish_by_tag()
{
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  for (int i = nlocal; i < nall; ++i) table->clear(i);
  const int nr = std::min(static_cast<int>(pressure.size()), num_rows());
  for (int d = 0; d < nr; ++d)
    for (int k = row_first[d]; k < row_first[d + 1]; ++k) {
      const int i = atom->map(static_cast<tagint>(net->side_tag[k]));
      if (i >= 0 && !table->put(i, id_of_row(d), pressure[d])) table_full(atom->tag[i]);
    }
  comm_mode = COMM_TABLE;
  compat::reverse_comm(comm, this);
  compat::forward_comm(comm, this);
  tables_complete = true;
}

// BDF2's P^(n-1) into its own tables where a restart file may be written. A step whose
// history is not valid (after a rebuild, an explicit update) leaves the tables empty.
void FixPipedomain::publish_history()
{
  const int nall = atom->nlocal + atom->nghost;
  for (int i = 0; i < nall; ++i) history_table->clear(i);
  const int nr = num_rows();
  if (history_valid && static_cast<int>(p_history.size()) == nr)
    for (int d = 0; d < nr; ++d)
      for (int k = row_first[d]; k < row_first[d + 1]; ++k)
        history_table->put(net->side_atom[k], id_of_row(d), p_history[d]);
  comm_mode = COMM_HISTORY;
  compat::reverse_comm(comm, this);
  compat::forward_comm(comm, this);
}

// After read_restart: P^(n-1) by domain id, as the pressures. It holds only if every domain
// finds it (the network is the one it was written for).
void FixPipedomain::restore_history()
{
  history_from_restart = false;
  const int nd = net->num_domains(), nr = num_rows();
  p_history.assign(nr, 0.0);
  int missing = 0, missing_all = 0;
  std::vector<double> found_split(nr - nd, -INFINITY); // a split row's, where found
  for (int d = 0; d < nr; ++d) {
    bool found = false;
    for (int k = row_first[d]; k < row_first[d + 1] && !found; ++k)
      found = history_table->get(net->side_atom[k], id_of_row(d), p_history[d]);
    if (d < nd)
      missing += !found;
    else if (found)
      found_split[d - nd] = p_history[d];
  }
  if (nr > nd) {
    max_over_ranks(found_split);
    for (int s = 0; s < nr - nd; ++s) {
      p_history[nd + s] = found_split[s];
      missing += comm->me == 0 && !std::isfinite(found_split[s]);
    }
  }
  MPI_Allreduce(&missing, &missing_all, 1, MPI_INT, MPI_SUM, world);
  history_valid = missing_all == 0;
  if (history_valid) history_restored_for = net->topology_version();
}

// a put that found the atom's table full: more domains at one vertex than the tables hold
void FixPipedomain::table_full(tagint tag) const
{
  error->one(FLERR,
             "Fix pipedomain: atom {} is a vertex of more than {} domains; raise maxpipes of "
             "compute {}",
             tag, table->slots(), compute_id);
}

double FixPipedomain::table_lookup(int i, std::int64_t id, int &hint) const
{
  double p;
  if (!table->get(i, id, p, hint))
    error->one(FLERR,
               "Fix pipedomain: no pressure of domain {} at atom {}; raise comm_modify cutoff", id,
               atom->tag[i]);
  return p;
}

// One pass over the sides at the current pressures: the net inflow of every domain, per
// condition the rate into the sample (sums[b]), each pipe's flow for local output; with
// bound, this rank's stable explicit step (pipedomain::stable_dt, the same sums in the same
// order), returned (infinite without).
double FixPipedomain::measure_flows(std::vector<double> &sums, bool bound)
{
  const bool keep_side_flows = keeps_pipe_rows();
  double dt_here = std::numeric_limits<double>::infinity();
  const int nd = net->num_domains(), nr = num_rows(), nw = static_cast<int>(halo_pressure.size());
  // every pressure a side can see, in one array: this rank's domains and the split ones, the
  // halo's, the boundary values (side_source indexes it)
  p_seen.resize(nr + nw + conditions.size());
  std::copy(pressure.begin(), pressure.end(), p_seen.begin());
  std::copy(halo_pressure.begin(), halo_pressure.end(), p_seen.begin() + nr);
  for (std::size_t b = 0; b < conditions.size(); ++b) p_seen[nr + nw + b] = conditions[b].current;
  const int *src = side_source.data();
  // the sides of row d: its net inflow q and conductance sum c; void sides' flows into their
  // conditions' rates
  auto sides = [&](int d, double &q, double &c) {
    const double pd = pressure[d];
    for (int k = row_first[d]; k < row_first[d + 1]; ++k) {
      const double dq = cond[k] * (p_seen[src[k]] - pd);
      if (keep_side_flows) side_flow[k] = dq;
      q += dq;
      c += cond[k];
      if (void_bc[k] >= 0 && !fixed[d]) sums[void_bc[k]] += dq;
    }
  };
  // the terms of the whole row: its stable step, its injection, what leaves it if fixed;
  // into the conditions' rates where counted (a split row: on rank 0)
  auto finish = [&](int d, double q, double c, bool counted) {
    if (bound && !fixed[d])
      dt_here = std::min(dt_here, pipedomain::stable_dt(area_of(d), storage[d], c));
    if (inject_by[d] >= 0 && !fixed[d]) {
      const double qi = conditions[inject_by[d]].current * inject_share[d];
      q += qi;
      if (counted) sums[inject_by[d]] += qi;
    }
    if (fixed[d] && counted) sums[fixed_by[d]] -= q; // what leaves a fixed domain enters the sample
    inflow[d] = q;
  };
  for (int d = 0; d < nd; ++d) {
    double q = 0.0, c = 0.0;
    sides(d, q, c);
    finish(d, q, c, true);
  }
  if (nr == nd) return dt_here;
  // split rows: each rank's sides, then the sums over the ranks (one collective)
  split_part.assign(2 * (nr - nd), 0.0);
  for (int d = nd; d < nr; ++d) sides(d, split_part[2 * (d - nd)], split_part[2 * (d - nd) + 1]);
  sum_over_ranks(split_part);
  for (int d = nd; d < nr; ++d)
    finish(d, split_part[2 * (d - nd)], split_part[2 * (d - nd) + 1], d < counted_rows());
  return dt_here;
}

// An explicit sub-step in two halves: the flows at the current pressures (with bound: also
// this rank's stable step, returned), then the pressures advanced over dt by those flows.
double FixPipedomain::measure_substep(bool bound)
{
  // per condition: rate into the sample; then the volume stored and the classic law's dV
  step_sums.assign(conditions.size() + 2, 0.0);
  exchange_pressures();
  return measure_flows(step_sums, bound);
}

void FixPipedomain::advance_substep(double dt)
{
  const DomainSet s = domain_set();
  const int nd = net->num_domains();
  const int nb = static_cast<int>(conditions.size());
  std::vector<double> &sums = step_sums;
  if (law == UpdateLaw::CLASSIC)
    for (int d = 0; d < nd; ++d)
      if (!fixed[d]) sums[nb + 1] += dvolume[d];
  sums[nb] = explicit_update(s, law, dt, inflow.data(), dvolume.data(), pressure.data(),
                             &substep_not_finite);
  if (net->num_splits() > 0) substep_not_finite += split_explicit_update(dt, sums);
  // this rank's share of the update's volumes; summed over ranks once per update
  for (int b = 0; b < nb; ++b) update_sums[b] += sums[b] * dt;
  update_sums[nb] += sums[nb];
  update_sums[nb + 1] += sums[nb + 1];
}

// Eq. 1 on every vertex of every owned domain. Contributions to ghost vertices go to their
// owners by a reverse communication of the fix's own per-atom array; each owner then adds
// its total, which is kept for the steps until the next fluid update.
void FixPipedomain::pre_reverse_forces()
{
  built_for.forces = net->mapping_version();
  if (atom->nmax > nmax_out) {
    nmax_out = atom->nmax;
    memory->destroy(out);
    memory->destroy(out_atom);
    memory->create(out, nmax_out, NOUT, "pipedomain:out");
    memory->create(out_atom, nmax_out, 3, "pipedomain:out_atom");
    array_atom = out_atom;
  }
  // Eq. 1 summed per vertex over its corners (every row written), then the split domains'
  // and the voids' corners added
  const int nall = atom->nlocal + atom->nghost;
  double **x = atom->x;
  double *radius = atom->radius;
  if (built_for.corners != net->vertex_version() || !corners.built_for(nall)) {
    corners.build(nall, net->num_domains(), net->dom_first.data(), net->side_atom.data(),
                  frac_prev.data(), frac_next.data());
    built_for.corners = net->vertex_version();
  }
  if (nall > 0) corner_sums(corners, nall, x[0], pressure.data(), out[0]);
  split_corner_forces();
  // a void at a boundary pressure pushes the particles on its rim (the mean of its two pipes)
  const int nc = net->num_corners();
  for (int cn = 0; cn < nc; ++cn) {
    const int b1 = corner_bc[2 * cn], b2 = corner_bc[2 * cn + 1];
    if (b1 < 0 && b2 < 0) continue;
    const double p =
        0.5 * ((b1 >= 0 ? conditions[b1].current : 0.0) + (b2 >= 0 ? conditions[b2].current : 0.0));
    const int w = net->corner_atom[3 * cn], u = net->corner_atom[3 * cn + 1],
              v = net->corner_atom[3 * cn + 2];
    double fu[2] = {0.0, 0.0};
    corner_force(p, x[w], radius[w], x[u], radius[u], x[v], radius[v], fu);
    out[u][2] += fu[0];
    out[u][3] += fu[1];
  }
  comm_mode = COMM_OUTPUT;
  compat::reverse_comm(comm, this);
  // the per-atom output, and the force added while the atom's row is at hand (one pass, over
  // the blocks of the three arrays)
  const int nlocal = atom->nlocal;
  const bool add = forces_on;
  const double *ob = nlocal > 0 ? out[0] : nullptr;
  double *oa = nlocal > 0 ? out_atom[0] : nullptr, *fb = nlocal > 0 ? atom->f[0] : nullptr;
  for (int i = 0; i < nlocal; ++i) {
    const double *o = ob + static_cast<std::size_t>(NOUT) * i;
    oa[3 * i] = o[1] > 0.0 ? o[0] / o[1] : 0.0;
    oa[3 * i + 1] = o[2];
    oa[3 * i + 2] = o[3];
    if (add) {
      fb[3 * i] += o[2];
      fb[3 * i + 1] += o[3];
    }
  }
  if (local_flag && update->ntimestep % local_freq == 0) fill_local();
}

/* ---------------------------------------------------------------------- */

void FixPipedomain::fill_local()
{
  // rows: every owned domain, and the split ones on rank 0; or every side here
  const int nr = num_rows(), nout = counted_rows();
  const int n = local_pipes ? net->num_sides() : nout;
  if (n > nrows) {
    nrows = n;
    memory->destroy(rows);
    memory->create(rows, nrows, size_local_cols, "pipedomain:local");
  }
  if (!local_pipes) net->geometry(true);
  for (int d = 0; d < nr; ++d) {
    if (!local_pipes) {
      if (d >= nout) break;
      double *r = rows[d];
      r[0] = static_cast<double>(id_of_row(d));
      r[1] = pressure[d];
      r[2] = area_of(d);
      r[3] = cx_of(d);
      r[4] = cy_of(d);
      r[5] = inflow[d];
      continue;
    }
    for (int k = row_first[d]; k < row_first[d + 1]; ++k) {
      double *r = rows[k];
      r[0] = static_cast<double>(id_of_row(d));
      r[1] = static_cast<double>(net->side_other[k]);
      r[2] = net->side_void[k];
      r[3] = aperture[k];
      r[4] = cond[k];
      r[5] = side_flow[k];
    }
  }
  size_local_rows = n;
  array_local = rows;
}

double FixPipedomain::compute_vector(int n)
{
  // output between a rebuild (post_neighbor) and this step's pre_reverse: follow it first
  if (built_for.state != net->topology_version()) sync_state();
  const int nd = net->num_domains();
  const int nr = counted_rows();
  if (n == STORED || n == PMIN || n == PMAX || n == PMEAN || n == NDOMAINS || n == BALANCE_ERROR) {
    double s[3] = {0.0, 0.0, 0.0}, mm[2] = {-INFINITY, -INFINITY};
    for (int d = 0; d < nr; ++d) {
      const double a = area_of(d);
      if (!fixed[d]) s[0] += a * storage[d] * pressure[d];
      s[1] += a * pressure[d];
      s[2] += a;
      mm[0] = std::max(mm[0], -pressure[d]);
      mm[1] = std::max(mm[1], pressure[d]);
    }
    double sa[3], ma[2];
    MPI_Allreduce(s, sa, 3, MPI_DOUBLE, MPI_SUM, world);
    MPI_Allreduce(mm, ma, 2, MPI_DOUBLE, MPI_MAX, world);
    switch (n) {
      case STORED:
        return sa[0];
      case PMIN:
        return -ma[0];
      case PMAX:
        return ma[1];
      case PMEAN:
        return sa[2] > 0.0 ? sa[1] / sa[2] : 0.0;
      case NDOMAINS:
        return net->global[FixPipedomainNetwork::DOMAINS];
      default:
        return stored_added - steady_jumps - (inflow_total - dvolume_total);
    }
  }
  switch (n) {
    case INFLOW_RATE: {
      double t = 0.0;
      for (const auto &c : conditions) t += c.rate;
      return t;
    }
    case INFLOW_TOTAL:
      return inflow_total;
    case DT_BOUND:
      return dt_bound;
    case SUBSTEPS:
      return substeps;
    case FLUID_TIME:
      return fluid_time;
    case SOLVER_USED:
      return used;
    case ITERATIONS:
      return last_solve.iterations;
    case RESIDUAL:
      return last_solve.residual;
    case SETUP_TIME:
      return last_solve.setup_s;
    case SOLVE_TIME:
      return last_solve.solve_s;
    case STAGE_STEPS:
      return stage_steps;
    case STAGES_FORCED:
      return stages_forced;
    default:
      break;
  }
  if (n == size_vector - 1) return capped_pipes;
  const int b = n - NBASE;
  if (b < static_cast<int>(conditions.size())) return conditions[b].rate;
  // monitor: the pressure of the domain that contains the point
  const Monitor &m = monitors[b - conditions.size()];
  double **x = atom->x;
  double best = -INFINITY;
  for (int d = 0; d < nd; ++d) {
    const int *vat = net->side_atom.data() + net->dom_first[d];
    auto vx = [&](int k) {
      return x[vat[k]][0];
    };
    auto vy = [&](int k) {
      return x[vat[k]][1];
    };
    if (contains_point(net->dom_first[d + 1] - net->dom_first[d], vx, vy, m.x, m.y))
      best = std::max(best, pressure[d]);
  }
  // split domains: their cycle at the last rebuild
  for (int sp = 0; sp < net->num_splits(); ++sp) {
    const auto &v = net->splits[sp];
    auto vx = [&](int k) {
      return v.x[k];
    };
    auto vy = [&](int k) {
      return v.y[k];
    };
    if (contains_point(static_cast<int>(v.x.size()), vx, vy, m.x, m.y))
      best = std::max(best, pressure[nd + sp]);
  }
  double all;
  MPI_Allreduce(&best, &all, 1, MPI_DOUBLE, MPI_MAX, world);
  return std::isfinite(all) ? all : 0.0;
}

/* ---------------------------------------------------------------------- */

int FixPipedomain::pack_forward_comm(int n, int *list, double *buf, int /*pbc_flag*/, int * /*pbc*/)
{
  int m = 0;
  if (comm_mode == COMM_LOADS) {
    const int w = load_width;
    for (int k = 0; k < n; ++k) {
      std::memcpy(buf + m, loads[list[k]], sizeof(double) * w);
      m += w;
    }
    return m;
  }
  if (comm_mode == COMM_LOAD_FORCES) {
    // an owned atom's forces from where the bond style keeps them; a ghost's (sent on) from
    // its row
    const int nlocal = atom->nlocal;
    for (int k = 0; k < n; ++k) {
      const int i = list[k], nb = static_cast<int>(loads[i][0]);
      for (int q = 0; q < nb; ++q) buf[m++] = i < nlocal ? owned_load(i, q) : loads[i][2 + 2 * q];
    }
    return m;
  }
  FixPipedomainPressure *t = comm_mode == COMM_HISTORY ? history_table : table;
  const int w = t->width();
  for (int k = 0; k < n; ++k) {
    std::memcpy(buf + m, t->row(list[k]), sizeof(double) * w);
    m += w;
  }
  return m;
}

void FixPipedomain::unpack_forward_comm(int n, int first, double *buf)
{
  int m = 0;
  if (comm_mode == COMM_LOADS) {
    const int w = load_width;
    for (int i = first; i < first + n; ++i) {
      std::memcpy(loads[i], buf + m, sizeof(double) * w);
      m += w;
    }
    return;
  }
  if (comm_mode == COMM_LOAD_FORCES) {
    for (int i = first; i < first + n; ++i) {
      const int nb = static_cast<int>(loads[i][0]);
      for (int q = 0; q < nb; ++q) loads[i][2 + 2 * q] = buf[m++];
    }
    return;
  }
  FixPipedomainPressure *t = comm_mode == COMM_HISTORY ? history_table : table;
  const int w = t->width();
  for (int i = first; i < first + n; ++i) {
    std::memcpy(t->row(i), buf + m, sizeof(double) * w);
    m += w;
  }
}

int FixPipedomain::pack_reverse_comm(int n, int first, double *buf)
{
  int m = 0;
  if (comm_mode == COMM_OUTPUT) {
    for (int i = first; i < first + n; ++i)
      for (int c = 0; c < NOUT; ++c) buf[m++] = out[i][c];
    return m;
  }
  FixPipedomainPressure *t = comm_mode == COMM_HISTORY ? history_table : table;
  const int w = t->width();
  for (int i = first; i < first + n; ++i) {
    std::memcpy(buf + m, t->row(i), sizeof(double) * w);
    m += w;
  }
  return m;
}

void FixPipedomain::unpack_reverse_comm(int n, int *list, double *buf)
{
  int m = 0;
  if (comm_mode == COMM_OUTPUT) {
    for (int k = 0; k < n; ++k)
      for (int c = 0; c < NOUT; ++c) out[list[k]][c] += buf[m++];
    return;
  }
  FixPipedomainPressure *t = comm_mode == COMM_HISTORY ? history_table : table;
  const int w = t->width();
  for (int k = 0; k < n; ++k, m += w) {
    const double *row = buf + m;
    for (int q = 0; q < t->slots() && row[2 * q] != 0.0; ++q)
      if (!t->put(list[k], static_cast<std::int64_t>(row[2 * q]) - 1, row[2 * q + 1]))
        table_full(atom->tag[list[k]]);
  }
}

// Global state: a format marker (-2; the first format began with the fluid time, never
// negative), the totals, and BDF2's last step with whether the tables hold P^(n-1).
void FixPipedomain::write_restart(FILE *fp)
{
  if (comm->me != 0) return;
  const bool history = history_table && history_valid;
  const double list[10] = {-2.0,
                           fluid_time,
                           inflow_total,
                           stored_added,
                           dvolume_total,
                           steady_jumps,
                           static_cast<double>(last_fluid_step),
                           stages_forced,
                           dt_history,
                           history ? 1.0 : 0.0};
  const int size = sizeof(list);
  fwrite(&size, sizeof(int), 1, fp);
  fwrite(list, sizeof(double), 10, fp);
}

void FixPipedomain::restart(char *buf)
{
  const double *list = reinterpret_cast<double *>(buf);
  const int at = list[0] == -2.0 ? 1 : 0;
  fluid_time = list[at];
  inflow_total = list[at + 1];
  stored_added = list[at + 2];
  dvolume_total = list[at + 3];
  steady_jumps = list[at + 4];
  last_fluid_step = static_cast<bigint>(list[at + 5]);
  stages_forced = list[at + 6];
  if (at == 1) {
    dt_history = list[8];
    history_from_restart = list[9] != 0.0;
  }
}

namespace {
template <class... V> double vector_bytes(const V &...v)
{
  return (0.0 + ... + static_cast<double>(v.capacity() * sizeof(typename V::value_type)));
}
} // namespace

// the per-atom arrays and every per-domain and per-side vector (the solvers' own storage,
// Eigen's factor or hypre's hierarchy, is not counted)
double FixPipedomain::memory_usage()
{
  double bytes = static_cast<double>(nmax_loads) * load_width * sizeof(double);
  bytes += static_cast<double>(nmax_out) * (NOUT + 3) * sizeof(double);
  bytes += vector_bytes(pressure, volume_prev, storage, inflow, dvolume, fixed, fixed_by, inject_by,
                        inject_share, p_history, p_history2, dom_row, anchored, steady_row, diag,
                        source, dom_value, p_before, p_start);
  bytes += vector_bytes(cond, aperture, side_flow, void_bc, side_length, cond_factor, frac_prev,
                        frac_next, own_slot, other_local, twin_side, side_halo, side_row,
                        side_value, side_known, side_diag);
  bytes += vector_bytes(halo_pressure, halo_value, corner_bc, side_source, p_seen, slot_force);
  bytes += vector_bytes(pipes.side, pipes.next, pipes.law, pipes.counted, pipes.load, pipes.x_u,
                        pipes.x_v, pipes.copy_side, pipes.copy_from);
  bytes += vector_bytes(corners.first, corners.prev_x, corners.next_x, corners.domain,
                        corners.frac_prev, corners.frac_next, corners.fill);
  return bytes;
}
