// baxter-bench's process_start_ms: what every run of a program pays before
// it does anything (the dynamic loader mapping and binding its libraries,
// their constructors), paid again by each of a sweep's thousands of runs.
#pragma once

#include <string>

namespace baxter {

// The median wall time in milliseconds of `program --help` with its
// standard output to /dev/null, over runs starts (at least 1), each
// started with posix_spawn (no shell) and waited for, after one start not
// counted (the first reads the libraries from disk; a sweep's runs find
// them in memory). Throws when the program cannot be started or does not
// exit with status 0.
double measureProcessStartMilliseconds(const std::string& program, int runs);

}  // namespace baxter
