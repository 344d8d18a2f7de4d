// Force-included (-include) into every translation unit of a GLIDER_SANITIZE build; see
// cmake/Sanitizers.cmake.
//
// MuJoCo 3.12's <mujoco/mjsan.h> (included by <mujoco/mujoco.h>) switches to its AddressSanitizer
// variant whenever the compiler defines __SANITIZE_ADDRESS__: mj_markStack/mj_freeStack become
// inline wrappers around mj__markStack/mj__freeStack. That variant is meant for code built
// together with an ASan-built libmujoco. The PyPI wheel's libmujoco is not instrumented: it exports
// mj_markStack and mj_freeStack and no mj__ variants (`nm -D libmujoco.so.3.12.0`). The variant
// also does not compile with GCC 12 (an attribute after the declarator of a function definition:
// "attributes are not allowed on a function-definition"; MuJoCo PRs 3159, 3458, 3514).
//
// The header offers no opt-out macro, so this prelude reads it once with __SANITIZE_ADDRESS__
// hidden; its include guard then keeps that reading for every later #include. Our instrumented
// code thus sees exactly the declarations the uninstrumented library was built with (no mjData
// layout depends on the macro). __SANITIZE_ADDRESS__ is restored at once, so everything else
// (libstdc++, GoogleTest, our own code) still knows it runs under ASan.
#ifndef GLIDER_MUJOCO_WITHOUT_ASAN_HOOKS_H_
#define GLIDER_MUJOCO_WITHOUT_ASAN_HOOKS_H_

#if defined(__has_include)
#if __has_include(<mujoco/mjsan.h>)
#pragma push_macro("__SANITIZE_ADDRESS__")
#undef __SANITIZE_ADDRESS__
#include <mujoco/mjsan.h>
#pragma pop_macro("__SANITIZE_ADDRESS__")
#if defined(mjUSEASAN)
#error "mjsan.h took its ASan branch; it would call mj__markStack, which the wheel's libmujoco lacks"
#endif
#endif
#endif

#endif  // GLIDER_MUJOCO_WITHOUT_ASAN_HOOKS_H_
