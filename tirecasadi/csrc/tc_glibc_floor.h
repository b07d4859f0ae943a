/* tc_glibc_floor.h: forced into every compile of the library and of the FMU's binary
 * (tirecasadi/_build.py passes -include <this file> on x86-64 glibc Linux), so that the binaries
 * require no glibc symbol version newer than GLIBC_2.17 (the manylinux2014 / manylinux_2_17 floor;
 * tests/test_portability.py checks it, and that the pinned functions return what the default ones do).
 *
 * A call to a function of libc or libm is bound to the default (newest) version of the symbol in
 * the libc the binary is linked against.  On glibc 2.34+ that is pthread_create@GLIBC_2.34 (libpthread
 * was merged into libc), and on 2.29+ pow@GLIBC_2.29 (the SVID error handling was dropped from the
 * new exp/log/pow).  Each `.symver` below binds the name, in this translation unit only, to the
 * symbol's first x86-64 version (GLIBC_2.2.5), which every x86-64 glibc still exports:
 *
 *   pthread_create, pthread_join: glibc 2.34 exports both versions at one address (the same code);
 *     before 2.34 they live in libpthread.so.0, which _build.py therefore links as NEEDED.
 *   exp, exp2, log, log2, pow (2.29) and expf, exp2f, logf, log2f, powf (2.27): the old versions
 *     are thin wrappers of the same implementation that only add the SVID error handling of
 *     glibc < 2.27; since 2.27 that runs in POSIX mode (_LIB_VERSION is fixed).  Measured on glibc
 *     2.36 (dlvsym, 143 k arguments, special values included): the same bits and the same errno,
 *     except that log, log2, logf, log2f of a negative number return +NaN instead of -NaN (both
 *     quiet NaNs, EDOM in both).  The library calls pow only (today's generated C).
 *   On an older glibc the old version is that glibc's own implementation (glibc < 2.28 had other
 *     exp/log/pow code: results may differ there in the last bit, as they would for any binary).
 *
 * A `.symver` of a function a file does not call emits nothing.  Other architectures and C
 * libraries get nothing here: aarch64's oldest glibc version is 2.17 itself, and musl has no
 * symbol versions.  memcpy@GLIBC_2.14 is left as it is: 2.14 is below the floor.
 */
#ifndef TC_GLIBC_FLOOR_H
#define TC_GLIBC_FLOOR_H

/* __gnu_linux__: GCC predefines it for glibc targets only (not musl); no libc header is included
 * here, so that a source's own feature macros (_GNU_SOURCE, ...) still take effect */
#if defined(__x86_64__) && !defined(__ILP32__) && defined(__gnu_linux__)
#define TC_GLIBC_FLOOR_PIN(name) __asm__(".symver " #name "," #name "@GLIBC_2.2.5");
TC_GLIBC_FLOOR_PIN(pthread_create)
TC_GLIBC_FLOOR_PIN(pthread_join)
TC_GLIBC_FLOOR_PIN(exp)
TC_GLIBC_FLOOR_PIN(exp2)
TC_GLIBC_FLOOR_PIN(log)
TC_GLIBC_FLOOR_PIN(log2)
TC_GLIBC_FLOOR_PIN(pow)
TC_GLIBC_FLOOR_PIN(expf)
TC_GLIBC_FLOOR_PIN(exp2f)
TC_GLIBC_FLOOR_PIN(logf)
TC_GLIBC_FLOOR_PIN(log2f)
TC_GLIBC_FLOOR_PIN(powf)
#undef TC_GLIBC_FLOOR_PIN
#endif

#endif
