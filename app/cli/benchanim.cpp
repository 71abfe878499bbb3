// PLACEHOLDER — replaced by the sampling/export benchmark in this session.
#include "cli/bench.h"
namespace linea::cli {
void benchAnimation(const BenchOptions &, nlohmann::ordered_json &) {}
} // namespace linea::cli
