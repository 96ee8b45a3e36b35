#include "core/options.hpp"

namespace sf {

namespace {
// Options read only when a sparse factorisation is set up, which a run may never reach (a
// converged start needs no Newton step).
bool deferred_option(const std::string &name)
{
  for (const char *package : {"mat_mumps_", "mat_superlu", "mat_cholmod_", "mat_umfpack_"})
    if (name.find(package) != std::string::npos) return true; // also under a solver's prefix
  return false;
}
} // namespace

PetscErrorCode get_string(PetscOptionItems *PetscOptionsObject, const char *name, const char *help, std::string *value)
{
  char buf[PETSC_MAX_PATH_LEN];
  PetscBool set = PETSC_FALSE;
  PetscFunctionBeginUser;
  PetscCall(PetscOptionsString(name, help, "", value->c_str(), buf, sizeof buf, &set));
  if (set) *value = buf;
  PetscFunctionReturn(0);
}

PetscErrorCode refuse_renamed_options(std::initializer_list<RenamedOption> renamed)
{
  PetscFunctionBeginUser;
  for (const RenamedOption &r : renamed) {
    PetscBool given = PETSC_FALSE;
    PetscCall(PetscOptionsHasName(nullptr, nullptr, r.old_name, &given));
    if (given) throw InputError(std::string(r.old_name) + " was renamed " + r.new_name + ": pass " + r.new_name + " instead");
  }
  PetscFunctionReturn(0);
}

PetscErrorCode check_unused_options()
{
  PetscInt n;
  char **names, **values;
  PetscFunctionBeginUser;
  PetscCall(PetscOptionsLeftGet(nullptr, &n, &names, &values));
  std::string unused, deferred;
  for (PetscInt i = 0; i < n; ++i) {
    std::string &list = deferred_option(names[i]) ? deferred : unused;
    list += std::string(" -") + names[i];
  }
  PetscCall(PetscOptionsLeftRestore(nullptr, &n, &names, &values));
  if (!deferred.empty()) PetscCall(PetscPrintf(PETSC_COMM_SELF, "warning: solver options never used:%s\n", deferred.c_str()));
  if (!unused.empty()) throw InputError("unknown or unused option(s):" + unused + " (see -help)");
  PetscFunctionReturn(0);
}

} // namespace sf
