# Benchmark protocols as tested libraries (the bench binaries in tools/ only parse flags and
# print): what counts, what is re-checked and how failures are accounted.
load("//tools/skylark:cc.bzl", "pb_cc_library")

package(default_visibility = ["//visibility:private"])

pb_cc_library(
    name = "execution_protocol",
    srcs = ["execution_protocol.cc"],
    hdrs = ["execution_protocol.h"],
    visibility = [
        "//packing:__subpackages__",
        "//tools:__subpackages__",
    ],
    deps = [
        "//packing:plan",
        "//packing:plan_checker",
        "//packing:planner",
        "//packing/execution:plan_execution",
        "//robot/sim:execution",
    ],
)

pb_cc_library(
    name = "independent_check",
    srcs = ["independent_check.cc"],
    hdrs = ["independent_check.h"],
    visibility = [
        "//packing:__subpackages__",
        "//tools:__subpackages__",
    ],
    deps = [
        "//packing:plan_checker",
        "//packing:planner",
        "//packing/items:container_catalog",
    ],
)

pb_cc_library(
    name = "robustness_protocol",
    srcs = ["robustness_protocol.cc"],
    hdrs = ["robustness_protocol.h"],
    visibility = [
        "//packing:__subpackages__",
        "//tools:__subpackages__",
    ],
    deps = [
        "//packing/cell:sim_cell",
        "//packing/execution:plan_execution",
    ],
)

pb_cc_library(
    name = "line_plot",
    srcs = ["line_plot.cc"],
    hdrs = ["line_plot.h"],
    visibility = [
        "//packing:__subpackages__",
        "//tools:__subpackages__",
    ],
    deps = ["//geometry:image_io"],
)

pb_cc_library(
    name = "parallel_for",
    srcs = ["parallel_for.cc"],
    hdrs = ["parallel_for.h"],
    linkopts = ["-pthread"],
    visibility = [
        "//nondeterministic:__subpackages__",
        "//packing:__subpackages__",
        "//tools:__subpackages__",
    ],
)

pb_cc_library(
    name = "robustness_study",
    srcs = ["robustness_study.cc"],
    hdrs = ["robustness_study.h"],
    visibility = [
        "//packing:__subpackages__",
        "//tools:__subpackages__",
    ],
    deps = [
        ":parallel_for",
        ":robustness_protocol",
        "//packing:planner",
        "//packing/cell:sim_cell",
    ],
)
