#pragma once
// The parts of the native module tie._tie (python/tie/__init__.py re-exports it as `tie`), one file
// each: errors (how engine exceptions reach Python), problems, the reachability library with its
// batched kernels, and planning. Everything runs the same C++ code as the `tie` CLI.
#include <pybind11/pybind11.h>

namespace tie::python {

void addErrors(pybind11::module_& m);   // errors.cpp
void addProblem(pybind11::module_& m);  // problem_binding.cpp
void addLibrary(pybind11::module_& m);  // library_binding.cpp
void addPlan(pybind11::module_& m);     // plan_binding.cpp

}  // namespace tie::python
