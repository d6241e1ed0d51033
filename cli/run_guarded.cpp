#include "run_guarded.hpp"

#include <exception>
#include <new>
#include <ostream>

#include "exit_codes.hpp"
#include "tents/field/cone_field.hpp"
#include "tents/number/error.hpp"

namespace tents::cli {

int run_guarded(const std::function<int()>& body, std::ostream& err) {
  try {
    return body();
  } catch (const InputError& e) {
    err << "error: " << e.located() << "\n";
    return kBadInput;
  } catch (const FieldError& e) {
    err << "error: field: " << e.what() << "\n";
    return kBadInput;
  } catch (const std::bad_alloc&) {
    // Not the input's fault as far as anyone can tell, and nothing here may allocate.
    err << "error: out of memory\n";
    return kInternalError;
  } catch (const std::exception& e) {
    // A broken invariant (std::logic_error from the kernel, say): a bug, not bad input.
    err << "error: internal: " << printable_message(e.what()) << "\n";
    return kInternalError;
  } catch (...) {
    err << "error: internal: an exception of unknown type\n";
    return kInternalError;
  }
}

}  // namespace tents::cli
