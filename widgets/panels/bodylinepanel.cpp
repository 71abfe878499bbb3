#include "bodylinepanel.h"

#include "bodylinenames.h"
#include "document.h"
#include "canvas/sketchtool.h"

#include "anim/keyframeops.h"

#include <QCheckBox>
#include <QEvent>
#include <QListWidget>
#include <QPainter>
#include <QPixmap>
#include <QVBoxLayout>

namespace linea {

namespace {

constexpr int kIdRole = Qt::UserRole;

// A dot for the line of the last stroke, and a blank of the same size so names stay aligned.
QIcon markerIcon(bool marked, const QColor &colour)
{
    QPixmap pixmap(12, 12);
    pixmap.fill(Qt::transparent);
    if (marked) {
        QPainter painter(&pixmap);
        painter.setRenderHint(QPainter::Antialiasing);
        painter.setPen(Qt::NoPen);
        painter.setBrush(colour);
        painter.drawEllipse(QRectF(2, 2, 8, 8));
    }
    return QIcon(pixmap);
}

} // namespace

BodyLinePanel::BodyLinePanel(Document *document, SketchTool *tool, QWidget *parent)
    : QDockWidget(tr("Body Lines"), parent), mDocument(document), mTool(tool), mList(new QListWidget(this)),
      mLock(new QCheckBox(tr("&Lock the picked line"), this))
{
    setObjectName(QStringLiteral("bodyLinePanel"));
    mList->setMouseTracking(true); // itemEntered on hover, without a button held
    mList->setSelectionMode(QAbstractItemView::SingleSelection);
    mList->viewport()->installEventFilter(this);
    mLock->setToolTip(tr("Off: a line picked here poses the next stroke only, then Auto picks again. "
                         "On: the picked line poses every stroke until you pick another."));
    mLock->setFocusPolicy(Qt::NoFocus); // keep the canvas's keys (Space, 1–5) working
    mLock->setChecked(tool->bodyLineLocked());
    auto *contents = new QWidget(this);
    auto *layout = new QVBoxLayout(contents);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(mList, 1);
    layout->addWidget(mLock);
    setWidget(contents);

    connect(mList, &QListWidget::currentItemChanged, this, [this](QListWidgetItem *item) {
        if (item)
            mTool->setBodyLine(item->data(kIdRole).toString());
    });
    connect(mList, &QListWidget::itemEntered, this, [this](QListWidgetItem *item) {
        const QString id = item->data(kIdRole).toString();
        mTool->setHoveredBodyLine(id == QLatin1String("auto") ? QString() : id);
    });
    connect(mTool, &SketchTool::changed, this, &BodyLinePanel::selectToolLine);
    connect(mLock, &QCheckBox::toggled, mTool, &SketchTool::setBodyLineLocked);
    connect(mTool, &SketchTool::lockedChanged, mLock, &QCheckBox::setChecked);
    connect(mDocument, &Document::strokeAdded, mTool, &SketchTool::strokeApplied);
    connect(mDocument, &Document::characterChanged, this, &BodyLinePanel::rebuild);
    connect(mDocument, &Document::projectChanged, this, &BodyLinePanel::updateMarker);
    connect(mDocument, &Document::currentFrameChanged, this, &BodyLinePanel::updateMarker);
    rebuild();
}

QListWidgetItem *BodyLinePanel::itemFor(const QString &id) const
{
    for (int row = 0; row < mList->count(); ++row)
        if (mList->item(row)->data(kIdRole).toString() == id)
            return mList->item(row);
    return nullptr;
}

bool BodyLinePanel::eventFilter(QObject *watched, QEvent *event)
{
    if (watched == mList->viewport() && event->type() == QEvent::Leave)
        mTool->setHoveredBodyLine({});
    return QDockWidget::eventFilter(watched, event);
}

void BodyLinePanel::rebuild()
{
    const QSignalBlocker blocker(mList); // filling the list must not choose a line for the tool
    mList->clear();
    auto *autoItem = new QListWidgetItem(tr("Auto"), mList);
    autoItem->setData(kIdRole, QStringLiteral("auto"));
    autoItem->setToolTip(tr("The solver picks the body line closest to the stroke"));
    if (const Character *character = mDocument->character()) {
        for (const BodyLine &line : character->bodyLines) {
            auto *item = new QListWidgetItem(bodyLineName(line.id), mList);
            item->setData(kIdRole, QString::fromStdString(line.id));
            item->setToolTip(QString::fromStdString(line.id));
        }
        for (const BodyLine &line : character->limbLines) {
            auto *item = new QListWidgetItem(bodyLineName(line.id), mList);
            item->setData(kIdRole, QString::fromStdString(line.id));
            item->setToolTip(tr("%1: poses this limb alone, from its first joint out; the rest of the body stays. "
                                "Auto takes it when a stroke starts at that joint.")
                                 .arg(QString::fromStdString(line.id)));
        }
    }
    mTool->setHoveredBodyLine({});
    if (!itemFor(mTool->bodyLine()))
        mTool->setBodyLine(QStringLiteral("auto")); // the old rig's line does not exist on this one
    selectToolLine();
    mMarked.clear();
    updateMarker();
}

void BodyLinePanel::selectToolLine()
{
    QListWidgetItem *item = itemFor(mTool->bodyLine());
    if (item && item != mList->currentItem()) {
        const QSignalBlocker blocker(mList);
        mList->setCurrentItem(item);
        mList->viewport()->update(); // blocked signals skip the view's own repaint of the change
    }
}

QString BodyLinePanel::lastStrokeBodyLine() const
{
    const Project &project = mDocument->project();
    const int index = findKeyframe(project, mDocument->currentFrame());
    if (index < 0 || project.keyframes[index].strokes.empty())
        return {};
    const Stroke &last = project.keyframes[index].strokes.back();
    return last.result ? QString::fromStdString(last.result->bodyLine) : QString();
}

void BodyLinePanel::updateMarker()
{
    mMarked = lastStrokeBodyLine();
    const QColor colour = palette().color(QPalette::Highlight);
    for (int row = 0; row < mList->count(); ++row) {
        QListWidgetItem *item = mList->item(row);
        const bool marked = !mMarked.isEmpty() && item->data(kIdRole).toString() == mMarked;
        QFont font = item->font();
        font.setBold(marked);
        item->setFont(font);
        item->setIcon(markerIcon(marked, colour));
        item->setStatusTip(marked ? tr("The last stroke of this keyframe used this line") : QString());
    }
}

} // namespace linea
