// PLACEHOLDER — to be replaced by the real 'bench' command in this session.
#include "cli/commands.h"

namespace linea::cli {

int runBench(const std::vector<std::string> &)
{
    return badInput("the 'bench' command is not built yet");
}

} // namespace linea::cli
