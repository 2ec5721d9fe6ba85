"""The one place where compiler flags and test defaults of our own C++ code are set.

Every BUILD file loads these macros instead of the native rules:
    load("//tools/skylark:cc.bzl", "pb_cc_library", "pb_cc_test", "pb_cc_binary")
"""

# Warnings are errors for our code only. Third-party headers come in through `-isystem`
# (Bazel `includes`) or /usr/include, so their warnings stay silent.
PB_COPTS = [
    "-std=c++20",
    "-Wall",
    "-Wextra",
    "-Werror",
    "-Wno-unused-parameter",
    "-Wnon-virtual-dtor",
    "-Woverloaded-virtual",
    # GCC 12 reports false positives inside Eigen and CGAL templates at -O2.
    "-Wno-maybe-uninitialized",
] + select({
    # clang's warnings differ from GCC's, which is what -Werror is kept clean for.
    "//tools/fuzz:fuzzing": ["-Wno-error"],
    "//conditions:default": [],
})

_GTEST_MAIN = "//third_party/gtest:gtest_main"

def pb_cc_library(name, copts = [], **kwargs):
    """A cc_library with the project's copts."""
    native.cc_library(
        name = name,
        copts = PB_COPTS + copts,
        **kwargs
    )

def pb_cc_binary(name, copts = [], **kwargs):
    """A cc_binary with the project's copts."""
    native.cc_binary(
        name = name,
        copts = PB_COPTS + copts,
        **kwargs
    )

def pb_cc_test(name, deps = [], copts = [], size = "small", gtest_main = True, **kwargs):
    """A GoogleTest cc_test: small by default and linked against gtest_main."""
    native.cc_test(
        name = name,
        copts = PB_COPTS + copts,
        size = size,
        deps = deps + ([_GTEST_MAIN] if gtest_main else []),
        **kwargs
    )

def pb_cc_benchmark(name, deps = [], copts = [], **kwargs):
    """A Google Benchmark binary (not a test: speed goals never gate `bazel test`).

    Run it optimised: bazel run -c opt //pkg:name
    """
    native.cc_binary(
        name = name,
        copts = PB_COPTS + copts,
        deps = deps + ["//third_party/benchmark:benchmark_main"],
        testonly = True,
        **kwargs
    )
