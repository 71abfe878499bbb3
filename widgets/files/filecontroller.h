#pragma once
// files/: the New / Open / Save / Save As flow of the main window, with its prompts and errors.

#include "files/projectfile.h"

#include <QObject>
#include <QString>

#include <functional>

class QWidget;

namespace linea {

class Document;
class Settings;

/**
 * Loads and saves the Document's project. Every failure is reported with core's message through
 * the error reporter and leaves the document as it was; a failed save keeps it modified.
 * The reporter, the unsaved-changes prompt and the file chooser are replaceable so tests can
 * drive the flow without modal dialogs.
 */
class FileController : public QObject
{
    Q_OBJECT

public:
    enum class SaveChoice { Save, Discard, Cancel };
    using ErrorReporter = std::function<void(const QString &message)>;
    using SavePrompt = std::function<SaveChoice()>;
    /** Returns the chosen path or "" when cancelled; `forSave` picks a save dialog. */
    using FileChooser = std::function<QString(bool forSave)>;

    FileController(Document *document, Settings *settings, QWidget *window);

    void setErrorReporter(ErrorReporter reporter) { mReportError = std::move(reporter); }
    void setSavePrompt(SavePrompt prompt) { mPrompt = std::move(prompt); }
    void setFileChooser(FileChooser chooser) { mChooseFile = std::move(chooser); }

    /** Where Save As starts: the last saved project's folder (else Documents), with the file's name. */
    QString saveSuggestion() const;
    /** "Untitled" or the file's name, for the window title. */
    QString displayName() const;
    bool isModified() const;

    /** Asks to save unsaved changes; false when the user cancels (or the save fails). */
    bool maybeSave();
    /** A new project on the built-in mannequin, after maybeSave. */
    bool newProject();
    /** File > Close (Ctrl+W): the project closes, after maybeSave, and a new one takes its place. */
    bool closeProject();
    /** maybeSave first, as every desktop application asks, then a file, then loads it. */
    bool open();
    /** maybeSave, then loads path; on failure the current document stays. */
    bool openFile(const QString &path);
    /** Saves to the document's path, or asks for one. */
    bool save();
    bool saveAs();
    /** Saves to path and makes it the document's path. */
    bool saveTo(const QString &path);
    /** Puts a loaded project in the document (no prompt), as modified when `modified`. */
    void adopt(LoadedProject loaded, const QString &filePath, bool modified);
    /** Shows a message through the error reporter. */
    void reportError(const QString &message) const;
    QWidget *window() const { return mWindow; }

signals:
    /** A project was opened or saved under a path: the recent-files list changed. */
    void recentFilesChanged();
    /** The document was saved successfully (autosave drops its recovery file). */
    void saved();

private:
    SaveChoice askToSave() const;
    QString chooseFile(bool forSave) const;
    /** openFile, asking about unsaved changes only when `ask`. */
    bool load(const QString &path, bool ask);

    Document *mDocument;
    Settings *mSettings;
    QWidget *mWindow;
    ErrorReporter mReportError;
    SavePrompt mPrompt;
    FileChooser mChooseFile;
};

} // namespace linea
