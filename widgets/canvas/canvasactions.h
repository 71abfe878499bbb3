#pragma once
// The canvas's View menu actions (made in Actions): overlay toggles and the reference image
// (load, opacity, remove), wired to the canvas and the document.

class QWidget;

namespace linea {

class Actions;
class Document;
class SketchCanvas;

/** Connects the canvas's actions; dialogs open over parent. The toggles take the canvas's state. */
void connectCanvasActions(const Actions &actions, SketchCanvas *canvas, Document *document, QWidget *parent);

} // namespace linea
