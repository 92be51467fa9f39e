// What a fuzz target asserts beyond the sanitizers: a property that must hold for every
// input. A failure prints what did not hold and aborts, which libFuzzer reports as a
// finding with the input that caused it.
#pragma once

#include <cstdio>
#include <cstdlib>

#define MITPAR_FUZZ_CHECK(condition)                                                   \
    do {                                                                               \
        if (!(condition)) {                                                            \
            std::fprintf(stderr, "%s:%d: fuzz check failed: %s\n", __FILE__, __LINE__, \
                         #condition);                                                  \
            std::abort();                                                              \
        }                                                                              \
    } while (false)
