#include "synth/io/exit_codes.h"

#include <system_error>

#include "synth/base/check.h"
#include "synth/io/input_error.h"
#include "synth/lti/numerical_error.h"

namespace ftc::io {

ErrorReport ReportException(const std::string& tool, std::exception_ptr error) {
  try {
    std::rethrow_exception(error);
  } catch (const InputError& e) {
    return {kExitBadInput, tool + ": error: " + e.what()};
  } catch (const std::system_error& e) {
    return {kExitBadInput, tool + ": error: " + e.what()};
  } catch (const lti::NumericalError& e) {
    return {kExitFailed, tool + ": numerical failure: " + e.what() +
                             " (the model may be ill-conditioned: check its values)"};
  } catch (const InternalError& e) {
    return {kExitInternal, tool + ": internal error: " + e.what()};
  } catch (const std::exception& e) {
    return {kExitInternal, tool + ": internal error: " + e.what()};
  } catch (...) {
    return {kExitInternal, tool + ": internal error: an exception that is not a std::exception"};
  }
}

}  // namespace ftc::io
