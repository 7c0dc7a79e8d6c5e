#pragma once
// Undo and redo of `hdstylized serve`: each step is either attribute edits (a control, a light
// drag) with the attributes' whole opinions before and after, or one brush stroke (whose
// offsets the paint session keeps). A drag sends many edits; those of one gesture are one step.

#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "schemas/layer.h"
#include "schemas/stage.h"

namespace hds {

struct AttributeChange {
  std::string prim;
  Attribute before;  // no value and no samples: the prim had no such attribute
  Attribute after;
};

struct EditStep {
  std::vector<AttributeChange> changes;  // empty for a stroke
  bool stroke = false;
  int gesture = 0;  // > 0: steps of the same gesture in a row merge
};

class EditHistory {
 public:
  // A new step; the redo list is dropped. A step of the last step's gesture merges into it,
  // keeping the first `before` of each attribute.
  void Record(EditStep step);
  // The step to take back (its `before`s to restore), or nothing.
  std::optional<EditStep> Undo();
  // The step to apply again (its `after`s), or nothing.
  std::optional<EditStep> Redo();

  // (prim, attribute) of every attribute edit the applied steps made, in path order.
  std::set<std::pair<std::string, std::string>> EditedAttributes() const;

 private:
  std::vector<EditStep> done_, undone_;
};

// The look layer `serve` saves: the edited attributes as the stage has them now, as overs,
// over `basePath` (relative to the output's folder), with the root layer's stage metadata.
Layer BuildLookLayer(const Stage& stage, const EditHistory& history, const std::string& outPath,
                     const std::string& basePath);

}  // namespace hds
