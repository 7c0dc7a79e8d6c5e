#pragma once
// Brush strokes applied one after another to the lighting offsets of a stage's meshes
// (chapter 4), and the layer that holds what they painted. `hdstylized paint` applies a stroke
// file through it and writes the layer; `hdstylized serve` applies the artist's strokes live,
// undoes and redoes them, and saves the same layer, so a saved stroke file re-painted by
// `paint` gives the same bytes.

#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "schemas/layer.h"
#include "schemas/stage.h"
#include "shading/brushes.h"
#include "shading/stroke.h"

namespace hds {

// The primvar a stroke's target paints: primvars:stylized:diffuseOffset / specularOffset.
const char* OffsetPrimvar(OffsetTarget target);

class PaintSession {
 public:
  // `stagePath` is the file `stage` was opened from; the layer sublayers it.
  PaintSession(std::shared_ptr<Stage> stage, std::string stagePath);

  // Applies `stroke` from the offsets the strokes before it left. False with `error` (naming
  // the stroke by its index among the applied ones) and nothing changed when it cannot paint.
  // `warning` gets a note that is not an error (a default painted under time samples).
  bool Apply(const Stroke& stroke, PaintReport* report, std::string* error,
             std::string* warning = nullptr);
  // Takes back the last applied stroke / applies the last undone one again. False when there
  // is none.
  bool Undo();
  bool Redo();

  const std::vector<Stroke>& strokes() const { return state_.strokes; }
  // The offsets of `mesh`'s `primvar` as painted now: the stage's own opinion (default and
  // time samples, as it was before the first stroke on it) with the painted values over it.
  // Null for a primvar no stroke touched.
  const Attribute* Offsets(const std::string& mesh, const std::string& primvar) const;
  // Every (mesh, primvar) a stroke touched, undone ones included (a live host puts each back
  // to Offsets() after an undo), in path order.
  std::vector<std::pair<std::string, std::string>> TouchedPrimvars() const;

  // The layer `hdstylized paint --out outPath` writes: it sublayers the stage (relative to
  // the output's folder), carries the root layer's stage metadata and holds every painted
  // primvar as an over.
  Layer BuildLayer(const std::string& outPath) const;

 private:
  struct State {
    std::vector<Stroke> strokes;
    std::map<std::pair<std::string, std::string>, Attribute> tracks;  // (mesh, primvar)
  };
  std::shared_ptr<Stage> stage_;
  std::string stagePath_;
  State state_;
  // Each touched primvar as the stage had it before the first stroke: where painting starts
  // from, whatever a host has since written into the stage.
  std::map<std::pair<std::string, std::string>, Attribute> baseline_;
  std::vector<State> undo_, redo_;
};

}  // namespace hds
