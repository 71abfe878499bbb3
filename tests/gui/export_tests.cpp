// Exporting from the app: frame range and fps reach the file, cancel leaves nothing behind,
// errors are core's and never touch the document.
#include <catch2/catch.hpp>

#include "document.h"
#include "export/exportdialog.h"
#include "export/exportjob.h"
#include "export/exportrunner.h"
#include "files/projectfile.h"
#include "io/atomicfile.h"
#include "project/projectio.h"
#include "settings.h"

#include <QApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QLabel>
#include <QLineEdit>
#include <QTemporaryDir>
#include <QTimer>

#include <regex>

using namespace linea;

namespace {
const QString kTwoKeyframes = QStringLiteral(LINEA_TEST_DATA_DIR "/two_keyframes.linea");

std::string readText(const QString &path)
{
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? file.readAll().toStdString() : std::string();
}

int bvhFrames(const std::string &text)
{
    std::smatch m;
    return std::regex_search(text, m, std::regex("Frames:\\s*(\\d+)")) ? std::stoi(m[1]) : -1;
}

bool hasTempLeftovers(const QString &dir)
{
    for (const QFileInfo &info : QDir(dir).entryInfoList(QDir::Files))
        if (isAtomicTempName(info.absoluteFilePath().toStdString()))
            return true;
    return false;
}
} // namespace

TEST_CASE("a BVH export writes the chosen frame range at the chosen rate", "[export]")
{
    auto loaded = readProjectFile(kTwoKeyframes);
    REQUIRE(loaded);
    QTemporaryDir dir;
    ExportRequest request{ExportFormat::Bvh, dir.filePath("jump.bvh"), 12, 35, 12};
    REQUIRE(exportFrameCount(loaded->project, request) == 12);
    int calls = 0;
    const Status s = exportAnimation(loaded->project, loaded->character, request, [&](double f) {
        ++calls;
        REQUIRE(f >= 0);
        REQUIRE(f <= 1);
        return true;
    });
    REQUIRE(s);
    REQUIRE(calls > 0);
    const std::string text = readText(request.path);
    REQUIRE(bvhFrames(text) == 12);
    REQUIRE(text.find("Frame Time: 0.0833333") != std::string::npos);
}

TEST_CASE("FBX and glTF exports write their files", "[export]")
{
    auto loaded = readProjectFile(kTwoKeyframes);
    REQUIRE(loaded);
    QTemporaryDir dir;
    for (ExportFormat format : {ExportFormat::Fbx, ExportFormat::Glb}) {
        ExportRequest request{format, dir.filePath("jump." + exportSuffix(format)), 0, 47, 24};
        REQUIRE(exportAnimation(loaded->project, loaded->character, request));
        REQUIRE(QFileInfo(request.path).size() > 1000);
    }
    REQUIRE(readText(dir.filePath("jump.fbx")).rfind("Kaydara FBX Binary", 0) == 0);
    REQUIRE(readText(dir.filePath("jump.glb")).rfind("glTF", 0) == 0);
}

TEST_CASE("a cancelled export leaves the previous file and no partial one", "[export]")
{
    auto loaded = readProjectFile(kTwoKeyframes);
    REQUIRE(loaded);
    QTemporaryDir dir;
    for (ExportFormat format : {ExportFormat::Bvh, ExportFormat::Fbx, ExportFormat::Glb}) {
        const QString path = dir.filePath("old." + exportSuffix(format));
        {
            QFile old(path);
            REQUIRE(old.open(QIODevice::WriteOnly));
            old.write("previous");
        }
        ExportRequest request{format, path, 0, 47, 24};
        const Status s = exportAnimation(loaded->project, loaded->character, request, [](double) { return false; });
        REQUIRE_FALSE(s);
        REQUIRE(s.message() == "export cancelled");
        REQUIRE(readText(path) == "previous");
    }
    REQUIRE_FALSE(hasTempLeftovers(dir.path()));
}

TEST_CASE("export errors are reported and the document does not change", "[export]")
{
    Document document;
    auto loaded = readProjectFile(kTwoKeyframes);
    REQUIRE(loaded);
    document.resetProject(loaded->project, std::move(loaded->character), kTwoKeyframes);
    const std::string before = serializeProject(document.project());
    QTemporaryDir dir;
    QStringList messages;
    const auto report = [&](const QString &m) { messages << m; };

    ExportRequest badRange{ExportFormat::Bvh, dir.filePath("a.bvh"), 10, 99, 24};
    REQUIRE_FALSE(runExport(document, badRange, nullptr, report));
    REQUIRE(messages.size() == 1);
    REQUIRE(messages[0].contains("frame range"));

    ExportRequest badFolder{ExportFormat::Bvh, dir.filePath("missing/folder/a.bvh"), 0, 47, 24};
    REQUIRE_FALSE(runExport(document, badFolder, nullptr, report));
    REQUIRE(messages.size() == 2);
    REQUIRE(messages[1].contains("missing/folder"));

    ExportRequest good{ExportFormat::Bvh, dir.filePath("a.bvh"), 0, 47, 24};
    REQUIRE(runExport(document, good, nullptr, report));
    REQUIRE(messages.size() == 2);
    REQUIRE(bvhFrames(readText(good.path)) == 48);
    REQUIRE(serializeProject(document.project()) == before);
    REQUIRE(document.undoStack() != nullptr);
}

TEST_CASE("the export dialog names the file after the chosen format", "[export]")
{
    ExportDialog dialog(48, 24, QStringLiteral("/tmp/walk.bvh"));
    REQUIRE(dialog.request().format == ExportFormat::Bvh);
    REQUIRE(dialog.request().lastFrame == 47);
    REQUIRE(dialog.request().fps == 24);
    dialog.setFormat(ExportFormat::Glb);
    REQUIRE(dialog.request().format == ExportFormat::Glb);
    REQUIRE(dialog.request().path == QStringLiteral("/tmp/walk.glb"));
    dialog.setFormat(ExportFormat::Fbx);
    REQUIRE(dialog.request().path == QStringLiteral("/tmp/walk.fbx"));
}

TEST_CASE("the export dialog's File label names its field instead of showing F&ile", "[export]")
{
    ExportDialog dialog(48, 24, QStringLiteral("/tmp/walk.bvh"));
    QLabel *fileLabel = nullptr;
    for (QLabel *label : dialog.findChildren<QLabel *>())
        if (label->text() == QStringLiteral("F&ile:"))
            fileLabel = label;
    REQUIRE(fileLabel);
    REQUIRE(fileLabel->buddy());
    CHECK(qobject_cast<QLineEdit *>(fileLabel->buddy())->text() == QStringLiteral("/tmp/walk.bvh"));
}

TEST_CASE("the export dialog starts in the project's folder with its name and the format's suffix", "[export]")
{
    QTemporaryDir dir;
    REQUIRE(dir.isValid());
    Document document;
    document.setCharacter(makeMannequin());
    document.setFilePath(dir.filePath(QStringLiteral("walk cycle.linea")));
    Settings settings(dir.filePath(QStringLiteral("settings.ini")));
    settings.setLastFolder(QStringLiteral("export"), QDir::tempPath()); // an earlier export elsewhere
    QString bvh, glb;
    QTimer::singleShot(100, [&] {
        if (auto *dialog = qobject_cast<ExportDialog *>(QApplication::activeModalWidget())) {
            bvh = dialog->request().path;
            dialog->setFormat(ExportFormat::Glb);
            glb = dialog->request().path;
            dialog->reject();
        }
    });
    CHECK_FALSE(exportWithDialog(document, settings, nullptr));
    CHECK(bvh.toStdString() == dir.filePath(QStringLiteral("walk cycle.bvh")).toStdString());
    CHECK(glb.toStdString() == dir.filePath(QStringLiteral("walk cycle.glb")).toStdString());
}
