#include "importprogress.h"

#include <QCoreApplication>
#include <QEventLoop>
#include <QFileInfo>
#include <QProgressDialog>
#include <QTimer>

#include <exception>
#include <optional>
#include <thread>

namespace linea {

std::optional<Expected<Character>> runImportWithProgress(QWidget *parent, const QString &label,
                                                         const CancellableImport &job, int showAfterMs)
{
    std::atomic<bool> cancel{false}, done{false};
    std::optional<Expected<Character>> result;
    std::thread worker([&] {
        try {
            result.emplace(job(cancel));
        } catch (const std::exception &e) { // an exception escaping a std::thread ends the app
            result.emplace(makeError(e.what()));
        }
        done = true;
    });

    QProgressDialog progress(label, QCoreApplication::translate("ImportProgress", "Cancel"), 0, 0, parent);
    progress.setWindowTitle(QCoreApplication::translate("ImportProgress", "Import Character"));
    progress.setWindowModality(Qt::WindowModal);
    progress.setMinimumDuration(showAfterMs);
    // setMinimumDuration does not restart Qt's own show timer (4 s) before the first setValue.
    QTimer::singleShot(showAfterMs, &progress, [&] {
        if (!done && !cancel)
            progress.show();
    });
    progress.setAutoReset(false);
    progress.setAutoClose(false);
    QObject::connect(&progress, &QProgressDialog::canceled, &progress, [&] {
        cancel = true;
        progress.setLabelText(QCoreApplication::translate("ImportProgress", "Cancelling…"));
    });
    QEventLoop loop;
    QTimer poll;
    QObject::connect(&poll, &QTimer::timeout, &loop, [&] {
        if (done)
            loop.quit();
    });
    poll.start(15);
    if (!done)
        loop.exec();
    worker.join();
    if (cancel)
        return std::nullopt;
    return std::move(*result);
}

std::optional<Expected<Character>> importCharacterWithProgress(QWidget *parent, const QString &path)
{
    const QFileInfo info(path);
    const QString label = QCoreApplication::translate("ImportProgress", "Importing %1…").arg(info.fileName());
    const std::filesystem::path file = info.absoluteFilePath().toStdString();
    return runImportWithProgress(parent, label, [file](const std::atomic<bool> &cancel) {
        return importCharacter(file, {.cancel = &cancel});
    });
}

} // namespace linea
