// PLACEHOLDER — to be replaced by the real 'export' command in this session.
#include "cli/commands.h"
namespace linea::cli {
int runExport(const std::vector<std::string> &) { return badInput("the 'export' command is not built yet"); }
} // namespace linea::cli
