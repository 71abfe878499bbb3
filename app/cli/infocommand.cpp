// PLACEHOLDER — to be replaced by the real 'info' command in this session.
#include "cli/commands.h"

namespace linea::cli {

int runInfo(const std::vector<std::string> &)
{
    return badInput("the 'info' command is not built yet");
}

} // namespace linea::cli
