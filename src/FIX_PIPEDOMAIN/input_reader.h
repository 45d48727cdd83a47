/* -*- c++ -*- ----------------------------------------------------------
   FIX_PIPEDOMAIN: reading the arguments of a command.

   Every number a user gives is checked where it is read: finite (LAMMPS's own parser takes
   1e400 as infinity), in the range the command needs, integers without overflow, bond types
   that exist. Each error names the command, the quantity and the text given, and a value
   where a keyword was expected says which keyword came before and how many values it takes.
------------------------------------------------------------------------- */

#ifndef LMP_PIPEDOMAIN_INPUT_READER_H
#define LMP_PIPEDOMAIN_INPUT_READER_H

#include "pointers.h"

#include <initializer_list>
#include <string>

namespace LAMMPS_NS {

class InputReader : protected Pointers {
 public:
  // command: as users see it in messages ("Fix pipedomain"); args from arg[first] on
  InputReader(LAMMPS *lmp, std::string command, int narg, char **arg, int first);

  bool done() const { return pos >= narg; }
  // the next keyword, which takes nvalues values (checked when it is read)
  std::string keyword();
  // the current keyword takes n values: all must be there
  void need(int n);
  void unknown_keyword() const; // an error
  const std::string &keyword_name() const { return current; }

  const char *word();
  // one of the given words
  std::string choice(const char *what, std::initializer_list<const char *> choices);
  double real(const char *what);                       // finite
  double real(const char *what, double lo, double hi); // finite, in [lo, hi]
  double positive(const char *what);                   // finite, > 0
  double nonnegative(const char *what);                // finite, >= 0
  double fraction(const char *what);                   // in (0, 1)
  int integer(const char *what, int lo, int hi);       // an integer in [lo, hi]
  int bond_type(const char *what);                     // 1 .. number of bond types

  // a single number outside a keyword list (bond_coeff values, material files)
  static double finite(LAMMPS *lmp, const std::string &command, const char *what, const char *text);

 private:
  std::string command;
  int narg, pos;
  char **arg;
  std::string current;    // the keyword being read
  int current_at = -1;    // its position
  int current_values = 0; // how many values it took
};

} // namespace LAMMPS_NS

#endif
