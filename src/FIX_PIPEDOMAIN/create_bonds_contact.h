/* -*- c++ -*- ----------------------------------------------------------
   FIX_PIPEDOMAIN: create_bonds/contact -- bond every pair of disks with
   |x_i - x_j| <= (r_i + r_j)(1 + tol), bond types chosen by atom types of the two ends
   or by the region holding the contact point. Doc: doc/create_bonds_contact.rst
------------------------------------------------------------------------- */

#ifdef COMMAND_CLASS
// clang-format off
CommandStyle(create_bonds/contact,CreateBondsContact);
// clang-format on
#else

#ifndef LMP_CREATE_BONDS_CONTACT_H
#define LMP_CREATE_BONDS_CONTACT_H

#include "command.h"
#include "lmptype.h"

namespace LAMMPS_NS {

class CreateBondsContact : public Command {
 public:
  CreateBondsContact(class LAMMPS *lmp) : Command(lmp) {}
  void command(int, char **) override;

 private:
  bool bonded_to(int i, tagint partner) const; // i owned: bonded or special already
  void add_bond(int i, tagint partner, int type);
};

} // namespace LAMMPS_NS

#endif
#endif
