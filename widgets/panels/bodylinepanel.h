#pragma once
// panels/: dock widgets beside the canvas. The body-line chooser of the paper's §4.

#include <QDockWidget>
#include <QString>

class QCheckBox;
class QListWidget;
class QListWidgetItem;

namespace linea {

class Document;
class SketchTool;

/**
 * Lists "Auto" and the character's body lines by name. Clicking a row sets the line new strokes
 * use (SketchTool::setBodyLine), the row under the pointer is the tool's hovered line (the canvas
 * highlights it), and the line the current keyframe's last stroke used is shown in bold with a
 * marker. A picked line applies to one stroke, then the panel goes back to Auto, unless "Lock"
 * below the list is on (SketchTool::bodyLineLocked). Rebuilt when the document's character changes.
 */
class BodyLinePanel : public QDockWidget
{
    Q_OBJECT

public:
    BodyLinePanel(Document *document, SketchTool *tool, QWidget *parent = nullptr);

    QListWidget *list() const { return mList; }
    /** Checked: the picked line stays for the following strokes. */
    QCheckBox *lockBox() const { return mLock; }
    /** The body-line id shown as used by the last stroke, or empty. */
    QString markedBodyLine() const { return mMarked; }
    /** The row of a body-line id ("auto" included), or nullptr. */
    QListWidgetItem *itemFor(const QString &id) const;

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    void rebuild();
    void selectToolLine();
    void updateMarker();
    QString lastStrokeBodyLine() const;

    Document *mDocument;
    SketchTool *mTool;
    QListWidget *mList;
    QCheckBox *mLock;
    QString mMarked;
};

} // namespace linea
