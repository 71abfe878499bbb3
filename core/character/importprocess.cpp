// importCharacter: the app's side of an import. linea-import reads the file with Assimp and
// sends back the rig (characterwire.h); a crash, hang or cancel there is an error here.
#include "character/importprocess.h"

#include "character/character.h"
#include "character/characterwire.h"
#include "util/childprocess.h"

#include <assimp/version.h>

#include <cstdlib>
#include <fstream>
#include <system_error>

namespace linea {

namespace {

Status checkReadable(const std::filesystem::path &path)
{
    std::error_code ec;
    if (!std::filesystem::exists(path, ec))
        return makeError("cannot open '" + path.string() + "': no such file");
    if (std::filesystem::is_directory(path, ec))
        return makeError("cannot open '" + path.string() + "': it is a directory, not a rig file");
    if (!std::ifstream(path, std::ios::binary).good())
        return makeError("cannot open '" + path.string() + "': permission denied or unreadable");
    if (std::filesystem::file_size(path, ec) == 0)
        return makeError("cannot import '" + path.string() + "': the file is empty");
    return {};
}

/** What the user reads when linea-import did not finish. */
Error importFailure(const std::filesystem::path &path, const std::filesystem::path &program,
                    const ChildJobResult &child)
{
    const std::string file = "cannot import '" + path.string() + "': ";
    const std::string assimp =
        "Assimp " + std::to_string(aiGetVersionMajor()) + "." + std::to_string(aiGetVersionMinor());
    switch (child.outcome) {
    case ChildOutcome::NotStarted:
        return makeError(file + "cannot start the import program " + program.string() + " (" + child.detail +
                         "); it is installed beside Linea, or named by LINEA_IMPORT");
    case ChildOutcome::TimedOut:
        return makeError(file + "Assimp was still reading it after " + child.detail +
                         " and was stopped; the file is damaged or too large for " + assimp);
    case ChildOutcome::Cancelled:
        return makeError(file + "cancelled");
    case ChildOutcome::Crashed:
    case ChildOutcome::Finished:
        break;
    }
    return makeError(file + "Assimp crashed reading it (" + child.detail + "); the file is damaged or uses " +
                     "something " + assimp + " cannot read. Nothing else was changed");
}

} // namespace

std::filesystem::path importProgram()
{
    if (const char *named = std::getenv("LINEA_IMPORT"); named && *named)
        return named;
    return runningExecutableDir() / "linea-import";
}

// Assimp 5.2.5 reads out of bounds and dereferences null on some damaged files (docs/robustness.md);
// in the app that would take the user's unsaved work with it. So another program reads the file
// and only its result crosses back: a crash there is an error here.
Expected<Character> importCharacter(const std::filesystem::path &path, const ImportOptions &options)
{
    if (Status readable = checkReadable(path); !readable)
        return readable.error();
    if (options.cancel && options.cancel->load())
        return makeError("cannot import '" + path.string() + "': cancelled");
    const std::filesystem::path program = importProgram();
    // "--" ends linea-import's options: a rig file may be called "-x.bvh".
    const ChildJobResult child = runChildProgram(program, {"--", path.string()},
                                                 {.timeoutSeconds = options.timeoutSeconds, .cancel = options.cancel});
    if (child.outcome != ChildOutcome::Finished)
        return importFailure(path, program, child);
    Expected<Character> character = decodeImportResult(child.bytes, path.string());
    if (!character)
        return character.error(); // linea-import's own message names the file already
    if (Status finished = finishCharacter(*character); !finished)
        return finished.error();
    return character;
}

} // namespace linea
