# Packing under unknown arrival order (dissertation Ch. 3): constraint dependency graphs,
# coverage verification (DEPSET-COMPAT, Algs. 5, 9, 11) and the Theorem-2 SAT reduction.
# Pure combinatorics so far; NDOP/QOP on top of the packing planner follow (issue #6).
load("//tools/skylark:cc.bzl", "pb_cc_library")

package(default_visibility = ["//visibility:private"])

NONDETERMINISTIC_USERS = [
    "//nondeterministic:__subpackages__",
    "//tools:__subpackages__",
]

# Cdg: the DAG of "u before v" constraints of one plan; Lemma 1 compatibility.
pb_cc_library(
    name = "cdg",
    srcs = ["cdg.cc"],
    hdrs = ["cdg.h"],
    visibility = NONDETERMINISTIC_USERS,
)

# ConstraintOracle and the pairwise CDG construction of Sec. 3.3.3.
pb_cc_library(
    name = "cdg_builder",
    srcs = ["cdg_builder.cc"],
    hdrs = ["cdg_builder.h"],
    visibility = NONDETERMINISTIC_USERS,
    deps = [":cdg"],
)

# Verify-CDG-Coverage (Alg. 5), with equivalence classes (Alg. 9) and k buffers (Alg. 11).
pb_cc_library(
    name = "coverage",
    srcs = ["coverage.cc"],
    # The exponential search is the hot loop of NDOP, tests and benchmarks: always optimise.
    copts = ["-O2"],
    hdrs = ["coverage.h"],
    visibility = NONDETERMINISTIC_USERS,
    deps = [
        ":cdg",
        "//geometry:check",
    ],
)

# Theorem 2: CNF -> DEPSET-COMPAT, and a DIMACS writer.
pb_cc_library(
    name = "sat_reduction",
    srcs = ["sat_reduction.cc"],
    hdrs = ["sat_reduction.h"],
    visibility = NONDETERMINISTIC_USERS,
    deps = [":cdg"],
)

# The ConstraintOracle of a packing plan, answered with the planner's checks.
pb_cc_library(
    name = "plan_oracle",
    srcs = ["plan_oracle.cc"],
    hdrs = ["plan_oracle.h"],
    visibility = NONDETERMINISTIC_USERS,
    deps = [
        ":cdg_builder",
        "//geometry:heightmap",
        "//packing:gripper_path",
        "//packing:pack_item",
        "//packing:plan",
        "//packing:planner",
        "//packing:stability",
    ],
)

# NDOP (Alg. 6) on the planner's Offline-Pack: certificates, classes, buffers, containers.
pb_cc_library(
    name = "ndop",
    srcs = ["ndop.cc"],
    hdrs = ["ndop.h"],
    visibility = NONDETERMINISTIC_USERS,
    deps = [
        ":cdg",
        ":cdg_builder",
        ":coverage",
        ":plan_oracle",
        "//packing:pack_item",
        "//packing:plan",
        "//packing:planner",
        "//packing/items:container_catalog",
    ],
)
