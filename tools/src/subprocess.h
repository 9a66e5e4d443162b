#ifndef MOCOMP_TOOLS_SUBPROCESS_H_
#define MOCOMP_TOOLS_SUBPROCESS_H_

#include <map>
#include <string>
#include <vector>

namespace mocomp::tools {

// Runs a program with an argument vector (posix_spawnp, no shell), so that arguments with
// spaces, quotes, `$` or non-ASCII bytes reach it as they are and are never interpreted.
// `env` adds or replaces variables of this process's environment for the child. Waits for
// it and returns its exit status, 128 + N when signal N ended it, or -1 (with *why set) when it
// could not be started.
int RunProgram(const std::vector<std::string>& argv,
               const std::map<std::string, std::string>& env = {}, std::string* why = nullptr);

}  // namespace mocomp::tools

#endif  // MOCOMP_TOOLS_SUBPROCESS_H_
