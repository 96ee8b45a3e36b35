#pragma once
// What a resumed run checks about the file it resumes: the options that make the numbers, and
// the network the file was computed on.
#include <map>
#include <string>

#include "network/fiber_network.hpp"

namespace sf {

// The option text of a run file ("-name value -flag ...") as name -> value ("" for a flag).
std::map<std::string, std::string> parse_option_text(const std::string &text);

// Throws InputError naming the first option whose value differs between the file's run and
// this one (or that only one of them sets), with both values. Options that only name outputs
// or steer the program (-output, -resume, -progress, -realizations, -snapshot_strains, ...)
// and -shear_gamma_max (a run can be extended or cut short) are not compared.
void check_same_options(const std::string &stored, const std::string &current, const std::string &path);

// Throws InputError unless the file's /network holds the same bonds and reference positions as
// the network rebuilt from the options (a file of an older build or another construction).
void check_same_network(const std::string &path, const FiberNetwork &net);

} // namespace sf
