#pragma once
// The canvas's View menu entries: overlay toggles and the reference image (load, opacity, remove).

class QMenu;
class QWidget;

namespace linea {

class Document;
class SketchCanvas;

/** Adds the canvas's toggles and reference-image actions to menu (actions parented to parent). */
void addCanvasActions(QMenu *menu, SketchCanvas *canvas, Document *document, QWidget *parent);

} // namespace linea
