// Engine exceptions as Python ones: InputError (bad input: a malformed problem, an out-of-range
// argument) -> ValueError, EngineError (a failure of the engine on valid input) -> RuntimeError,
// both with the engine's message. pybind11 maps the standard ones (std::bad_alloc -> MemoryError,
// other std::exception -> RuntimeError), so no C++ exception ends the interpreter.
#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "tie/engine/input_error.hpp"

namespace tie::python {

void addErrors(pybind11::module_&) {
  pybind11::register_exception_translator([](std::exception_ptr error) {
    try {
      if (error) std::rethrow_exception(error);
    } catch (const InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const EngineError& e) {
      PyErr_SetString(PyExc_RuntimeError, e.what());
    }
  });
}

}  // namespace tie::python
