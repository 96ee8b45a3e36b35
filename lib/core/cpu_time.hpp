#pragma once
// This process's CPU time: the core-seconds a realisation costs, which its wall time overstates
// whenever the machine is shared.
namespace sf {

double process_cpu_seconds();

} // namespace sf
