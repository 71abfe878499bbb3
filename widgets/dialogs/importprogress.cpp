#include "importprogress.h"

#include <QCoreApplication>
#include <QEventLoop>
#include <QFileInfo>
#include <QProgressDialog>
#include <QTimer>

#include <thread>

namespace linea {

bool runJobWithProgress(QWidget *parent, const QString &label,
                        const std::function<void(const std::atomic<bool> &cancel)> &job, int showAfterMs)
{
    std::atomic<bool> cancel{false}, done{false};
    std::thread worker([&] {
        job(cancel);
        done = true;
    });

    QProgressDialog progress(label, QCoreApplication::translate("ImportProgress", "Cancel"), 0, 0, parent);
    progress.setWindowTitle(QCoreApplication::translate("ImportProgress", "Linea"));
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
    return !cancel;
}

std::optional<Expected<Character>> importCharacterWithProgress(QWidget *parent, const QString &path)
{
    const QFileInfo info(path);
    const QString label = QCoreApplication::translate("ImportProgress", "Importing %1…").arg(info.fileName());
    const std::filesystem::path file = info.absoluteFilePath().toStdString();
    return runWithProgress<Character>(parent, label, [file](const std::atomic<bool> &cancel) {
        return importCharacter(file, {.cancel = &cancel});
    });
}

} // namespace linea
