#pragma once
// Python views of the learner's values: a decision and a category, each with the names of the
// actions and features it refers to, so that Python code reads names rather than indices.

#include "bindings.h"
#include "hybridcat/knowledge/category.h"
#include "hybridcat/knowledge/decision.h"

namespace hybridcat::python {

struct DecisionView {
  knowledge::Decision decision;
  ActionSet actions;
};

struct CategoryView {
  knowledge::Category category;
  Schema schema;
  ActionSet actions;
};

/// A category id for Python: None for kNoCategory.
py::object categoryId(knowledge::CategoryId id);

/// Binds Decision and Category (called by bindLearner, used by the session's binding too).
void bindViews(py::module_& module);

}  // namespace hybridcat::python
