load("//tools/skylark:cc.bzl", "pb_cc_library", "pb_cc_test")

package(default_visibility = ["//visibility:private"])

# Test-only helpers, also used by //nondeterministic/benchmark.
pb_cc_library(
    name = "brute_force",
    testonly = True,
    # n! enumeration: optimised even in fastbuild so the property tests stay small.
    copts = ["-O2"],
    srcs = ["brute_force.cc"],
    hdrs = ["brute_force.h"],
    deps = ["//nondeterministic:cdg"],
)

pb_cc_library(
    name = "random_instances",
    testonly = True,
    srcs = ["random_instances.cc"],
    hdrs = ["random_instances.h"],
    visibility = ["//nondeterministic:__subpackages__"],
    deps = [
        "//nondeterministic:cdg",
        "//nondeterministic:sat_reduction",
    ],
)

# Boxes, items and fast planner options of the NDOP, QOP and file tests.
pb_cc_library(
    name = "test_fixtures",
    testonly = True,
    srcs = ["test_fixtures.cc"],
    hdrs = ["test_fixtures.h"],
    deps = [
        "//geometry:primitives",
        "//packing:pack_item",
        "//packing:planner",
        "//packing/items:container_catalog",
        "//third_party/eigen",
    ],
)

pb_cc_library(
    name = "picosat_runner",
    testonly = True,
    srcs = ["picosat_runner.cc"],
    hdrs = ["picosat_runner.h"],
    deps = ["//nondeterministic:sat_reduction"],
)

pb_cc_test(
    name = "cdg_test",
    srcs = ["cdg_test.cc"],
    deps = [
        ":random_instances",
        "//nondeterministic:cdg",
        "//third_party/gtest:gmock",
    ],
)

pb_cc_test(
    name = "cdg_builder_test",
    srcs = ["cdg_builder_test.cc"],
    deps = [
        "//nondeterministic:cdg_builder",
        "//third_party/gtest:gmock",
    ],
)

pb_cc_test(
    name = "coverage_test",
    srcs = ["coverage_test.cc"],
    deps = [
        ":brute_force",
        "//nondeterministic:coverage",
        "//third_party/gtest:gmock",
    ],
)

pb_cc_test(
    name = "coverage_property_test",
    srcs = ["coverage_property_test.cc"],
    copts = ["-O2"],
    deps = [
        ":brute_force",
        ":random_instances",
        "//nondeterministic:coverage",
    ],
)

pb_cc_test(
    name = "sat_reduction_test",
    srcs = ["sat_reduction_test.cc"],
    deps = [
        ":brute_force",
        ":picosat_runner",
        ":random_instances",
        "//nondeterministic:coverage",
        "//nondeterministic:sat_reduction",
        "//third_party/gtest:gmock",
    ],
)

pb_cc_test(
    name = "ndop_test",
    size = "medium",
    srcs = ["ndop_test.cc"],
    deps = [
        ":test_fixtures",
        "//nondeterministic:ndop",
        "//packing:plan_checker",
    ],
)

pb_cc_test(
    name = "qop_test",
    size = "medium",
    srcs = ["qop_test.cc"],
    deps = [
        ":test_fixtures",
        "//nondeterministic:qop",
        "//nondeterministic:replay",
        "//packing:plan_checker",
    ],
)

pb_cc_test(
    name = "policy_files_test",
    srcs = ["policy_files_test.cc"],
    deps = [
        ":test_fixtures",
        "//geometry:primitives",
        "//nondeterministic:certificate_io",
        "//nondeterministic:policy_io",
        "//nondeterministic:replay",
    ],
)
