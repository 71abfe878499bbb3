#pragma once
// The main window: places the canvas and the menus and wires actions to views.

#include <QMainWindow>

#include <functional>
#include <memory>

class QMenu;
class QUrl;

namespace linea {

class Actions;
class Autosave;
class BodyLinePanel;
class Document;
class FileController;
class PoseEdits;
class Settings;
class ShotCameraActions;
class SketchCanvas;
class TimelinePanel;
class SketchTool;

class MainWindow : public QMainWindow
{
    Q_OBJECT

public:
    explicit MainWindow(Document *document, QWidget *parent = nullptr);
    ~MainWindow() override;

    SketchCanvas *canvas() const { return mCanvas; }
    TimelinePanel *timeline() const { return mTimeline; }
    Actions *actions() const { return mActions; }
    FileController *files() const { return mFiles; }
    Autosave *autosave() const { return mAutosave; }
    Settings *settings() const { return mSettings.get(); }
    SketchTool *sketchTool() const { return mTool; }
    BodyLinePanel *bodyLinePanel() const { return mBodyLinePanel; }
    PoseEdits *poseEdits() const { return mPoseEdits; }
    ShotCameraActions *shotCamera() const { return mShotCamera; }
    /** How Help > Documentation opens a file (QDesktopServices by default; tests record the URL). */
    void setUrlOpener(std::function<bool(const QUrl &)> open) { mOpenUrl = std::move(open); }

    /** Restores the saved geometry and dock layout; call once every dock exists. */
    void restoreLayout();
    /**
     * Offers to recover a crashed session's autosave: of the file at `path` when given (never
     * another file's), else the newest; true when one was loaded.
     */
    bool offerRecovery(const QString &path = {});
    /** Starts playback (linea --play). */
    void startPlayback();

public slots:
    /** Opens the import dialog on a rig file; on OK the character changes as one undo step. */
    void importCharacterFile(const QString &path);

signals:
    /**
     * A character file (.bvh, .fbx, .gltf, .glb, .dae) was dropped on the window; the character
     * import connects here. Without a receiver the window says importing is not available.
     */
    void characterFileDropped(const QString &path);

protected:
    void closeEvent(QCloseEvent *event) override;
    void dragEnterEvent(QDragEnterEvent *event) override;
    void dropEvent(QDropEvent *event) override;

private:
    void createMenus();
    void createPoseMenu(QMenu *edit);
    // mainwindowtimeline.cpp: the timeline and Undo History docks, keyframe and playback menus.
    void createTimeline(QMenu *edit, QMenu *view);
    // mainwindowfiles.cpp: the File menu, title, autosave, drag and drop.
    void setupFiles();
    void createFileMenu(QMenu *file);
    void fillRecentMenu();
    void updateTitle();
    void showPreferences();
    void openDropped(const QString &path);
    // mainwindowpanels.cpp: the sketch tool, the body-line panel, the main toolbar, import.
    void setupSketching();
    void chooseCharacterFile();
    // mainwindowhelp.cpp: Help > Keyboard Shortcuts, Documentation, About.
    void createHelpMenu();
    void showShortcuts();
    void openDocumentation();
    void showAbout();

    Document *mDocument;
    Actions *mActions;
    SketchCanvas *mCanvas;
    std::unique_ptr<Settings> mSettings;
    FileController *mFiles = nullptr;
    Autosave *mAutosave = nullptr;
    QMenu *mRecentMenu = nullptr;
    QMenu *mViewMenu = nullptr; ///< View: the docks' toggles join it as the docks are made
    TimelinePanel *mTimeline = nullptr;
    SketchTool *mTool = nullptr;
    BodyLinePanel *mBodyLinePanel = nullptr;
    PoseEdits *mPoseEdits = nullptr;
    ShotCameraActions *mShotCamera = nullptr;
    std::function<bool(const QUrl &)> mOpenUrl;
};

} // namespace linea
