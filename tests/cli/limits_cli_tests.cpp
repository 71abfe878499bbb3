// linea-cli on inputs past Linea's limits (docs/robustness.md): 100,000 nested arrays (which
// crashed solve and export with a segmentation fault), deep objects, a stroke of too many points,
// a file too large to read. Each is exit 2 and one "error:" line naming the file, and the output
// file is left as it was.
#include "clirunner.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include <unistd.h>

namespace fs = std::filesystem;
using linea::test::CliRun;
using linea::test::runCli;
using linea::test::slurp;

namespace {

std::string repeat(const std::string &s, int n)
{
    std::string out;
    out.reserve(s.size() * n);
    for (int i = 0; i < n; ++i)
        out += s;
    return out;
}

std::string tooManyPoints()
{
    std::string points;
    points.reserve(8 * 1'000'001);
    for (int i = 0; i <= 1'000'000; ++i)
        points += i ? ",[1,2]" : "[1,2]";
    return R"({"format": "linea-project", "version": 1, "character": "builtin:mannequin", "fps": 24, "length": 48,
  "keyframes": [{"frame": 0, "interpolation": "smooth", "strokes": [{"kind": "line_of_action", "body_line": "auto",
  "viewport": [1280, 720], "camera": {"eye": [0, 1, 4], "target": [0, 1, 0], "up": [0, 1, 0], "fov_deg": 40},
  "points": [)" + points + "]}]}]}";
}

struct Scratch {
    fs::path dir = fs::temp_directory_path() / ("linea_limitscli_" + std::to_string(::getpid()));
    Scratch() { fs::create_directories(dir); }
    ~Scratch() { fs::remove_all(dir); }
};

} // namespace

TEST_CASE("linea-cli refuses inputs past its limits with one error line and touches no output", "[badinput][limits]")
{
    Scratch s;
    const std::vector<std::pair<std::string, std::string>> inputs = {
        {"deep_arrays", repeat("[", 100000) + repeat("]", 100000)},
        {"deep_objects", repeat("{\"a\":", 100000) + "1" + repeat("}", 100000)},
        {"deep_keyframes", R"({"format": "linea-project", "version": 1, "keyframes": )" + repeat("[", 100000) +
                               repeat("]", 100000) + "}"},
        {"too_many_points", tooManyPoints()},
    };
    for (const auto &[name, text] : inputs) {
        const fs::path in = s.dir / (name + ".linea");
        std::ofstream(in, std::ios::binary) << text;
        for (const char *out : {"out.linea", "out.bvh", "out.glb"}) {
            const fs::path target = s.dir / out;
            std::ofstream(target, std::ios::binary) << "the previous file";
            const std::string command = fs::path(out).extension() == ".linea" ? "solve" : "export";
            INFO(name << ": linea-cli " << command << " -o " << out);
            const CliRun run = runCli({command, in.string(), "-o", target.string()});
            INFO(run.err);
            CHECK(run.exitCode == 2);
            CHECK(run.err.rfind("error: " + in.string() + ": ", 0) == 0);
            CHECK(std::count(run.err.begin(), run.err.end(), '\n') == 1);
            CHECK(slurp(target) == "the previous file");
        }
        const CliRun info = runCli({"info", in.string()});
        CHECK(info.exitCode == 2);
        CHECK(info.out.empty());
    }
    // Too large to read: refused by its size (a sparse file: no disk used, nothing read).
    const fs::path huge = s.dir / "huge.linea";
    std::ofstream(huge) << "{";
    fs::resize_file(huge, 600ull << 20);
    const CliRun run = runCli({"solve", huge.string(), "-o", (s.dir / "out.linea").string()});
    CHECK(run.exitCode == 2);
    CHECK(run.err == "error: " + huge.string() + ": too large: 600 MB; Linea reads project files up to 512 MB\n");
}
