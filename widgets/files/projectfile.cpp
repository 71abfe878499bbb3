#include "projectfile.h"

#include "anim/projectcharacter.h"
#include "project/projectio.h"

#include <QDir>
#include <QFileInfo>

#include <filesystem>

namespace linea {

namespace {
std::filesystem::path toPath(const QString &path)
{
    return std::filesystem::path(path.toStdU16String());
}

bool isRelativeFileSpec(const std::string &spec)
{
    return spec.rfind("builtin:", 0) != 0 && std::filesystem::path(spec).is_relative();
}
} // namespace

QString projectFolder(const QString &filePath)
{
    return filePath.isEmpty() ? QString() : QFileInfo(filePath).absolutePath();
}

Expected<LoadedProject> readProjectFile(const QString &path, const QString &characterBaseDir,
                                        const std::atomic<bool> *cancel)
{
    auto project = loadProject(toPath(path));
    if (!project)
        return project.error();
    const QString baseDir = characterBaseDir.isEmpty() ? projectFolder(path) : characterBaseDir;
    auto character = loadProjectCharacter(*project, toPath(baseDir), {.cancel = cancel});
    if (!character)
        return makeError(path.toStdString() + ": " + character.message());
    return LoadedProject{std::move(*project), std::move(*character)};
}

std::string rebaseCharacterSpec(const std::string &spec, const QString &fromDir, const QString &toDir)
{
    if (!isRelativeFileSpec(spec) || fromDir.isEmpty() || toDir.isEmpty())
        return spec;
    const QString absolute = QDir(fromDir).absoluteFilePath(QString::fromStdString(spec));
    return QDir(toDir).relativeFilePath(absolute).toStdString();
}

Status writeProjectFile(Project project, const QString &path, const QString &fromDir)
{
    project.character = rebaseCharacterSpec(project.character, fromDir, projectFolder(path));
    return saveProject(project, toPath(path));
}

} // namespace linea
