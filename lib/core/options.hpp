#pragma once
// The option conventions every program shares (PETSc options database: command line, options
// files, YAML): an invalid value, an option nobody read and an option given under a name it no
// longer has are InputErrors that name it, raised before any work.
#include <petscsys.h>

#include <initializer_list>
#include <sstream>
#include <string>

#include "core/error.hpp"

namespace sf {

// Throws InputError "invalid option <option> = <value>: <rule>" unless ok.
template <class T> void require(bool ok, const char *option, T value, const char *rule)
{
  if (ok) return;
  std::ostringstream msg;
  msg << "invalid option " << option << " = " << value << ": " << rule;
  throw InputError(msg.str());
}

// A string option, read between PetscOptionsBegin and PetscOptionsEnd; *value is kept (and shown
// by -help as the default) when the option is not given.
PetscErrorCode get_string(PetscOptionItems *PetscOptionsObject, const char *name, const char *help, std::string *value);

struct RenamedOption {
  const char *old_name, *new_name;
};
// Throws InputError "<old> was renamed <new>" for the first old name that the options database
// holds, whatever its value.
PetscErrorCode refuse_renamed_options(std::initializer_list<RenamedOption> renamed);

// Throws InputError naming every option that nobody read (a misspelled key, an option of another
// program or scene). Options read only when a sparse factorisation is set up (MUMPS, SuperLU,
// CHOLMOD, UMFPACK), which a run may never reach, are reported as a warning instead.
PetscErrorCode check_unused_options();

} // namespace sf
