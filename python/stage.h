#pragma once
// The Python objects over a composed stage: each prim and attribute keeps its stage alive, so
// a script may drop the Stage and keep using what it handed out.

#include <memory>
#include <string>

#include "base/diagnostics.h"
#include "schemas/stage.h"

namespace hds::python {

struct PyStage {
  std::shared_ptr<Stage> stage;
  std::string path;  // as given to Stage.open
  Diagnostics diagnostics;
};

struct PyPrim {
  std::shared_ptr<Stage> stage;
  const Prim* prim = nullptr;
};

struct PyAttribute {
  std::shared_ptr<Stage> stage;
  const Prim* prim = nullptr;
  std::string name;  // looked up again on each read: a session edit may author it anew
};

}  // namespace hds::python
