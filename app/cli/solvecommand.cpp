// PLACEHOLDER — to be replaced by the real 'solve' command in this session.
#include "cli/commands.h"

namespace linea::cli {

int runSolve(const std::vector<std::string> &)
{
    return badInput("the 'solve' command is not built yet");
}

} // namespace linea::cli
