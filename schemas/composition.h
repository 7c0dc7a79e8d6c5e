#pragma once
// Composition engine behind Stage::Open / Stage::FromLayer (private to schemas/).
//
// Each composed prim gets a prim index: a tree of nodes, one per site (layer stack + prim
// path) that holds opinions for it, linked by the arcs that brought them in. The child prim's
// tree mirrors its parent's (ancestral arcs) and adds the arcs authored at the child's own
// sites. Strength order is a depth-first walk of the tree with siblings sorted LIVRPS
// (specializes moved behind everything else), layers of one layer stack strongest first.

#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "base/diagnostics.h"
#include "schemas/layer.h"
#include "schemas/stage.h"
#include "schemas/stage_open.h"

namespace hds {
namespace composition {
struct Node;
struct LayerStack;
}  // namespace composition

class StageBuilder {
 public:
  explicit StageBuilder(Diagnostics& diag, StageOpenOptions options = {});
  ~StageBuilder();
  // Reads the root layer (USD text or glTF) and composes it; nullptr when it cannot be read.
  std::unique_ptr<Stage> Open(const std::string& path);
  std::unique_ptr<Stage> Compose(std::shared_ptr<const Layer> root);

 private:
  using Node = composition::Node;
  using LayerStack = composition::LayerStack;

  std::shared_ptr<const Layer> LoadLayer(const std::string& resolvedPath,
                                         const SourceLocation& arcSite, const std::string& arcText);
  const LayerStack* GetLayerStack(std::shared_ptr<const Layer> root);
  void AddSublayers(LayerStack& stack, const Layer& layer, double offset, double scale,
                    std::vector<std::string>& chain);

  // The prim index of `path` in `stack` (memoized; nullptr when no spec exists). Without
  // variants, variant sets at this level are left for the consuming index to select, so a
  // selection authored on the referencing prim wins over the referenced layer's own.
  const Node* SiteIndex(const LayerStack* stack, const std::string& path, bool withVariants);
  // Arcs authored at the sites of a freshly mirrored index (not its variants).
  void AddArcsAtLevel(Node& root, int depth);
  void AddDirectArcs(Node& node, int depth);
  void AddVariants(Node& root, int depth);
  void AddArcTarget(Node& node, int depth, int arcType, const LayerStack* stack,
                    const std::string& targetPath, double offset, double scale, int order,
                    const SourceLocation& where, const std::string& arcText);
  // A class arc authored inside a reference also applies, mapped, in every referencing layer
  // stack above it (USD's implied inherits), so the referencing context can override the class.
  void AddImpliedClass(Node& node, int depth, int arcType, const std::string& classPath, int order);
  bool IsCycle(const Node& node, const LayerStack* stack, const std::string& targetPath) const;

  void ComposeChildren(Stage& stage, Prim& parent, const Node& parentIndex);
  void FillPrim(Prim& prim, const std::vector<const Node*>& order);

  Diagnostics& diag_;
  StageOpenOptions options_;
  std::map<std::string, std::shared_ptr<const Layer>> layerCache_;  // by resolved path
  std::vector<std::shared_ptr<const Layer>> usedLayers_;
  std::map<const Layer*, std::unique_ptr<LayerStack>> stacks_;
  std::map<std::pair<const LayerStack*, std::string>, std::unique_ptr<Node>> siteCache_[2];
  std::set<std::pair<const LayerStack*, std::string>> inProgress_;
  int arcDepth_ = 0;
};

}  // namespace hds
