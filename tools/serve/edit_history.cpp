#include "tools/serve/edit_history.h"

#include <filesystem>

#include "tools/paint_session.h"

namespace hds {

void EditHistory::Record(EditStep step) {
  undone_.clear();
  if (step.gesture > 0 && !done_.empty() && done_.back().gesture == step.gesture && !step.stroke &&
      !done_.back().stroke) {
    EditStep& last = done_.back();
    for (AttributeChange& change : step.changes) {
      bool merged = false;
      for (AttributeChange& old : last.changes)
        if (old.prim == change.prim && old.after.name == change.after.name) {
          old.after = std::move(change.after);
          merged = true;
        }
      if (!merged) last.changes.push_back(std::move(change));
    }
    return;
  }
  done_.push_back(std::move(step));
}

std::optional<EditStep> EditHistory::Undo() {
  if (done_.empty()) return std::nullopt;
  undone_.push_back(std::move(done_.back()));
  done_.pop_back();
  return undone_.back();
}

std::optional<EditStep> EditHistory::Redo() {
  if (undone_.empty()) return std::nullopt;
  done_.push_back(std::move(undone_.back()));
  undone_.pop_back();
  return done_.back();
}

std::set<std::pair<std::string, std::string>> EditHistory::EditedAttributes() const {
  std::set<std::pair<std::string, std::string>> edited;
  for (const EditStep& step : done_)
    for (const AttributeChange& change : step.changes)
      edited.emplace(change.prim, change.after.name);
  return edited;
}

Layer BuildLookLayer(const Stage& stage, const EditHistory& history, const std::string& outPath,
                     const std::string& basePath) {
  namespace fs = std::filesystem;
  Layer layer;
  layer.identifier = outPath;
  CopyStageMetadata(stage.rootLayer(), &layer);
  const fs::path outDir = fs::absolute(outPath).parent_path();
  layer.subLayers = {fs::relative(fs::absolute(basePath), outDir).generic_string()};
  layer.subLayerOffsets = {Reference{}};
  for (const auto& [primPath, name] : history.EditedAttributes()) {
    const Prim* prim = stage.GetPrim(primPath);
    const Attribute* a = prim ? prim->GetAttribute(name) : nullptr;
    if (!a) continue;
    PropertySpec prop;
    prop.name = a->name;
    prop.typeName = a->typeName;
    prop.variability = a->variability;
    prop.custom = a->custom;
    prop.defaultValue = a->defaultValue;
    prop.timeSamples = a->timeSamples;
    prop.metadata = a->metadata;
    layer.FindOrCreateOver(primPath)->properties.push_back(std::move(prop));
  }
  return layer;
}

}  // namespace hds
