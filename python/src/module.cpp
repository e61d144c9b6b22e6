// The extension module hybridcat._hybridcat; the package hybridcat re-exports it.

#include "bindings.h"
#include "hybridcat/version.h"

PYBIND11_MODULE(_hybridcat, module) {
  using namespace hybridcat::python;
  module.doc() =
      "hybridcat: online object categories and actions from rewards (the learner, perception, "
      "the knowledge store and supervisor session, and the paper's experiments).";
  module.attr("__version__") = hybridcat::kVersion;
  registerErrors(module);
  bindOptions(module);
  bindLearner(module);
  bindPerception(module);
  bindSession(module);
  auto sorting = module.def_submodule(
      "sorting", "The paper's sorting scenario and its task families (hybridcat sort, stream).");
  bindSorting(sorting);
  auto wcst = module.def_submodule("wcst", "The Wisconsin Card Sorting Test (hybridcat wcst).");
  bindWcst(wcst);
}
