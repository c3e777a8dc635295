// Result's precondition handler: reading the value of an error is a bug in the caller.
#include <cstdio>
#include <cstdlib>

#include "dem/status.hpp"

namespace dem::detail {

void result_access_failed(const Status* error) noexcept {
  std::fputs("dem: Result::value() called on an error: ", stderr);
  std::fputs(error ? error->message.c_str() : "(no value and no status)", stderr);
  std::fputs("\n", stderr);
  std::fflush(stderr);
  std::abort();
}

}  // namespace dem::detail
