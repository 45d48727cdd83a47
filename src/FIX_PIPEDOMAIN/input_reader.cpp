#include "input_reader.h"

#include "atom.h"
#include "error.h"
#include "utils.h"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <limits>

using namespace LAMMPS_NS;

InputReader::InputReader(LAMMPS *lmp, std::string cmd, int n, char **a, int first) :
    Pointers(lmp), command(std::move(cmd)), narg(n), pos(first), arg(a)
{
}

std::string InputReader::keyword()
{
  current = arg[pos];
  current_at = pos++;
  current_values = 0;
  return current;
}

void InputReader::need(int n)
{
  if (current_at + n >= narg)
    error->all(FLERR, "{} keyword {} needs {} value(s), {} given", command, current, n,
               narg - current_at - 1);
  current_values = n;
}

void InputReader::unknown_keyword() const
{
  const std::string text = arg[current_at];
  // a number or a v_ name where a keyword belongs: most likely one value too many before it
  const bool value_like = utils::is_double(text) || text.rfind("v_", 0) == 0;
  int before = current_at - 1;
  while (before > 0 &&
         (utils::is_double(arg[before]) || std::string(arg[before]).rfind("v_", 0) == 0))
    --before;
  if (value_like && before >= 0)
    error->all(
        FLERR,
        "{}: '{}' stands where a keyword is expected; is it one value too many for keyword {}?",
        command, text, arg[before]);
  std::string lower = command;
  lower[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(lower[0])));
  error->all(FLERR, "Unknown {} keyword: {}", lower, text);
}

const char *InputReader::word()
{
  if (pos >= narg)
    error->all(FLERR, "{}: {} needs more values", command,
               current.empty() ? "the command" : current);
  return arg[pos++];
}

std::string InputReader::choice(const char *what, std::initializer_list<const char *> choices)
{
  const std::string v = word();
  std::string list;
  for (const char *c : choices) {
    if (v == c) return v;
    list += list.empty() ? c : std::string(", ") + c;
  }
  error->all(FLERR, "{} {} must be one of {}, not {}", command, what, list, v);
  return v;
}

// A number beyond the range of a double reads as infinity here and in LAMMPS 2022, while
// LAMMPS 2025 stops with an error of its own: the range is checked first, so both say which
// keyword got it.
double InputReader::finite(LAMMPS *lmp, const std::string &cmd, const char *what, const char *text)
{
  char *end = nullptr;
  const double parsed = std::strtod(text, &end);
  if (end != text && *end == '\0' && !std::isfinite(parsed))
    lmp->error->all(FLERR, "{}: {} must be a finite number, not {}", cmd, what, text);
  const double v = utils::numeric(FLERR, text, false, lmp);
  if (!std::isfinite(v))
    lmp->error->all(FLERR, "{}: {} must be a finite number, not {}", cmd, what, text);
  return v;
}

double InputReader::real(const char *what)
{
  return finite(lmp, command, what, word());
}

double InputReader::real(const char *what, double lo, double hi)
{
  const char *text = word();
  const double v = finite(lmp, command, what, text);
  if (v < lo || v > hi)
    error->all(FLERR, "{}: {} must be in [{}, {}], not {}", command, what, lo, hi, text);
  return v;
}

double InputReader::positive(const char *what)
{
  const char *text = word();
  const double v = finite(lmp, command, what, text);
  if (!(v > 0.0)) error->all(FLERR, "{}: {} must be > 0, not {}", command, what, text);
  return v;
}

double InputReader::nonnegative(const char *what)
{
  const char *text = word();
  const double v = finite(lmp, command, what, text);
  if (v < 0.0) error->all(FLERR, "{}: {} must be >= 0, not {}", command, what, text);
  return v;
}

double InputReader::fraction(const char *what)
{
  const char *text = word();
  const double v = finite(lmp, command, what, text);
  if (!(v > 0.0 && v < 1.0))
    error->all(FLERR, "{}: {} must be in (0, 1), not {}", command, what, text);
  return v;
}

int InputReader::integer(const char *what, int lo, int hi)
{
  const char *text = word();
  if (!utils::is_integer(text))
    error->all(FLERR, "{}: {} must be an integer, not {}", command, what, text);
  // read wide: a value beyond int must not wrap into range
  const bigint v = utils::bnumeric(FLERR, text, false, lmp);
  if (v < lo || v > hi)
    error->all(FLERR, "{}: {} must be in {}-{}, not {}", command, what, lo, hi, text);
  return static_cast<int>(v);
}

int InputReader::bond_type(const char *what)
{
  const char *text = word();
  if (!utils::is_integer(text))
    error->all(FLERR, "{}: {} must be a bond type, not {}", command, what, text);
  const bigint v = utils::bnumeric(FLERR, text, false, lmp);
  if (v < 1 || v > atom->nbondtypes)
    error->all(FLERR, "{}: {} {} does not exist (bond types are 1-{})", command, what, text,
               atom->nbondtypes);
  return static_cast<int>(v);
}
