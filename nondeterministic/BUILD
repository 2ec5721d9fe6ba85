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

# The greedy buffer policy of Sec. 3.6.1 (package-private: NDOP and replay).
pb_cc_library(
    name = "greedy_buffer",
    srcs = ["greedy_buffer.cc"],
    hdrs = ["greedy_buffer.h"],
    deps = [":cdg"],
)

# Cheapest-container-first search shared by NDOP and QOP (package-private, header only).
pb_cc_library(
    name = "smallest_container",
    hdrs = ["smallest_container.h"],
    deps = [
        "//packing:pack_item",
        "//packing:planner",
        "//packing/items:container_catalog",
    ],
)

# NDOP (Alg. 6) on the planner's Offline-Pack: certificates, classes, buffers, containers.
pb_cc_library(
    name = "ndop",
    srcs = ["ndop.cc"],
    hdrs = ["ndop.h"],
    visibility = NONDETERMINISTIC_USERS,
    deps = [
        ":item_index",
        ":cdg",
        ":cdg_builder",
        ":coverage",
        ":greedy_buffer",
        ":plan_oracle",
        ":smallest_container",
        "//packing:pack_item",
        "//packing:plan",
        "//packing:planner",
        "//packing/items:container_catalog",
    ],
)

# QOP (Algs. 7-8, 10, 12): policy trees with plan reuse, classes and buffers.
pb_cc_library(
    name = "qop",
    srcs = ["qop.cc"],
    hdrs = ["qop.h"],
    visibility = NONDETERMINISTIC_USERS,
    deps = [
        ":item_index",
        ":cdg",
        ":ndop",
        ":smallest_container",
        "//geometry:check",
        "//packing:pack_item",
        "//packing:plan",
        "//packing:planner",
        "//packing/items:container_catalog",
        "//third_party/eigen",
    ],
)

# Executing certificates and policies for arrival sequences; --verify over every order.
pb_cc_library(
    name = "replay",
    srcs = ["replay.cc"],
    hdrs = ["replay.h"],
    visibility = NONDETERMINISTIC_USERS,
    deps = [
        ":item_index",
        ":cdg",
        ":greedy_buffer",
        ":ndop",
        ":qop",
        "//geometry:check",
        "//packing:pack_item",
        "//packing:plan",
        "//packing:plan_checker",
    ],
)

# The solver settings recorded in certificate and policy files (and taken by the CLIs).
pb_cc_library(
    name = "solver_settings",
    srcs = ["solver_settings.cc"],
    hdrs = ["solver_settings.h"],
    visibility = NONDETERMINISTIC_USERS,
    deps = [
        "//geometry:printable_text",
        "//packing:pack_item",
        "//packing:planner",
        "//robot/kinematics:staubli_tx90",
        "//robot/kinematics:ur5e",
        "//third_party/nlohmann_json",
    ],
)

# Package-private JSON helpers of certificate_io and policy_io (nlohmann stays inside).
pb_cc_library(
    name = "json_fields",
    srcs = ["json_fields.cc"],
    hdrs = ["json_fields.h"],
    deps = [
        ":cdg",
        "//geometry:atomic_file",
        "//geometry:pose",
        "//geometry:printable_text",
        "//packing:plan",
        "//packing/items:container_catalog",
        "//third_party/eigen",
        "//third_party/nlohmann_json",
    ],
)

# "ndop-certificate/1" files.
pb_cc_library(
    name = "certificate_io",
    srcs = ["certificate_io.cc"],
    hdrs = ["certificate_io.h"],
    visibility = NONDETERMINISTIC_USERS,
    deps = [
        ":json_fields",
        ":ndop",
        ":solver_settings",
        "//packing/items:container_catalog",
    ],
)

# "qop-policy/1" files.
pb_cc_library(
    name = "policy_io",
    srcs = ["policy_io.cc"],
    hdrs = ["policy_io.h"],
    visibility = NONDETERMINISTIC_USERS,
    deps = [
        ":json_fields",
        ":qop",
        ":solver_settings",
        "//packing/items:container_catalog",
    ],
)

# Numbering of an order's items (instance ids, class labels).
pb_cc_library(
    name = "item_index",
    srcs = ["item_index.cc"],
    hdrs = ["item_index.h"],
    visibility = NONDETERMINISTIC_USERS,
    deps = ["//packing:pack_item"],
)
