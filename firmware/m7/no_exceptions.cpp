// libstdc++'s containers and strings call these where a hosted build would throw; the
// firmware's versions stop with one line instead, so that libstdc++'s own (which throw, and
// bring the exception and RTTI machinery with them) are never linked.
#include "board.hpp"

// libstdc++'s containers call these where a hosted build would throw.
namespace std {
[[noreturn]] void __throw_bad_alloc() { mdock::firmware::Fail("out of memory"); }
[[noreturn]] void __throw_bad_array_new_length() { mdock::firmware::Fail("bad array length"); }
[[noreturn]] void __throw_length_error(const char* what) { mdock::firmware::Fail(what); }
[[noreturn]] void __throw_logic_error(const char* what) { mdock::firmware::Fail(what); }
[[noreturn]] void __throw_out_of_range(const char* what) { mdock::firmware::Fail(what); }
[[noreturn]] void __throw_out_of_range_fmt(const char* what, ...) { mdock::firmware::Fail(what); }
[[noreturn]] void __throw_invalid_argument(const char* what) { mdock::firmware::Fail(what); }
[[noreturn]] void __throw_bad_function_call() { mdock::firmware::Fail("bad function call"); }
}  // namespace std
