// Exporting from the app: frame range and fps reach the file, cancel leaves nothing behind,
// errors are core's and never touch the document.
#include <catch2/catch.hpp>

#include "document.h"
#include "export/exportdialog.h"
#include "export/exportjob.h"
#include "export/exportrunner.h"
#include "actions.h"
#include "files/autosave.h"
#include "language.h"
#include "mainwindow.h"
#include "files/projectfile.h"
#include "io/atomicfile.h"
#include "project/projectio.h"
#include "settings.h"

#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QLabel>
#include <QLineEdit>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

#include <map>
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
    const auto s = exportAnimation(loaded->project, loaded->character, request, [&](double f) {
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
        const auto s = exportAnimation(loaded->project, loaded->character, request, [](double) { return false; });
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
    REQUIRE_FALSE(runExport(document, badRange, nullptr, report).has_value());
    REQUIRE(messages.size() == 1);
    REQUIRE(messages[0].contains("frame range"));

    ExportRequest badFolder{ExportFormat::Bvh, dir.filePath("missing/folder/a.bvh"), 0, 47, 24};
    REQUIRE_FALSE(runExport(document, badFolder, nullptr, report).has_value());
    REQUIRE(messages.size() == 2);
    REQUIRE(messages[1].contains("missing/folder"));

    ExportRequest good{ExportFormat::Bvh, dir.filePath("a.bvh"), 0, 47, 24};
    REQUIRE(runExport(document, good, nullptr, report).has_value());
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

namespace {
/** The root's height in the first frame of a BVH (its Yposition): tells the file's unit. */
double firstRootHeight(const std::string &text)
{
    std::smatch m;
    REQUIRE(std::regex_search(text, m, std::regex("Frame Time: [0-9.]+\\n(\\S+) (\\S+)")));
    return std::stod(m[2]);
}
} // namespace

TEST_CASE("the export dialog's presets choose the file's units and say what a unit is", "[export]")
{
    auto loaded = readProjectFile(kTwoKeyframes);
    REQUIRE(loaded);
    ExportDialog dialog(48, 24, QStringLiteral("/tmp/walk.bvh"));
    dialog.setCharacter(loaded->character);
    dialog.show();
    REQUIRE(QTest::qWaitForWindowExposed(&dialog));
    // The preset box and the unit line as the user sees them.
    QComboBox *presets = nullptr;
    for (QComboBox *box : dialog.findChildren<QComboBox *>())
        if (box->findText(QStringLiteral("Blender (m)")) >= 0)
            presets = box;
    REQUIRE(presets != nullptr);
    QLabel *unitLine = nullptr;
    for (QLabel *label : dialog.findChildren<QLabel *>())
        if (label->text().startsWith(QStringLiteral("1 unit")))
            unitLine = label;
    REQUIRE(unitLine != nullptr);
    REQUIRE(presets->currentText() == QStringLiteral("Maya / MotionBuilder (cm)"));
    REQUIRE(unitLine->text() == QStringLiteral("1 unit = 1 cm"));
    REQUIRE(dialog.request().units == ExportUnits::Default);

    QTemporaryDir dir;
    std::map<QString, double> heights;
    for (const QString &name : {QStringLiteral("Maya / MotionBuilder (cm)"), QStringLiteral("Blender (m)"),
                                QStringLiteral("Keep the rig's units")}) {
        presets->setFocus();
        presets->setCurrentIndex(presets->findText(name));
        QCoreApplication::processEvents();
        dialog.setPath(dir.filePath("walk.bvh"));
        const ExportRequest request = dialog.request();
        REQUIRE(exportAnimation(loaded->project, loaded->character, request));
        heights[name] = firstRootHeight(readText(request.path));
        INFO(name.toStdString() << ": " << unitLine->text().toStdString());
        REQUIRE(unitLine->text() == (name.startsWith("Maya") ? QStringLiteral("1 unit = 1 cm")
                                                             : QStringLiteral("1 unit = 1 m")));
    }
    // The mannequin's hips, in centimetres for Maya and in its own metres otherwise.
    REQUIRE(heights[QStringLiteral("Blender (m)")] > 0.5);
    REQUIRE(heights[QStringLiteral("Blender (m)")] < 1.5);
    REQUIRE(heights[QStringLiteral("Maya / MotionBuilder (cm)")] ==
            Approx(100 * heights[QStringLiteral("Blender (m)")]).epsilon(1e-7));
    REQUIRE(heights[QStringLiteral("Keep the rig's units")] == heights[QStringLiteral("Blender (m)")]);

    // glTF is in metres whatever the preset; a BVH rig keeps its own numbers, and says so.
    dialog.setPreset(ExportPreset::MayaMotionBuilder);
    dialog.setFormat(ExportFormat::Glb);
    REQUIRE(unitLine->text() == QStringLiteral("1 unit = 1 m (glTF is always in metres)"));
    Character cmu;
    cmu.spec = LINEA_ASSIMP_MODELS "/BVH/01_01.bvh";
    dialog.setFormat(ExportFormat::Bvh);
    dialog.setCharacter(cmu);
    REQUIRE(unitLine->text() == QStringLiteral("1 unit = 1 unit of 01_01.bvh (its file does not say which)"));
    REQUIRE(dialog.request().units == ExportUnits::Default);
    dialog.setPreset(ExportPreset::Blender);
    REQUIRE(dialog.request().units == ExportUnits::Source);
}

TEST_CASE("each export format keeps its own preset, BVH and FBX start on Maya's centimetres", "[export]")
{
    QTemporaryDir dir;
    Settings settings(dir.filePath("settings.ini"));
    CHECK(settings.exportPreset("bvh") == "maya");
    CHECK(settings.exportPreset("fbx") == "maya");
    CHECK(settings.exportPreset("glb") == "blender");

    ExportDialog dialog(48, 24, dir.filePath("walk.bvh"));
    dialog.setFormat(ExportFormat::Glb);
    dialog.setPreset(ExportPreset::Blender); // a .glb export for Blender...
    dialog.setFormat(ExportFormat::Bvh);
    CHECK(dialog.preset() == ExportPreset::MayaMotionBuilder); // ...leaves the BVH on Maya's cm
    dialog.setPreset(ExportPreset::KeepRigUnits);
    dialog.setFormat(ExportFormat::Fbx);
    CHECK(dialog.preset() == ExportPreset::MayaMotionBuilder);
    dialog.setFormat(ExportFormat::Glb);
    CHECK(dialog.preset() == ExportPreset::Blender);
    dialog.setFormat(ExportFormat::Bvh);
    CHECK(dialog.preset() == ExportPreset::KeepRigUnits);
    CHECK(dialog.presetFor(ExportFormat::Bvh) == ExportPreset::KeepRigUnits);

    settings.setExportPreset("glb", "blender");
    CHECK(settings.exportPreset("bvh") == "maya"); // one format's choice is not another's
}

TEST_CASE("renamed joints are listed for the user", "[export]")
{
    ExportSummary summary;
    REQUIRE(renamesMessage(summary).isEmpty());
    summary.renames = {{"mixamorig:Hips", "mixamorig_Hips"}, {"1st", "_1st"}};
    const QString text = renamesMessage(summary);
    REQUIRE(text.contains(QStringLiteral("names 2 joint")));
    REQUIRE(text.contains(QStringLiteral("mixamorig:Hips → mixamorig_Hips")));
    for (int i = 0; i < 20; ++i)
        summary.renames.push_back({"a:" + std::to_string(i), "a_" + std::to_string(i)});
    REQUIRE(renamesMessage(summary).contains(QStringLiteral("and 10 more")));
}

TEST_CASE("after File > Export the status bar says what was written: file, frames, rate, unit", "[export]")
{
    QStandardPaths::setTestModeEnabled(true);
    Translations translations; // as the app does: English plural forms come from linea_en.ts
    REQUIRE(translations.install(localeFor(Language::English)));
    QTemporaryDir dir;
    REQUIRE(dir.isValid());
    auto loaded = readProjectFile(kTwoKeyframes);
    REQUIRE(loaded);
    Document document;
    document.resetProject(loaded->project, loaded->character, QString());
    MainWindow window(&document);
    const QString path = dir.filePath(QStringLiteral("walk.bvh"));
    bool accepted = false;
    QTimer::singleShot(100, [&] {
        if (auto *dialog = qobject_cast<ExportDialog *>(QApplication::activeModalWidget())) {
            dialog->setFormat(ExportFormat::Bvh);
            dialog->setPreset(ExportPreset::MayaMotionBuilder);
            dialog->setPath(path);
            accepted = true;
            dialog->accept();
        }
    });
    window.actions()->exportAnimation()->trigger();
    REQUIRE(accepted);
    REQUIRE(QFileInfo::exists(path));
    const Project &p = loaded->project;
    const QString expected = QStringLiteral("Exported walk.bvh: %1 frames at %2 fps, 1 unit = 1 cm")
                                 .arg(p.length)
                                 .arg(p.fps);
    CHECK(window.statusBar()->currentMessage().toStdString() == expected.toStdString());
    window.autosave()->finish();
}
