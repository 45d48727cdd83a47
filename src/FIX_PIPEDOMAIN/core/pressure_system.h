/* FIX_PIPEDOMAIN core: the linear system of one implicit or steady fluid update.

   Backward Euler of the pressure update, for every free (not prescribed) domain d:

     (V_d S_d / dt) (P_d - P_d^old) = sum_k C_k (P_k - P_d) + Q_d

   with Q_d the domain's source (injection, and -dV/dt for the classic law). A steady row
   drops the storage term. The unknowns are the pressures of the free domains of all ranks,
   numbered contiguously per rank (rows row0 .. row0 + n - 1 here); a side whose face across
   has a known pressure (a void at its boundary value, a prescribed domain) moves to the
   right-hand side. The system is symmetric positive definite when every steady row is
   connected to a known pressure (see domain_anchoring.h), and it is handed to the solvers
   scaled symmetrically by its diagonal, B = D^-1/2 A D^-1/2, so that residuals weigh every
   domain alike whatever the conductance contrast (faults at 1e3-1e6 the rock's). */

#ifndef PIPEDOMAIN_PRESSURE_SYSTEM_H
#define PIPEDOMAIN_PRESSURE_SYSTEM_H

#include <cstdint>
#include <vector>

namespace pipedomain {

constexpr std::int64_t KNOWN_PRESSURE = -1; // a row index: the pressure there is given

struct PressureSystemInput {
  int n = 0;                              // domains on this rank
  const int *first = nullptr;             // CSR: sides of domain d, first[d] .. first[d+1]-1
  const double *cond = nullptr;           // per side: conductance (m^2/(Pa s))
  const std::int64_t *side_row = nullptr; // per side: global row across, or KNOWN_PRESSURE
  const double *side_known = nullptr;     // per side: the pressure across where it is known
  const std::int64_t *row = nullptr;      // per domain: global row, or KNOWN_PRESSURE
  const double *volume = nullptr;         // per domain (m^2)
  const double *storage = nullptr;        // per domain S (1/Pa)
  const double *source = nullptr;         // per domain (m^2/s); null: none
  const double *p_old = nullptr;          // per domain
  const char *steady = nullptr;           // per domain: 1 drops the storage term; null: none
};

// The scaled system on this rank's rows, in compressed rows with global column indices.
struct PressureSystem {
  std::int64_t row0 = 0;
  int n = 0;
  std::vector<int> ptr{0};
  std::vector<std::int64_t> col;
  std::vector<double> val, rhs;
  // per entry: the unscaled A (same pattern as val). Multigrid is built on A, whose smooth
  // error is the constant vector; B's is D^1/2 times it, which the coarse grids miss
  std::vector<double> raw;
  std::vector<double> scale; // per row: D^-1/2; the pressure is scale * solution
  std::vector<double> guess; // per row: the old pressure, scaled (a solver's first guess)
  std::vector<int> domain;   // per row: the local domain it is
};

// Diagonal A_dd of every free domain (0 for prescribed ones). dt > 0.
void system_diagonal(const PressureSystemInput &in, double dt, std::vector<double> &diag);

// The scaled system. side_diag: per side, the diagonal of the free domain across (from
// system_diagonal on its rank); ignored on other sides. A row whose diagonal is not positive
// (a domain without volume or pipes) keeps its old pressure.
//
// The pattern (rows in global order, each row's columns sorted, the entry each side adds
// to) depends only on the rows, so it is made once and kept while in.row and in.side_row
// hold; each assembly then only fills values, into the same arrays. A pipe of zero
// conductance keeps its entry, as an explicit zero.
class PressureAssembler {
 public:
  const PressureSystem &assemble(const PressureSystemInput &in, double dt,
                                 const std::vector<double> &diag, const double *side_diag);

 private:
  PressureSystem sys;
  std::vector<std::int64_t> pattern_row, pattern_side_row; // what the pattern was made for
  std::vector<int> diag_entry, side_entry;                 // per row / per side (-1: none)
  void make_pattern(const PressureSystemInput &in);
};

// One assembly with a pattern of its own (tests, one-off solves).
PressureSystem assemble_pressure_system(const PressureSystemInput &in, double dt,
                                        const std::vector<double> &diag, const double *side_diag);

// New pressures of the free domains from a solution of the scaled system.
void unscale_solution(const PressureSystem &sys, const std::vector<double> &y, double *p);

// ||rhs - B y|| / ||rhs|| of a system whose columns are all on this rank (0 if rhs = 0).
double relative_residual(const PressureSystem &sys, const std::vector<double> &y);

} // namespace pipedomain

#endif
