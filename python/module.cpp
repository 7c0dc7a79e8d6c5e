// The `hdstylized` Python module: stages, render sessions and painting for pipeline scripts
// (docs/python.md). Each concept is bound in its own file.
#include "base/frame_heap.h"
#include "python/bindings.h"

PYBIND11_MODULE(hdstylized, m) {
  m.doc() =
      "hdStylized from Python: open USD stages (Stage.open), render frames into numpy arrays "
      "through the render session the hdstylized command uses (RenderSession), paint lighting "
      "offsets (paint). Errors raise hdstylized.Error carrying file/line/prim diagnostics. "
      "See docs/python.md.";
  // As `hdstylized` does at start: without it a 48-frame PNG sequence took 1.18x the command's
  // CPU time, the difference in page faults of the image writer's buffers.
  hds::KeepHeapBetweenFrames();
  hds::python::BindErrors(m);
  hds::python::BindStage(m);
  hds::python::BindSession(m);
  hds::python::BindPaint(m);
}
