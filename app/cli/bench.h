#pragma once
// Sections of `linea-cli bench`: each adds its figures (medians) to one JSON object.

#include <nlohmann/json.hpp>

namespace linea::cli {

struct BenchOptions {
    int cases = 200;      ///< generated strokes / samples per figure
    bool quick = false;   ///< fewer repetitions, for smoke tests
    bool verbose = false; ///< per-rig figures on stderr
};

/** solve_fixed_ms, solve_auto_ms, fit_us, iterations_median, cases (benchsolver.cpp). */
void benchSolver(const BenchOptions &options, nlohmann::ordered_json &out);
/** acc_* and ref_*: the paper's solver and the reference on traced strokes (benchaccuracy.cpp). */
void benchAccuracy(const BenchOptions &options, nlohmann::ordered_json &out);
/** Issue 26: every accuracy figure per rig of the zoo, and the worst rig's (acc_worst_*; benchrigs.cpp). */
void benchRigs(const BenchOptions &options, nlohmann::ordered_json &out);
/** sample_us, bvh_export_ms_10k, ... (benchanim.cpp). */
void benchAnimation(const BenchOptions &options, nlohmann::ordered_json &out);
/** project_load_ms_2000, project_save_ms_2000, peak_rss_mb_2000, ... (benchproject.cpp). */
void benchProject(const BenchOptions &options, nlohmann::ordered_json &out);
/** motion_<example>_floor_<on|off>_*: the motion figures of resources/examples (benchmotion.cpp). */
void benchMotion(const BenchOptions &options, nlohmann::ordered_json &out);
/** The measuring half of benchProject, run as `linea-cli bench --project-figures`: one JSON line. */
void printProjectFigures(const BenchOptions &options);

} // namespace linea::cli
