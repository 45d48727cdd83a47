/* -*- c++ -*- ----------------------------------------------------------
   FIX_PIPEDOMAIN: fix pipedomain

   Seepage through the pipe-domain network of a compute pipedomain/polygon, coupled to the
   particles (paper's Eqs. 1-10; doc/fix_pipedomain.rst):
     per pipe:    aperture from the normal force it carries (Eqs. 3, 4), cubic-law
                  conductance (Eq. 2)
     per domain:  pressure update (Eq. 8, Eq. 9 or the classic PFC form): explicit, sub-cycled
                  below the stable step (doc/theory.md section 2), or implicit / steady
                  through a linear solver (fix_pipedomain_implicit.cpp, doc/solvers.md)
     per particle: fluid force of every domain around it (Eq. 1)
   The solvers read the pressures of other ranks' domains across their pipes through the
   domain halo (core/domain_halo.h), point to point. Per-atom tables (domain id, pressure) on
   the domains' vertex atoms carry the pressures across network rebuilds (filled just before
   a rebuild, read back by id) and go to restart files; they migrate with the atoms.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(pipedomain,FixPipedomain);
// clang-format on
#else

#ifndef LMP_FIX_PIPEDOMAIN_H
#define LMP_FIX_PIPEDOMAIN_H

#include "fix.h"
#include "fix_pipedomain_network.h"

#include "comm.h"
#include "corners_by_atom.h"

#include "domain_halo.h"
#include "linear_solver.h"
#include "pressure_update.h"
#include "seepage_law.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace LAMMPS_NS {

class FixPipedomain : public Fix, public RebuildWatcher {
 public:
  enum Output {
    STORED,
    INFLOW_RATE,
    INFLOW_TOTAL,
    BALANCE_ERROR,
    PMIN,
    PMAX,
    PMEAN,
    DT_BOUND,
    SUBSTEPS,
    FLUID_TIME,
    NDOMAINS,
    SOLVER_USED,
    ITERATIONS,
    RESIDUAL,
    SETUP_TIME,
    SOLVE_TIME,
    STAGE_STEPS,
    STAGES_FORCED,
    NBASE
  };
  // how the pressures advance over one fluid update (solver keyword); AUTO picks EXPLICIT or
  // IMPLICIT at each update by estimated cost
  enum Solver { EXPLICIT, IMPLICIT, STEADY, AUTO };

  FixPipedomain(class LAMMPS *, int, char **);
  ~FixPipedomain() override;
  int setmask() override;
  void post_constructor() override;
  void init() override;
  void setup_pre_neighbor() override;
  void before_rebuild() override;
  void setup_pre_reverse(int, int) override;
  void pre_reverse(int, int) override;
  void end_of_step() override;
  double compute_vector(int) override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  void write_restart(FILE *) override;
  void restart(char *) override;
  double memory_usage() override;

  // pressure of each owned domain, aligned with the compute's domain arrays, then of each
  // split domain (the same on every rank), aligned with its splits
  const std::vector<double> &domain_pressures() const { return pressure; }

 private:
  enum CommMode { COMM_LOADS, COMM_LOAD_FORCES, COMM_TABLE, COMM_HISTORY, COMM_OUTPUT };
  enum BcKind { BC_DOMAIN, BC_VOID, BC_INJECT };
  struct Condition {
    BcKind kind;
    std::string region;
    std::string value; // number, or v_name of an equal-style variable
    double current = 0.0;
    double rate = 0.0; // fluid volume per time into the sample (m^2/s)
  };
  struct Monitor {
    double x, y;
  };

  char *compute_id;
  class FixPipedomainNetwork *net;    // the network of the compute (fix_pipedomain_network.h)
  class FixPipedomainPressure *table; // per atom: (domain id + 1, pressure) x slots
  std::string table_id;
  // BDF2 (order 2 only): P^(n-1) per atom like the pressures, written where a restart file is
  // due and read back once after read_restart, so that a restarted run continues with BDF2
  class FixPipedomainPressure *history_table = nullptr;
  std::string history_table_id;
  bool history_from_restart = false; // the restart file's global state says it holds P^(n-1)
  bigint history_restored_for = -1;  // the network version whose P^(n-1) came from it

  double mu;
  pipedomain::UpdateLaw law;
  pipedomain::ApertureLaw aperture_law;
  std::vector<double> a0_type; // per bond type (index 0: contacts and types out of range)
  std::vector<pipedomain::ApertureLaw> law_type; // the aperture law of each bond type
  pipedomain::Storage storage_all;
  std::vector<pipedomain::Storage> storage_type;
  double contact_kn;
  int forces_on, every;
  double safety, p_initial;
  int local_pipes; // local output per pipe (else per domain)
  // the per-side values only the local pipe rows read (apertures, flows) are kept only then
  bool keeps_pipe_rows() const { return local_flag && local_pipes; }
  std::vector<Condition> conditions;
  std::vector<Monitor> monitors;

  // physical fluid time and quasi-static staging: each fluid update advances fluid_dt (if set)
  // and, with a stage variable, happens once the mechanics has settled (the variable is
  // nonzero, checked every `every` steps) or after stage_max steps
  int substeps_max = 0; // > 0: more explicit sub-steps is an error
  bool substeps_warned = false;
  double fluid_dt = 0.0;
  std::string fluid_dt_var; // fluid/dt v_name: an equal-style variable, per update
  std::string stage_var;
  int stage_max = 0;
  bool stage_ready = false;
  bigint last_fluid_step = -1; // the step of the last fluid update
  double stage_steps = 0.0, stages_forced = 0.0;

  // implicit and steady updates (fix_pipedomain_implicit.cpp)
  Solver solver = EXPLICIT;
  std::string linear_name = "auto"; // "auto": eigen on one rank, hypre on more
  pipedomain::SolveSettings solve_settings;
  int nonconverged_error = 0; // 1: a solve that misses the tolerance is an error
  std::unique_ptr<pipedomain::LinearSolver> linear;
  pipedomain::SolveReport last_solve;
  pipedomain::PressureAssembler assembler;           // the system's pattern, kept between solves
  const class BondLoadSource *load_source = nullptr; // the bond style, if it gives forces
  int used = EXPLICIT;                               // the Solver of the last update
  int nonconverged_count = 0;
  std::vector<std::int64_t> dom_row;         // per domain: global row, or KNOWN_PRESSURE
  std::vector<std::int64_t> side_row;        // per side: global row across, or KNOWN_PRESSURE
  std::vector<char> anchored;                // per domain: reaches a known pressure
  std::vector<char> steady_row;              // per domain: no storage term this update
  std::vector<double> side_value;            // per side: a value of the domain across (exchange)
  std::vector<double> side_known, side_diag; // per side: known pressure / diagonal across
  std::vector<double> diag, source, dom_value, p_before, p_start; // per domain scratch of a solve
  int order = 1;                 // implicit: 1 backward Euler, 2 BDF2
  std::vector<double> p_history; // per domain: P^(n-1) for BDF2
  double dt_history = 0.0;       // the step that led to P^n
  bool history_valid = false;    // P^(n-1) holds for this network
  // adaptive BDF2 (keyword error): P^(n-2) for the error estimate, the step that led to
  // P^(n-1), the estimate of the last sub-step and the next sub-step's length
  double step_error = 0.0; // the local error allowed per sub-step, relative; 0: off
  std::vector<double> p_history2;
  double dt_history2 = 0.0;
  bool history2_valid = false;
  double last_estimate = -1.0; // -1: none (too little history)
  double dt_next = 0.0;
  std::vector<double> substep_lengths; // the implicit solves of one update
  double steady_jumps = 0.0;           // stored volume set by steady solves, not by flow

  // The network versions (topology: rebuilds; mapping: local atom indices; vertices: the
  // domains' vertex indices) that each piece of derived data was made for: a piece is stale
  // when the network's version differs. This is the whole of the fix's knowledge of what
  // changed.
  struct BuiltFor {
    bigint state = -1;   // topology: per-domain state and per-side tables (sync_state)
    bigint halo = -1;    // topology: the domain halo
    bigint rows = -1;    // topology: solver rows and anchoring
    bigint loads = -1;   // mapping: bond-load pointers and the loads width (bonds change
                         // only where LAMMPS re-neighbours)
    bigint forces = -1;  // mapping: the fluid forces per local atom
    bigint corners = -1; // vertices: the domains' corners grouped by local atom
  } built_for;
  const FixPipedomainNetwork *built_for_net = nullptr; // the network those versions count

  // per owned domain (aligned with the compute's arrays)
  std::vector<double> pressure, volume_prev, storage, inflow, dvolume;
  std::vector<char> fixed;
  std::vector<int> fixed_by, inject_by;
  std::vector<double> inject_share;
  // per side
  std::vector<double> cond;
  // per side, only with local pipe output: its pipe's aperture at the last fluid update, and
  // its flow into the domain at the last measure of that update (the flows that make up the
  // domain's net inflow)
  std::vector<double> aperture, side_flow;
  std::vector<int> void_bc;   // condition index of a void side, -1 impermeable
  std::vector<int> corner_bc; // per void corner: conditions of its two void pipes (-1: none)
  // per side, from the radii (fixed): its pipe's length L = R_u + R_next and 1/(12 mu L), and
  // where the vertex's contact points sit on its two pipes (R_u/(R_u + R_prev), R_u/(R_u +
  // R_next))
  std::vector<double> side_length, cond_factor, frac_prev, frac_next;
  pipedomain::CornersByAtom corners; // the domains' corners by local atom, for Eq. 1
  std::vector<int> own_slot;         // table slot last used per side (a hint)
  std::vector<int> other_local;      // per side: the other domain if it is ours, else -1
  std::vector<int> twin_side;        // per side: the same pipe in that domain, else -1
  // the pipes this rank evaluates (list_pipes): their side, the next side of the same domain
  // (the pipe's other end), aperture law (0: the default, else the bond type), whether a
  // capped aperture is counted here, where the bond's normal force is read (find_pipe_loads,
  // per re-mapping; null: no bond); and the sides that copy a twin evaluated here
  struct PipeList {
    std::vector<int> side, next, law;
    std::vector<char> counted;
    std::vector<const double *> load;
    std::vector<int> x_u, x_v; // per re-mapping: the two ends' offsets into atom->x (3 per atom)
    std::vector<int> copy_side, copy_from;
  } pipes;
  bool tables_complete; // every domain's pressure is in the tables
  int load_width;       // 1 + 2 x most bonds stored on one atom
  bool tables_fresh;    // owned tables hold exactly the current domains
  // the domain halo (domain_halo.h): the domains of other ranks read across pipes, built
  // at the first update after each rebuild; every solver exchanges through it
  MPI_Comm halo_comm;
  pipedomain::DomainHalo halo;
  std::vector<int> side_halo;        // per side: halo slot of the remote domain across, or -1
  std::vector<double> halo_pressure; // per slot: pressure, as the last sub-step or solve read it
  std::vector<int> side_source;      // per side: index of the pressure across in p_seen
  std::vector<double> p_seen;        // measure_flows: own, halo and boundary pressures
  std::vector<double> halo_value;    // per slot: any other value exchanged (rows, diagonals)

  // global bookkeeping (restart_global)
  double fluid_time, inflow_total, stored_added, dvolume_total;
  double dt_bound;
  int substeps;
  int substep_not_finite = 0;      // rows here not finite after the last explicit sub-step
  std::vector<double> update_sums; // this rank's volumes over the sub-steps of an update
  std::vector<double> step_sums;   // the same for one sub-step (kept: no allocation per sub-step)
  double capped_here = 0.0;        // pipes of this rank at amax, at the last conductances
  double capped_pipes = 0.0;       // all ranks, at the last fluid update (the last output)

  int comm_mode;
  int nslot;
  int nmax_loads;
  double **loads; // [nmax][load_width]: n, then (partner tag, compressive bond force)
  // per owned atom, (load_width - 1) / 2 slots: where the bond style keeps each bond's force
  // (null: none), found once per mapping; what the ghosts' loads are sent from at each update
  std::vector<const double *> slot_force;
  // bond slots per atom in loads and slot_force (the most bonds stored on one atom)
  std::size_t load_slots() const { return static_cast<std::size_t>(load_width - 1) / 2; }
  // the force of bond slot q of owned atom i, where the bond style keeps it (0 without)
  double owned_load(int i, int q) const
  {
    const double *f = slot_force[static_cast<std::size_t>(i) * load_slots() + q];
    return f ? *f : 0.0;
  }
  int nmax_out;
  double **out;      // [nmax][4]: pressure sum, domain count, fx, fy (per-atom output)
  double **out_atom; // [nmax][3]: pore pressure, fx, fy
  int nrows;
  double **rows;

  void parse_keywords(int narg, char **arg, int &local_every);
  void fluid_update();
  void not_finite(double count, double dtf);
  int count_not_finite() const;
  void attach();
  bool fluid_update_due();
  void check_substeps(int n, double dtf, double bound);
  double fluid_step_length() const;
  void sync_state();
  void classify_sides();
  void report_conditions();
  bool report_due = true; // the conditions' report of this run is still to come
  void fill_loads();
  void update_conductances();
  void list_pipes();
  void find_pipe_loads();
  void publish();
  void publish_by_tag();
  void publish_history();
  void restore_history();
  double measure_substep(bool bound);
  void advance_substep(double dt);
  double measure_flows(std::vector<double> &sums, bool bound);
  Solver choose_solver(int explicit_substeps) const;
  void implicit_update(double dtf, bool steady);
  bool implicit_solve(double dt, double dtf, bool steady);
  void adaptive_bdf2(double dtf, pipedomain::SolveReport &total);
  const std::vector<double> &fixed_substeps(double dtf, bool steady);
  static void add_report(pipedomain::SolveReport &total, const pipedomain::SolveReport &one);
  double bdf2_error_estimate(double dt);
  void number_rows();
  void find_anchored();
  void exchange_shared(const std::vector<double> &value);
  void report_solve(double dtf);
  void publish_values(const std::vector<double> &value);
  void build_halo();
  void exchange_pressures();
  void prepare_update();
  void pre_reverse_forces();
  void add_fluid_forces();
  pipedomain::DomainSet domain_set() const;
  double value_of(const Condition &c);
  void apply_conditions();
  double update_bound(double here);
  double table_lookup(int atom_index, std::int64_t id, int &hint) const;
  void table_full(tagint tag) const; // ends the run: the tables hold too few domains
  void fill_local();

  // ---- split domains (fix_pipedomain_split.cpp): domains no rank holds whole. They are the
  // rows nd .. nd + ns - 1 of every per-domain array (nd owned domains, ns split ones), with
  // the same values on every rank; this rank holds their sides that leave its atoms, after
  // the domains' sides (compute pipedomain/polygon). Whatever a domain sums over its sides, a
  // split one sums over each rank's sides and then over the ranks; what a domain adds to a
  // total, a split one adds on rank 0.
  std::vector<int> row_first; // CSR over all rows: the domains', then the split ones' sides
  int num_rows() const;
  double area_of(int row) const;
  double cx_of(int row) const;
  double cy_of(int row) const;
  std::int64_t id_of_row(int row) const;
  // the rows this rank adds to totals: its domains, and on rank 0 the split ones too
  int counted_rows() const;
  int end_of_side(int row, int k) const; // the atom at the pipe's other end
  // the storage coefficient of side k's material (a domain's is the mean over its sides)
  double side_storage(int k) const;
  std::vector<double> split_part; // scratch of the sums over the ranks
  void sum_over_ranks(std::vector<double> &v);
  void max_over_ranks(std::vector<double> &v);
  // per split domain s, sums over its sides on every rank, width of them (into split_part, at
  // width * s): add(k, part) adds side k's terms to part[0 .. width - 1]. One collective.
  template <class Add> void sum_over_split_sides(int width, Add add);
  void split_pressures_from_tables();
  void split_storage();
  double split_setup_bound();
  int split_explicit_update(double dt, std::vector<double> &sums);
  void split_corner_forces();
  int split_anchoring(); // the split rows this rank learned are anchored
  void split_diagonals(double dt_eff);
  const double *assemble_with_split_rows(pipedomain::PressureSystemInput &in);
  // rank 0's system input with the split rows appended, whole (their sides from every rank);
  // the per-row arrays of all rows (row, storage, source, old and steady) are the fix's own
  struct SplitRowsInput {
    std::vector<int> first;
    std::vector<double> cond, side_known, side_diag, volume;
    std::vector<std::int64_t> side_row;
  } split_input;
  void broadcast_split_rows(std::vector<double> &v);
};

inline int FixPipedomain::num_rows() const
{
  return net->num_domains() + net->num_splits();
}

inline double FixPipedomain::area_of(int row) const
{
  const int nd = net->num_domains();
  return row < nd ? net->dom_area[row] : net->split_area[row - nd];
}

inline double FixPipedomain::cx_of(int row) const
{
  const int nd = net->num_domains();
  return row < nd ? net->dom_cx[row] : net->split_cx[row - nd];
}

inline double FixPipedomain::cy_of(int row) const
{
  const int nd = net->num_domains();
  return row < nd ? net->dom_cy[row] : net->split_cy[row - nd];
}

inline int FixPipedomain::counted_rows() const
{
  return comm->me == 0 ? num_rows() : net->num_domains();
}

inline std::int64_t FixPipedomain::id_of_row(int row) const
{
  const int nd = net->num_domains();
  return row < nd ? net->dom_id[row] : net->splits[row - nd].id;
}

inline double FixPipedomain::side_storage(int k) const
{
  const int t = net->side_type[k];
  const pipedomain::Storage &st =
      t > 0 && t < static_cast<int>(storage_type.size()) && storage_type[t].ks > 0 ? storage_type[t]
                                                                                   : storage_all;
  return st.coefficient(law);
}

} // namespace LAMMPS_NS

#endif
#endif
