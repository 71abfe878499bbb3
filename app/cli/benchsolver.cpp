// PLACEHOLDER — replaced by the solver benchmark in this session.
#include "cli/bench.h"
namespace linea::cli {
void benchSolver(const BenchOptions &, nlohmann::ordered_json &) {}
} // namespace linea::cli
