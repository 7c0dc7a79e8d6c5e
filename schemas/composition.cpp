#include "schemas/composition.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <unordered_set>

#include "base/interrupt.h"
#include "base/path_util.h"
#include "schemas/layer_file.h"
#include "schemas/usda_parser.h"

namespace hds {
namespace composition {

// Arc kinds in LIVRPS strength order (the local node is the root of the tree).
enum ArcType {
  kRoot = 0,
  kInherit = 1,
  kVariant = 2,
  kReference = 3,
  kPayload = 4,
  kSpecialize = 5
};

const char* ArcName(int arc) {
  switch (arc) {
    case kInherit:
      return "inherits";
    case kVariant:
      return "variant";
    case kReference:
      return "references";
    case kPayload:
      return "payload";
    case kSpecialize:
      return "specializes";
    default:
      return "local";
  }
}

struct LayerStack {
  struct Entry {
    std::shared_ptr<const Layer> layer;
    double offset = 0.0;  // layer time -> stack time: offset + scale * t
    double scale = 1.0;
  };
  std::vector<Entry> layers;  // strongest first
  std::string identifier() const { return layers.empty() ? "" : layers[0].layer->identifier; }
};

struct SpecRef {
  int layer;  // index into the node's layer stack
  const PrimSpec* spec;
};

struct Node {
  const LayerStack* stack = nullptr;
  std::string path;  // prim path in the stack's namespace, variant selections stripped
  int arc = kRoot;
  int depth = 0;  // namespace depth at which the arc was authored (deeper = stronger)
  int order = 0;  // authored order among arcs of one kind
  // Maps this node's namespace onto its parent's: mapSource -> mapTarget; other paths map
  // onto themselves (USD's root identity for references). Empty: identity.
  std::string mapSource, mapTarget;
  double offset = 0.0, scale = 1.0;  // node time -> parent time
  std::vector<SpecRef> specs;        // strongest layer first
  std::vector<std::unique_ptr<Node>> children;
  Node* parent = nullptr;
  std::vector<std::string> variantsDone;  // variant sets handled at this namespace level

  void AddChild(std::unique_ptr<Node> child) {
    child->parent = this;
    auto pos = std::upper_bound(children.begin(), children.end(), child,
                                [](const std::unique_ptr<Node>& a, const std::unique_ptr<Node>& b) {
                                  if (a->arc != b->arc) return a->arc < b->arc;
                                  if (a->depth != b->depth) return a->depth > b->depth;
                                  return a->order < b->order;
                                });
    children.insert(pos, std::move(child));
  }

  std::unique_ptr<Node> Clone() const {
    auto n = std::make_unique<Node>();
    n->stack = stack;
    n->path = path;
    n->arc = arc;
    n->depth = depth;
    n->order = order;
    n->mapSource = mapSource;
    n->mapTarget = mapTarget;
    n->offset = offset;
    n->scale = scale;
    n->specs = specs;
    n->variantsDone = variantsDone;
    for (const auto& c : children) {
      auto cc = c->Clone();
      cc->parent = n.get();
      n->children.push_back(std::move(cc));
    }
    return n;
  }

  // The same arcs one namespace level down: the child prim `name` of every site.
  std::unique_ptr<Node> Mirror(const std::string& name) const {
    auto n = std::make_unique<Node>();
    n->stack = stack;
    n->path = AppendChild(path, name);
    n->arc = arc;
    n->depth = depth;
    n->order = order;
    n->mapSource = mapSource;
    n->mapTarget = mapTarget;
    n->offset = offset;
    n->scale = scale;
    for (const SpecRef& s : specs)
      if (const PrimSpec* c = s.spec->FindChild(name)) n->specs.push_back({s.layer, c});
    for (const auto& c : children) {
      if (auto m = c->Mirror(name)) {
        m->parent = n.get();
        n->children.push_back(std::move(m));
      }
    }
    if (n->specs.empty() && n->children.empty()) return nullptr;
    return n;
  }

  // Path in this node's namespace -> path in the root node's namespace ("" when unmappable).
  std::string MapToRoot(std::string p) const {
    for (const Node* n = this; n->parent; n = n->parent) {
      if (n->mapSource.empty()) continue;
      if (HasPathPrefix(p, n->mapSource))
        p = ReplacePathPrefix(p, n->mapSource, n->mapTarget);
      else if (HasPathPrefix(p, n->mapTarget))
        return "";  // would collide with the arc's target
    }
    return p;
  }

  // Node time -> root time.
  void TimeToRoot(double* o, double* s) const {
    double off = 0.0, sc = 1.0;
    for (const Node* n = this; n->parent; n = n->parent) {
      off = n->offset + n->scale * off;
      sc = n->scale * sc;
    }
    *o = off;
    *s = sc;
  }
};

// Strength order: depth-first, siblings LIVRPS-sorted, specializes subtrees after the rest.
void OrderNodes(const Node& n, std::vector<const Node*>& out, std::vector<const Node*>& deferred) {
  out.push_back(&n);
  for (const auto& c : n.children) {
    if (c->arc == kSpecialize)
      deferred.push_back(c.get());
    else
      OrderNodes(*c, out, deferred);
  }
}

std::vector<const Node*> StrengthOrder(const Node& root) {
  std::vector<const Node*> out, deferred;
  OrderNodes(root, out, deferred);
  for (size_t i = 0; i < deferred.size(); ++i) OrderNodes(*deferred[i], out, deferred);
  return out;
}

// A list op item with the layer (index in the node's stack) that authored it.
template <class T>
struct Tagged {
  T item;
  int layer;
};

template <class T>
void ApplyListOp(const ListOp<T>& op, int layer, std::vector<Tagged<T>>& items) {
  auto find = [&](const T& v) {
    return std::find_if(items.begin(), items.end(),
                        [&](const Tagged<T>& t) { return t.item == v; });
  };
  if (op.isExplicit) {
    items.clear();
    for (const T& v : op.explicitItems)
      if (find(v) == items.end()) items.push_back({v, layer});
    return;
  }
  for (const T& v : op.deleted) {
    auto it = find(v);
    if (it != items.end()) items.erase(it);
  }
  for (const T& v : op.added)
    if (find(v) == items.end()) items.push_back({v, layer});
  std::vector<Tagged<T>> front;
  for (const T& v : op.prepended) {
    auto it = find(v);
    if (it != items.end()) items.erase(it);
    front.push_back({v, layer});
  }
  items.insert(items.begin(), front.begin(), front.end());
  for (const T& v : op.appended) {
    auto it = find(v);
    if (it != items.end()) items.erase(it);
    items.push_back({v, layer});
  }
}

// Composes a list op field over the specs of a node, weakest layer first.
template <class T>
std::vector<Tagged<T>> ComposeListField(const Node& node, ListOp<T> PrimSpec::*field) {
  std::vector<Tagged<T>> items;
  for (auto it = node.specs.rbegin(); it != node.specs.rend(); ++it)
    ApplyListOp(it->spec->*field, it->layer, items);
  return items;
}

std::string FormatReference(const Reference& r) {
  std::string s;
  if (!r.assetPath.empty()) s += "@" + r.assetPath + "@";
  if (!r.primPath.empty()) s += "<" + r.primPath + ">";
  return s;
}

bool IsKnownPropertyMetadata(const std::string& key) {
  static const std::unordered_set<std::string> known = {
      "interpolation",  "elementSize",   "doc",
      "documentation",  "customData",    "connectability",
      "displayName",    "displayGroup",  "hidden",
      "colorSpace",     "renderType",    "sdrMetadata",
      "allowedTokens",  "permission",    "symmetryFunction",
      "comment",        "outputName",    "unauthoredValuesIndex",
      "bindMaterialAs", "displayWidget", "displayWidgetHints",
      "userDocBrief",   "role",          "arraySizeConstraint",
      "apiSchemas",     "limits",        "inputName"};
  return known.count(key) > 0;
}

bool IsKnownPrimMetadata(const std::string& key) {
  static const std::unordered_set<std::string> known = {"kind",
                                                        "instanceable",
                                                        "active",
                                                        "doc",
                                                        "documentation",
                                                        "customData",
                                                        "hidden",
                                                        "assetInfo",
                                                        "displayName",
                                                        "displayGroupOrder",
                                                        "clips",
                                                        "clipSets",
                                                        "sdrMetadata",
                                                        "payloadAssetDependencies",
                                                        "apiSchemas",
                                                        "comment",
                                                        "permission",
                                                        "symmetryFunction",
                                                        "prefixSubstitutions",
                                                        "suffixSubstitutions",
                                                        "references",
                                                        "payload",
                                                        "inherits",
                                                        "specializes",
                                                        "variants",
                                                        "variantSets",
                                                        "typeName",
                                                        "specifier",
                                                        "propertyOrder",
                                                        "primOrder",
                                                        "instanceableCameras",
                                                        "lightList",
                                                        "bindMaterialAs",
                                                        "inactiveIds"};
  // List-op edits keep their keyword ("prepend inactiveIds", usda_parser.cpp StoreMetadata).
  const size_t space = key.find(' ');
  return known.count(space == std::string::npos ? key : key.substr(space + 1)) > 0;
}

}  // namespace composition

using namespace composition;

StageBuilder::StageBuilder(Diagnostics& diag, StageOpenOptions options)
    : diag_(diag), options_(std::move(options)) {}
StageBuilder::~StageBuilder() = default;

std::shared_ptr<const Layer> StageBuilder::LoadLayer(const std::string& resolvedPath,
                                                     const SourceLocation& arcSite,
                                                     const std::string& arcText) {
  auto cached = layerCache_.find(resolvedPath);
  if (cached != layerCache_.end()) return cached->second;
  std::shared_ptr<const Layer> layer;
  Diagnostics local;
  // Checked without blocking first: opening a FIFO to probe it would wait for a writer.
  const std::string unusable = LayerFileProblem(resolvedPath, ParseLimits{}.maxFileBytes);
  if (!unusable.empty()) {
    std::string what = arcText.empty()
                           ? "cannot open layer '" + resolvedPath + "': " + unusable
                           : arcText + ": cannot open layer '" + resolvedPath + "': " + unusable;
    diag_.Error(arcSite.file.empty() ? SourceLocation{resolvedPath, 0, 0, ""} : arcSite, what,
                StrictClass::UnreadableLayer);
  } else {
    GltfReadOptions gltf;
    gltf.allowedAssetPaths = options_.allowedAssetPaths;
    layer = ReadLayerFile(resolvedPath, local, gltf);
    diag_.Append(local);
    if (!layer && !arcText.empty())
      diag_.Error(arcSite, arcText + ": layer '" + resolvedPath + "' could not be read",
                  StrictClass::UnreadableLayer);
  }
  layerCache_[resolvedPath] = layer;
  if (layer) usedLayers_.push_back(layer);
  return layer;
}

void StageBuilder::AddSublayers(LayerStack& stack, const Layer& layer, double offset, double scale,
                                std::vector<std::string>& chain) {
  for (size_t i = 0; i < layer.subLayers.size(); ++i) {
    std::string resolved = ResolveAssetPath(layer.subLayers[i], layer.identifier);
    std::string arc = "subLayers @" + layer.subLayers[i] + "@";
    if (std::find(chain.begin(), chain.end(), resolved) != chain.end()) {
      diag_.Error({layer.identifier, 0, 0, ""},
                  arc + ": subLayer cycle back to '" + resolved + "'");
      continue;
    }
    auto sub = LoadLayer(resolved, {layer.identifier, 0, 0, ""}, arc);
    if (!sub) continue;
    double o = 0.0, s = 1.0;
    if (i < layer.subLayerOffsets.size()) {
      o = layer.subLayerOffsets[i].layerOffset;
      s = layer.subLayerOffsets[i].layerScale;
    }
    double subOffset = offset + scale * o, subScale = scale * s;
    stack.layers.push_back({sub, subOffset, subScale});
    chain.push_back(resolved);
    AddSublayers(stack, *sub, subOffset, subScale, chain);
    chain.pop_back();
  }
}

const LayerStack* StageBuilder::GetLayerStack(std::shared_ptr<const Layer> root) {
  auto found = stacks_.find(root.get());
  if (found != stacks_.end()) return found->second.get();
  auto stack = std::make_unique<LayerStack>();
  stack->layers.push_back({root, 0.0, 1.0});
  std::vector<std::string> chain = {root->identifier};
  AddSublayers(*stack, *root, 0.0, 1.0, chain);
  const LayerStack* result = stack.get();
  stacks_[root.get()] = std::move(stack);
  return result;
}

const Node* StageBuilder::SiteIndex(const LayerStack* stack, const std::string& path,
                                    bool withVariants) {
  auto key = std::make_pair(stack, path);
  auto& cache = siteCache_[withVariants ? 1 : 0];
  auto cached = cache.find(key);
  if (cached != cache.end()) return cached->second.get();
  std::unique_ptr<Node> index;
  if (path == "/") {
    index = std::make_unique<Node>();
    index->stack = stack;
    index->path = "/";
    for (size_t i = 0; i < stack->layers.size(); ++i)
      index->specs.push_back({int(i), &stack->layers[i].layer->pseudoRoot});
  } else if (withVariants) {
    if (const Node* base = SiteIndex(stack, path, false)) {
      index = base->Clone();
      inProgress_.insert(key);
      AddVariants(*index, PathDepth(path));
      inProgress_.erase(key);
    }
  } else if (const Node* parent = SiteIndex(stack, ParentPath(path), true)) {
    index = parent->Mirror(PathName(path));
    if (index) {
      inProgress_.insert(key);
      AddArcsAtLevel(*index, PathDepth(path));
      inProgress_.erase(key);
    }
  }
  const Node* result = index.get();
  cache[key] = std::move(index);
  return result;
}

void StageBuilder::AddArcsAtLevel(Node& root, int depth) {
  std::vector<Node*> mirrored;
  std::vector<Node*> stackNodes = {&root};
  while (!stackNodes.empty()) {
    Node* n = stackNodes.back();
    stackNodes.pop_back();
    mirrored.push_back(n);
    for (auto& c : n->children) stackNodes.push_back(c.get());
  }
  for (Node* n : mirrored) AddDirectArcs(*n, depth);
}

bool StageBuilder::IsCycle(const Node& node, const LayerStack* stack,
                           const std::string& targetPath) const {
  for (const Node* n = &node; n; n = n->parent)
    if (n->stack == stack && HasPathPrefix(n->path, targetPath)) return true;
  for (const auto& site : inProgress_)
    if (site.first == stack && HasPathPrefix(site.second, targetPath)) return true;
  return false;
}

void StageBuilder::AddArcTarget(Node& node, int depth, int arcType, const LayerStack* stack,
                                const std::string& targetPath, double offset, double scale,
                                int order, const SourceLocation& where,
                                const std::string& arcText) {
  if (IsCycle(node, stack, targetPath)) {
    diag_.Error(where, arcText + ": composition cycle: <" + targetPath + "> in '" +
                           stack->identifier() + "' leads back to <" + node.path + ">");
    return;
  }
  if (arcDepth_ > 64) {
    diag_.Error(where, arcText + ": composition arcs nested more than 64 deep");
    return;
  }
  ++arcDepth_;
  const Node* target = SiteIndex(stack, targetPath, false);
  --arcDepth_;
  if (!target) {
    if (arcType == kReference || arcType == kPayload)
      diag_.Error(where,
                  arcText + ": no prim <" + targetPath + "> in '" + stack->identifier() + "'");
    return;  // an inherit/specialize of a class that does not exist is allowed
  }
  auto child = target->Clone();
  child->arc = arcType;
  child->depth = depth;
  child->order = order;
  child->mapSource = targetPath;
  child->mapTarget = node.path;
  child->offset = offset;
  child->scale = scale;
  Node* grafted = child.get();
  node.AddChild(std::move(child));
  if (arcType != kReference && arcType != kPayload) return;
  // Class arcs inside the referenced index now also apply in the referencing stacks.
  std::vector<Node*> classArcs;
  std::vector<Node*> pending = {grafted};
  while (!pending.empty()) {
    Node* n = pending.back();
    pending.pop_back();
    for (auto& c : n->children) {
      if (c->arc == kInherit || c->arc == kSpecialize) classArcs.push_back(c.get());
      pending.push_back(c.get());
    }
  }
  for (Node* c : classArcs) AddImpliedClass(*c->parent, depth, c->arc, c->mapSource, c->order);
}

void StageBuilder::AddImpliedClass(Node& node, int depth, int arcType, const std::string& classPath,
                                   int order) {
  std::string path = classPath;
  for (Node* cur = &node; cur->parent; cur = cur->parent) {
    Node* parent = cur->parent;
    std::string mapped = path;
    if (!cur->mapSource.empty() && HasPathPrefix(path, cur->mapSource))
      mapped = ReplacePathPrefix(path, cur->mapSource, cur->mapTarget);
    bool acrossReference = cur->arc == kReference || cur->arc == kPayload;
    if (acrossReference && (cur->stack != parent->stack || mapped != path)) {
      bool present = false;
      for (const auto& c : parent->children)
        present |= c->stack == parent->stack && c->path == mapped && c->arc == arcType;
      if (!present && !IsCycle(*parent, parent->stack, mapped)) {
        if (const Node* target = SiteIndex(parent->stack, mapped, false)) {
          auto child = target->Clone();
          child->arc = arcType;
          child->depth = depth;
          child->order = order;
          child->mapSource = mapped;
          child->mapTarget = parent->path;
          parent->AddChild(std::move(child));
        }
      }
    }
    path = mapped;
  }
}

void StageBuilder::AddDirectArcs(Node& node, int depth) {
  if (node.specs.empty()) return;
  const LayerStack& stack = *node.stack;
  auto where = [&](int layer, const PrimSpec* spec) {
    return SourceLocation{stack.layers[layer].layer->identifier, spec ? spec->line : 0, 0,
                          node.path};
  };
  auto specIn = [&](int layer) -> const PrimSpec* {
    for (const SpecRef& s : node.specs)
      if (s.layer == layer) return s.spec;
    return nullptr;
  };

  // Inherits and specializes: class sites in the same layer stack.
  const std::pair<ListOp<std::string> PrimSpec::*, int> classArcs[] = {
      {&PrimSpec::inherits, kInherit}, {&PrimSpec::specializes, kSpecialize}};
  for (const auto& [field, arcType] : classArcs) {
    auto items = ComposeListField(node, field);
    int order = 0;
    for (const auto& t : items) {
      std::string classPath = MakeAbsolutePath(t.item, node.path);
      const auto& entry = stack.layers[t.layer];
      std::string arcText = std::string(ArcName(arcType)) + " <" + t.item + ">";
      AddArcTarget(node, depth, arcType, node.stack, classPath, 0.0, 1.0, order,
                   where(t.layer, specIn(t.layer)), arcText);
      AddImpliedClass(node, depth, arcType, classPath, order);
      ++order;
      (void)entry;
    }
  }

  // References and payloads: other layers (or this stack for internal references).
  const std::pair<ListOp<Reference> PrimSpec::*, int> refArcs[] = {
      {&PrimSpec::references, kReference}, {&PrimSpec::payloads, kPayload}};
  for (const auto& [field, arcType] : refArcs) {
    auto items = ComposeListField(node, field);
    int order = 0;
    for (const auto& t : items) {
      const Reference& ref = t.item;
      const auto& entry = stack.layers[t.layer];
      SourceLocation at = where(t.layer, specIn(t.layer));
      std::string arcText = std::string(ArcName(arcType)) + " " + FormatReference(ref);
      const LayerStack* targetStack = node.stack;
      std::string targetPath = ref.primPath;
      if (!ref.assetPath.empty()) {
        std::string resolved = ResolveAssetPath(ref.assetPath, entry.layer->identifier);
        auto layer = LoadLayer(resolved, at, arcText);
        if (!layer) continue;
        targetStack = GetLayerStack(layer);
        if (targetPath.empty()) {
          targetPath = layer->DefaultPrim();
          if (targetPath.empty()) {
            diag_.Error(at, arcText + ": '" + resolved +
                                "' has no defaultPrim; name the prim: @file@</Prim>");
            continue;
          }
          if (targetPath[0] != '/') targetPath = "/" + targetPath;
        }
      } else if (targetPath.empty()) {
        diag_.Error(at, arcText + ": an internal reference needs a prim path");
        continue;
      }
      // Reference offsets are relative to the authoring layer, which has its own offset.
      double offset = entry.offset + entry.scale * ref.layerOffset;
      double scale = entry.scale * ref.layerScale;
      AddArcTarget(node, depth, arcType, targetStack, targetPath, offset, scale, order++, at,
                   arcText);
    }
  }
}

void StageBuilder::AddVariants(Node& root, int depth) {
  for (int guard = 0; guard < 1000; ++guard) {
    std::vector<const Node*> order = StrengthOrder(root);
    bool added = false;
    for (const Node* cn : order) {
      Node* n = const_cast<Node*>(cn);
      if (n->specs.empty()) continue;
      // Variant set names authored at this site (list op), plus bodies authored without it.
      std::vector<std::string> names;
      for (const auto& t : ComposeListField(*n, &PrimSpec::variantSetNames))
        names.push_back(t.item);
      for (const SpecRef& s : n->specs)
        for (const auto& vs : s.spec->variantSets)
          if (std::find(names.begin(), names.end(), vs.first) == names.end())
            names.push_back(vs.first);
      for (const std::string& set : names) {
        if (std::find(n->variantsDone.begin(), n->variantsDone.end(), set) != n->variantsDone.end())
          continue;
        n->variantsDone.push_back(set);
        // The strongest selection anywhere in the prim index.
        std::string selection;
        SourceLocation selectedAt;
        for (const Node* o : order) {
          for (const SpecRef& s : o->specs) {
            auto it = s.spec->variantSelections.find(set);
            if (it != s.spec->variantSelections.end()) {
              selection = it->second;
              selectedAt = {o->stack->layers[s.layer].layer->identifier, s.spec->line, 0,
                            root.path};
              break;
            }
          }
          if (!selection.empty()) break;
        }
        if (selection.empty()) continue;
        auto v = std::make_unique<Node>();
        v->stack = n->stack;
        v->path = n->path;
        v->arc = kVariant;
        v->depth = depth;
        v->order = int(n->variantsDone.size());
        for (const SpecRef& s : n->specs) {
          auto setIt = s.spec->variantSets.find(set);
          if (setIt == s.spec->variantSets.end()) continue;
          auto varIt = setIt->second.find(selection);
          if (varIt != setIt->second.end() && varIt->second)
            v->specs.push_back({s.layer, varIt->second.get()});
        }
        if (v->specs.empty()) {
          // Warned about only when no site of the prim index defines the selected variant
          // (another site may hold it) and the set has variants here (else nothing to pick).
          std::set<std::string> variants;
          for (const Node* o : order)
            for (const SpecRef& s : o->specs)
              if (auto setIt = s.spec->variantSets.find(set); setIt != s.spec->variantSets.end())
                for (const auto& entry : setIt->second) variants.insert(entry.first);
          if (!variants.empty() && !variants.count(selection)) {
            std::string list;
            for (const std::string& name : variants) list += (list.empty() ? "" : ", ") + name;
            diag_.Warning(selectedAt, "variant selection '" + set + " = " + selection +
                                          "' names no variant of the set (it has: " + list +
                                          "); no variant of '" + set + "' is applied");
          }
          continue;
        }
        Node* vp = v.get();
        n->AddChild(std::move(v));
        AddDirectArcs(*vp, depth);
        added = true;
        break;
      }
      if (added) break;
    }
    if (!added) return;
  }
}

namespace {
// What makes two instanceable prims instances of one prototype: the same sites (layer stack,
// path, time mapping, the very specs, so variant selections too) brought in by their arcs.
// Opinions of the local layer stack beneath the instance root would change the copy (USD
// ignores them; our composition applies them): such a prim gets no key and is drawn as itself.
std::string InstanceKey(const std::vector<const composition::Node*>& order) {
  std::ostringstream key;
  bool arcs = false;
  for (const composition::Node* n : order) {
    if (n->arc == composition::kRoot) {
      for (const composition::SpecRef& s : n->specs)
        if (!s.spec->children.empty()) return "";
      continue;
    }
    arcs = true;
    key << n->stack->identifier() << '<' << n->path << '>' << n->offset << ',' << n->scale;
    for (const composition::SpecRef& s : n->specs) key << ':' << s.spec;
    key << ';';
  }
  return arcs ? key.str() : "";
}
}  // namespace

void StageBuilder::FillPrim(Prim& prim, const std::vector<const Node*>& order) {
  // Prim fields: strongest opinion wins; list ops compose weakest first.
  bool haveType = false, haveSpecifier = false;
  std::vector<Tagged<std::string>> apis;
  for (auto it = order.rbegin(); it != order.rend(); ++it)
    for (auto s = (*it)->specs.rbegin(); s != (*it)->specs.rend(); ++s)
      ApplyListOp(s->spec->apiSchemas, 0, apis);
  for (const auto& a : apis) prim.apiSchemas_.push_back(a.item);

  struct AttrBuild {
    bool valueDone = false;
    std::vector<std::pair<const Node*, const ListOp<std::string>*>> listOps;  // strongest first
  };
  std::map<std::string, AttrBuild> builds;

  for (const Node* n : order) {
    double nodeOffset, nodeScale;
    n->TimeToRoot(&nodeOffset, &nodeScale);
    for (const SpecRef& ref : n->specs) {
      const PrimSpec& spec = *ref.spec;
      const auto& entry = n->stack->layers[ref.layer];
      const std::string& file = entry.layer->identifier;
      if (!haveType && !spec.typeName.empty()) {
        prim.typeName_ = spec.typeName;
        haveType = true;
      }
      if (!haveSpecifier && spec.specifier != Specifier::Over) {
        prim.specifier_ = spec.specifier;
        prim.where_ = {file, spec.line, 0, prim.path_};
        haveSpecifier = true;
      }
      if (prim.where_.file.empty()) prim.where_ = {file, spec.line, 0, prim.path_};
      for (const auto& [key, value] : spec.metadata) {
        if (!IsKnownPrimMetadata(key))
          diag_.Warning({file, spec.line, 0, prim.path_}, "unknown prim metadata '" + key + "'");
        prim.metadata_.emplace(key, value);
      }
      // Layer time -> stage time.
      double offset = nodeOffset + nodeScale * entry.offset;
      double scale = nodeScale * entry.scale;
      for (const PropertySpec& p : spec.properties) {
        AttrBuild& b = builds[p.name];
        if (p.isRelationship) {
          if (prim.attributes_.count(p.name)) continue;
          Relationship& rel = prim.relationships_[p.name];
          if (rel.name.empty()) {
            rel.name = p.name;
            rel.where = {file, p.line, 0, prim.path_};
          }
          for (const auto& [key, value] : p.metadata) rel.metadata.emplace(key, value);
          b.listOps.push_back({n, &p.targets});
          continue;
        }
        if (prim.relationships_.count(p.name)) continue;
        Attribute& a = prim.attributes_[p.name];
        if (a.name.empty()) {
          a.name = p.name;
          a.typeName = p.typeName;
          a.variability = p.variability;
          a.custom = p.custom;
          a.where = {file, p.line, 0, prim.path_};
        }
        for (const auto& [key, value] : p.metadata) {
          if (!IsKnownPropertyMetadata(key))
            diag_.Warning({file, p.line, 0, prim.path_},
                          "unknown metadata '" + key + "' on attribute '" + p.name + "'" +
                              (key == "interplation" ? " (did you mean 'interpolation'?)" : ""));
          a.metadata.emplace(key, value);
        }
        if (!b.valueDone) {
          if (!p.timeSamples.empty()) {
            for (const auto& [t, v] : p.timeSamples) a.timeSamples.emplace(offset + scale * t, v);
            if (p.defaultValue) a.defaultValue = p.defaultValue;
            b.valueDone = true;
            a.where = {file, p.line, 0, prim.path_};
          } else if (p.defaultValue) {
            a.defaultValue = p.defaultValue;
            b.valueDone = true;
            a.where = {file, p.line, 0, prim.path_};
          }
        } else if (!a.defaultValue && p.defaultValue && !a.timeSamples.empty()) {
          a.defaultValue = p.defaultValue;
        }
        if (!p.connections.IsEmpty()) b.listOps.push_back({n, &p.connections});
      }
    }
  }
  // Connections and targets: mapped into the stage namespace, then composed weakest first.
  for (auto& [name, b] : builds) {
    if (b.listOps.empty()) continue;
    std::vector<Tagged<std::string>> items;
    for (auto it = b.listOps.rbegin(); it != b.listOps.rend(); ++it) {
      const Node* n = it->first;
      const ListOp<std::string>& op = *it->second;
      auto mapList = [&](const std::vector<std::string>& in) {
        std::vector<std::string> out;
        for (const auto& p : in) {
          std::string mapped = n->MapToRoot(MakeAbsolutePath(p, n->path));
          if (!mapped.empty()) out.push_back(mapped);
        }
        return out;
      };
      ListOp<std::string> mapped;
      mapped.isExplicit = op.isExplicit;
      mapped.explicitItems = mapList(op.explicitItems);
      mapped.prepended = mapList(op.prepended);
      mapped.appended = mapList(op.appended);
      mapped.deleted = mapList(op.deleted);
      mapped.added = mapList(op.added);
      ApplyListOp(mapped, 0, items);
    }
    std::vector<std::string> paths;
    for (const auto& t : items) paths.push_back(t.item);
    if (auto rel = prim.relationships_.find(name); rel != prim.relationships_.end())
      rel->second.targets = std::move(paths);
    else if (auto attr = prim.attributes_.find(name); attr != prim.attributes_.end())
      attr->second.connections = std::move(paths);
  }
  auto active = prim.metadata_.find("active");
  if (active != prim.metadata_.end()) prim.active_ = active->second.AsBool(true);
  auto instanceable = prim.metadata_.find("instanceable");
  if (instanceable != prim.metadata_.end()) prim.instanceable_ = instanceable->second.AsBool(false);
  if (prim.instanceable_) prim.instanceKey_ = InstanceKey(order);
}

void StageBuilder::ComposeChildren(Stage& stage, Prim& parent, const Node& parentIndex) {
  // Child names: weakest site first, each site's authored order, new names appended.
  std::vector<const Node*> order = StrengthOrder(parentIndex);
  std::vector<std::string> names;
  std::unordered_set<std::string> seen;
  for (auto it = order.rbegin(); it != order.rend(); ++it)
    for (auto s = (*it)->specs.rbegin(); s != (*it)->specs.rend(); ++s)
      for (const auto& child : s->spec->children)
        if (child && seen.insert(child->name).second) names.push_back(child->name);

  for (const std::string& name : names) {
    ThrowIfInterrupted();
    std::unique_ptr<Node> index = parentIndex.Mirror(name);
    if (!index) continue;
    std::string path = AppendChild(parent.path_, name);
    auto key = std::make_pair(index->stack, path);
    inProgress_.insert(key);
    AddArcsAtLevel(*index, PathDepth(path));
    AddVariants(*index, PathDepth(path));
    inProgress_.erase(key);
    std::vector<const Node*> childOrder = StrengthOrder(*index);
    bool hasSpec = false;
    for (const Node* n : childOrder) hasSpec |= !n->specs.empty();
    if (!hasSpec) continue;
    auto prim = std::make_unique<Prim>();
    prim->path_ = path;
    prim->name_ = name;
    prim->specifier_ = Specifier::Over;
    prim->parent_ = &parent;
    FillPrim(*prim, childOrder);
    Prim* raw = prim.get();
    stage.byPath_[path] = raw;
    stage.prims_.push_back(std::move(prim));
    parent.children_.push_back(raw);
    if (raw->active_) ComposeChildren(stage, *raw, *index);
  }
}

std::unique_ptr<Stage> StageBuilder::Open(const std::string& path) {
  std::string resolved = ResolveAssetPath(path, "");
  auto root = LoadLayer(resolved, {resolved, 0, 0, ""}, "");
  if (!root) return nullptr;
  return Compose(root);
}

std::unique_ptr<Stage> StageBuilder::Compose(std::shared_ptr<const Layer> root) {
  if (!root) return nullptr;
  if (std::find(usedLayers_.begin(), usedLayers_.end(), root) == usedLayers_.end()) {
    usedLayers_.insert(usedLayers_.begin(), root);
    layerCache_[root->identifier] = root;
  }
  auto stage = std::unique_ptr<Stage>(new Stage());
  stage->rootLayer_ = root;
  const LayerStack* stack = GetLayerStack(root);

  auto pseudo = std::make_unique<Prim>();
  pseudo->path_ = "/";
  pseudo->specifier_ = Specifier::Def;
  Prim* pseudoRaw = pseudo.get();
  stage->byPath_["/"] = pseudoRaw;
  stage->prims_.push_back(std::move(pseudo));
  if (const Node* rootIndex = SiteIndex(stack, "/", true))
    ComposeChildren(*stage, *pseudoRaw, *rootIndex);

  // Stage metadata comes from the root layer.
  StageTimeRange& range = stage->timeRange_;
  auto start = root->GetDouble("startTimeCode");
  auto end = root->GetDouble("endTimeCode");
  if (!start) start = root->GetDouble("startFrame");
  if (!end) end = root->GetDouble("endFrame");
  if (start || end) {
    range.authored = true;
    range.startTimeCode = start.value_or(end.value_or(0.0));
    range.endTimeCode = end.value_or(range.startTimeCode);
  }
  auto tcps = root->GetDouble("timeCodesPerSecond");
  auto fps = root->GetDouble("framesPerSecond");
  range.framesPerSecond = fps.value_or(24.0);
  range.timeCodesPerSecond = tcps.value_or(fps.value_or(24.0));
  if (auto up = root->GetToken("upAxis")) {
    if (*up == "Z" || *up == "z")
      stage->upAxis_ = 'Z';
    else if (*up != "Y" && *up != "y")
      diag_.Warning({root->identifier, 0, 0, ""},
                    "upAxis '" + *up + "' is neither Y nor Z; using Y");
  }
  if (auto mpu = root->GetDouble("metersPerUnit")) {
    if (*mpu > 0.0)
      stage->metersPerUnit_ = *mpu;
    else
      diag_.Warning({root->identifier, 0, 0, ""}, "metersPerUnit must be > 0; using 0.01");
  }
  stage->defaultPrim_ = root->DefaultPrim();
  // Root first, then in the order composition opened them.
  stage->usedLayers_.push_back(root);
  for (const auto& l : usedLayers_)
    if (l != root) stage->usedLayers_.push_back(l);
  return stage;
}

}  // namespace hds
