#pragma once
// A render session: one stage rendered frame after frame. It owns the stage, the scene
// delegate and the render index, and draws through a render delegate (the GL context and its
// GPU resources) that several sessions may share. Tools, tests, benchmarks and the accuracy
// report set up every render through it; a long-lived host keeps one between frames and edits
// the stage through it, so that the next frame re-syncs only the prims an edit changed.
//
//   Stage ──▶ SceneDelegate ──▶ RenderIndex (prims + change tracker) ──▶ RenderDelegate
//               ▲ SetValue: EditedPrims → dirty bits         Sync          Render

#include <memory>
#include <string>

#include "delegate/render_delegate.h"
#include "delegate/render_index.h"
#include "delegate/scene_delegate.h"
#include "schemas/stage.h"

namespace hds {

struct SessionOptions {
  IncludedPurposes purposes;
  int levelOverride = -1;     // >= 0 replaces the render settings' subdivision level
  int limitTessellation = 0;  // RenderIndex::SetLimitTessellation
};

class RenderSession {
 public:
  // Populates the index from `stage`. What populating, syncing and rendering report goes to
  // diagnostics().
  RenderSession(std::shared_ptr<Stage> stage, RenderDelegate& renderer,
                SessionOptions options = {});

  // Moves to `time` and syncs what is dirty; the sync phase and the synced prims go to
  // `stats`.
  void Sync(double time, FrameStats& stats);
  // Renders the index as last synced. False, with errors in diagnostics(), when it cannot.
  bool Draw(const RenderRequest& request, FrameStats& stats, RenderResult* result);
  // Sync, then Draw: the frame at `time`.
  bool Render(double time, const RenderRequest& request, FrameStats& stats, RenderResult* result);

  // A live edit: `value` becomes the attribute's value at every time (Stage::SetValue), and
  // exactly the prims it changes are marked dirty for the next frame. False with `error` when
  // the prim or attribute does not exist, the value does not fit, or the attribute decides
  // what is populated (purpose: that needs a new session).
  bool SetValue(const std::string& primPath, const std::string& attribute, const Value& value,
                std::string* error);

  // A live edit of an attribute's whole opinion (Stage::SetAttribute), marked like SetValue.
  bool SetAttribute(const std::string& primPath, const Attribute& attribute, std::string* error);

  void SetLevelOverride(int level) { options_.levelOverride = level; }
  void SetLimitTessellation(int rate) { index_->SetLimitTessellation(rate); }

  const Stage& stage() const { return *stage_; }
  RenderIndex& index() { return *index_; }
  const RenderIndex& index() const { return *index_; }
  SceneDelegate& sceneDelegate() { return *sceneDelegate_; }
  RenderDelegate& renderer() { return renderer_; }
  Diagnostics& diagnostics() { return diag_; }

 private:
  std::shared_ptr<Stage> stage_;
  RenderDelegate& renderer_;
  SessionOptions options_;
  Diagnostics diag_;
  std::unique_ptr<SceneDelegate> sceneDelegate_;
  std::unique_ptr<RenderIndex> index_;
};

}  // namespace hds
