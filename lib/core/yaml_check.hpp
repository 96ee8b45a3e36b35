#pragma once
// YAML options files are parsed by PETSc, which reports a syntax error without its place: each
// -options_file_yaml FILE of the command line is read here first, so that a malformed one is an
// error naming the file, line and column.
namespace sf {

// Throws InputError for the first -options_file_yaml argument that cannot be read or parsed.
void check_yaml_options_files(int argc, char **argv);

} // namespace sf
