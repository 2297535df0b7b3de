// tie._tie: the native part of the `tie` Python package.
#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "tie/frontend/version.hpp"
#include "tie/kernels/isa.hpp"

PYBIND11_MODULE(_tie, m) {
  m.doc() =
      "Native core of the tie package: problems, the reachability library, Algorithms 1 and 2 "
      "(batched kernels) and the batch-aware SST planner, over the same C++ code as the tie "
      "CLI. Import `tie`, not this module.";
  tie::python::addErrors(m);
  tie::python::addProblem(m);
  tie::python::addLibrary(m);
  tie::python::addPlan(m);
  // The CLI's `tie --version`: the version, and the vector ISA the kernels run with.
  m.attr("__version__") = tie::frontend::version();
  m.def(
      "version", [] { return tie::frontend::versionLine(tie::kernels::isaDescription()); },
      "The line `tie --version` prints: the version and the kernels' vector ISA.");
}
