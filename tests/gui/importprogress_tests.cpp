// Importing off the GUI thread: a quick import shows no dialog, a slow one shows a busy dialog
// whose Cancel stops it; the GUI keeps processing events meanwhile.
#include "dialogs/importprogress.h"

#include <catch2/catch.hpp>

#include <QApplication>
#include <QProgressDialog>
#include <QPushButton>
#include <QTimer>
#include <QWidget>

#include <chrono>
#include <filesystem>
#include <thread>

using namespace linea;

namespace {

const std::string kModels = LINEA_ASSIMP_MODELS;

QProgressDialog *progressOf(QWidget &window)
{
    return window.findChild<QProgressDialog *>();
}

} // namespace

TEST_CASE("an import returns its rig, and one done before the dialog's delay shows no progress dialog",
          "[importprogress]")
{
    // Behaviour, not timing: how long Assimp takes depends on the machine's load (a sanitized
    // build on a busy CI machine took over the default 400 ms, and the dialog rightly showed).
    // So the "quick" case gets a delay no import of this file reaches: whatever the load, the
    // job ends first and nothing may show. The default path is checked for its result only.
    QWidget window;
    window.show();
    const QString path = QString::fromStdString(kModels + "/BVH/Boxing_Toes.bvh");
    const auto imported = importCharacterWithProgress(&window, path);
    REQUIRE(imported.has_value());
    REQUIRE(imported->ok());
    CHECK((*imported)->humanoid.has_value());

    bool dialogSeen = false;
    QTimer probe;
    QObject::connect(&probe, &QTimer::timeout, [&] {
        if (QProgressDialog *p = progressOf(window); p && p->isVisible())
            dialogSeen = true;
    });
    probe.start(5);
    const std::filesystem::path file = path.toStdString();
    const auto quick = runWithProgress<Character>(
        &window, QStringLiteral("Importing…"),
        [file](const std::atomic<bool> &cancel) { return importCharacter(file, {.cancel = &cancel}); }, 120000);
    REQUIRE(quick.has_value());
    REQUIRE(quick->ok());
    CHECK((*quick)->skeleton.size() == (*imported)->skeleton.size());
    CHECK_FALSE(dialogSeen);
}

TEST_CASE("a slow import shows a busy dialog whose Cancel stops it, and the GUI stays live",
          "[importprogress]")
{
    QWidget window;
    window.show();
    int ticks = 0; // events processed on the GUI thread while the job runs
    QTimer ticker;
    QObject::connect(&ticker, &QTimer::timeout, [&] { ++ticks; });
    ticker.start(10);
    // Waits for the dialog rather than looking at a fixed time: on a loaded machine the dialog's
    // own 200 ms timer started late and a probe at 600 ms found it not yet shown. With no dialog
    // the job runs its 20 s and the checks below fail (nothing may throw through Qt's event loop).
    bool wasVisible = false;
    QTimer probe;
    QObject::connect(&probe, &QTimer::timeout, [&] {
        QProgressDialog *p = progressOf(window);
        if (wasVisible || !p || !p->isVisible())
            return;
        wasVisible = true;
        CHECK(p->labelText() == QStringLiteral("Rigging…"));
        p->findChild<QPushButton *>()->click();
    });
    probe.start(10);
    const auto start = std::chrono::steady_clock::now();
    bool sawCancel = false;
    const auto result = runWithProgress<Character>(
        &window, QStringLiteral("Rigging…"),
        [&sawCancel](const std::atomic<bool> &cancel) -> Expected<Character> {
            const auto giveUp = std::chrono::steady_clock::now() + std::chrono::seconds(20);
            while (!cancel && std::chrono::steady_clock::now() < giveUp)
                std::this_thread::sleep_for(std::chrono::milliseconds(5));
            sawCancel = cancel;
            return makeError("stopped");
        },
        200);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    CHECK_FALSE(result.has_value());
    CHECK(sawCancel);
    CHECK(wasVisible);
    CHECK(seconds < 15); // the job alone would run 20 s
    CHECK(ticks > 5);    // the GUI thread went on processing events
}
