// The project's errors as Python exceptions, with the command line's text: tents.InputError
// (a ValueError) says "error: FILE:LINE: ...", a field's complaint "error: field: ...", and a
// broken invariant is tents.InternalError (a RuntimeError), never a crash.

#include <new>
#include <stdexcept>

#include "bindings.hpp"
#include "tents/field/exact_cone.hpp"
#include "tents/number/error.hpp"

namespace tents::python {

void bind_errors(py::module_& m) {
  static py::exception<InputError> input_error(m, "InputError", PyExc_ValueError);
  static py::exception<FieldError> field_error(m, "FieldError", input_error.ptr());
  static py::exception<std::logic_error> internal_error(m, "InternalError", PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr error) {
    try {
      if (error) std::rethrow_exception(error);
    } catch (const InputError& e) {
      input_error(("error: " + e.located()).c_str());
    } catch (const FieldError& e) {
      field_error((std::string("error: field: ") + e.what()).c_str());
    } catch (const std::invalid_argument&) {
      throw;  // pybind11's own translation: ValueError
    } catch (const std::out_of_range&) {
      throw;  // IndexError
    } catch (const std::logic_error& e) {
      internal_error((std::string("error: internal: ") + printable_message(e.what())).c_str());
    }
  });
}

}  // namespace tents::python
