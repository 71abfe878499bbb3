#pragma once
// panels/: dock widgets beside the canvas. The body-line chooser of the paper's §4.

#include <QDockWidget>
#include <QString>

class QListWidget;
class QListWidgetItem;

namespace linea {

class Document;
class SketchTool;

/**
 * Lists "Auto" and the character's body lines by name. Clicking a row sets the line new strokes
 * use (SketchTool::setBodyLine), the row under the pointer is the tool's hovered line (the canvas
 * highlights it), and the line the current keyframe's last stroke used is shown in bold with a
 * marker. Rebuilt when the document's character changes.
 */
class BodyLinePanel : public QDockWidget
{
    Q_OBJECT

public:
    BodyLinePanel(Document *document, SketchTool *tool, QWidget *parent = nullptr);

    QListWidget *list() const { return mList; }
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
    QString mMarked;
};

} // namespace linea
