// PLACEHOLDER — to be replaced by the real 'chains' command in this session.
#include "cli/commands.h"

namespace linea::cli {

int runChains(const std::vector<std::string> &)
{
    return badInput("the 'chains' command is not built yet");
}

} // namespace linea::cli
