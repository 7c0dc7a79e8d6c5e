#include "delegate/render_session.h"

namespace hds {

RenderSession::RenderSession(std::shared_ptr<Stage> stage, RenderDelegate& renderer,
                             SessionOptions options)
    : stage_(std::move(stage)), renderer_(renderer), options_(options) {
  sceneDelegate_ = std::make_unique<SceneDelegate>(*stage_, diag_, options_.purposes);
  index_ = std::make_unique<RenderIndex>(*sceneDelegate_);
  if (options_.limitTessellation > 0) index_->SetLimitTessellation(options_.limitTessellation);
  index_->Populate();
}

void RenderSession::Sync(double time, FrameStats& stats) {
  index_->SetTime(time);
  index_->Sync(options_.levelOverride, stats);
}

bool RenderSession::Draw(const RenderRequest& request, FrameStats& stats, RenderResult* result) {
  return renderer_.Render(*index_, request, stats, result, diag_);
}

bool RenderSession::Render(double time, const RenderRequest& request, FrameStats& stats,
                           RenderResult* result) {
  Sync(time, stats);
  return Draw(request, stats, result);
}

bool RenderSession::SetValue(const std::string& primPath, const std::string& attribute,
                             const Value& value, std::string* error) {
  if (attribute == "purpose") {
    *error = "<" + primPath + ">.purpose decides which prims are drawn; open a new session";
    return false;
  }
  if (!stage_->SetValue(primPath, attribute, value, error)) return false;
  index_->MarkEdited(primPath, attribute);
  return true;
}

bool RenderSession::SetAttribute(const std::string& primPath, const Attribute& attribute,
                                 std::string* error) {
  if (attribute.name == "purpose") return SetValue(primPath, attribute.name, Value(), error);
  if (!stage_->SetAttribute(primPath, attribute, error)) return false;
  index_->MarkEdited(primPath, attribute.name);
  return true;
}

}  // namespace hds
