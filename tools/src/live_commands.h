#ifndef MOCOMP_TOOLS_LIVE_COMMANDS_H_
#define MOCOMP_TOOLS_LIVE_COMMANDS_H_

#include <CLI/CLI.hpp>

namespace mocomp::tools {

// `mocomp serve`: the live tracking service over OpenIGTLink (mocomp::net::TrackingServer).
void AddServeCommand(CLI::App& app);
// `mocomp stream`: a session folder replayed to a server, its answers recorded as TUM.
void AddStreamCommand(CLI::App& app);

}  // namespace mocomp::tools

#endif  // MOCOMP_TOOLS_LIVE_COMMANDS_H_
