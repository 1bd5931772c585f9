// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file AddressSanitizer.h
 * CURVATURECYCLES_ASAN is defined when the translation unit is built with AddressSanitizer
 * (GCC's __SANITIZE_ADDRESS__, Clang's __has_feature): the allocator of HugePageNew.cxx
 * steps aside for ASan's own operator new, and its test skips what ASan reports by design.
 */
#ifndef curvaturecycles_AddressSanitizer_h
#define curvaturecycles_AddressSanitizer_h

#if defined(__SANITIZE_ADDRESS__)
#define CURVATURECYCLES_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define CURVATURECYCLES_ASAN 1
#endif
#endif

#endif
