// A LAMMPS instance with the package's styles, driven command by command (test helper).
#ifndef PIPEDOMAIN_TEST_LAMMPS_SESSION_H
#define PIPEDOMAIN_TEST_LAMMPS_SESSION_H

#include "pipedomain_register.h"
#include "sci_format.h"

#include "atom.h"
#include "input.h"
#include "lammps.h"
#include "variable.h"

#include <mpi.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

class LammpsSession {
 public:
  // screen "none" for quiet runs; death tests pass "/dev/stderr" to see LAMMPS's error
  explicit LammpsSession(MPI_Comm comm = MPI_COMM_WORLD, const char *screen = "none")
  {
    // PIPEDOMAIN_TEST_SCREEN=/dev/stderr shows LAMMPS's output when a test goes wrong
    if (std::getenv("PIPEDOMAIN_TEST_SCREEN") && std::string(screen) == "none")
      screen = std::getenv("PIPEDOMAIN_TEST_SCREEN");
    const char *args[] = {"lmp", "-log", "none", "-screen", screen, "-nocite"};
    lmp = new LAMMPS_NS::LAMMPS(6, const_cast<char **>(args), comm);
    pipedomain::register_styles(lmp);
  }
  ~LammpsSession() { delete lmp; }
  // An error ends the process with LAMMPS's message on stderr, whichever LAMMPS this is: the
  // 2022 library aborts by itself, LAMMPS 2025 throws (what the death tests read either way)
  void cmd(const std::string &line)
  {
    try {
      lmp->input->one(line);
    } catch (const std::exception &e) {
      std::fprintf(stderr, "%s\n", e.what());
      std::fflush(stderr);
      std::exit(1);
    }
  }
  void cmds(const std::vector<std::string> &lines)
  {
    for (const auto &l : lines) cmd(l);
  }
  // value of an equal-style expression, e.g. "c_bp[1]" or "ebond"
  double eval(const std::string &expr)
  {
    cmd("variable pd_tmp equal " + expr);
    return lmp->input->variable->compute_equal("v_pd_tmp");
  }
  LAMMPS_NS::LAMMPS *lmp;
};

#endif
