#pragma once
// The hidden `linea --bench-frames N [FILE.linea]`: the canvas's frame figures, printed.

namespace linea {

class Document;

/**
 * Renders N frames of the document's character at 1600x1000 and prints medians: the GL paint by
 * kind of frame and by pass, playback and scrubbing rates, then the whole frame (presented to
 * presented) of the canvas alone and in the main window. Figures to report; no test asserts
 * them. Returns the process's exit code.
 */
int runFrameBench(Document &document, int frames);

} // namespace linea
