load("//tools/skylark:cc.bzl", "pb_cc_test")

package(default_visibility = ["//visibility:private"])

pb_cc_test(
    name = "plan_execution_test",
    srcs = ["plan_execution_test.cc"],
    deps = [
        "//geometry:mesh_io",
        "//geometry:primitives",
        "//packing:plan",
        "//packing/execution:plan_execution",
        "//third_party/eigen",
    ],
)

pb_cc_test(
    name = "physics_verifier_test",
    srcs = ["physics_verifier_test.cc"],
    deps = [
        "//geometry:pose",
        "//geometry:primitives",
        "//packing:pack_item",
        "//packing:planner",
        "//packing/execution:physics_verifier",
        "//packing/items:container_catalog",
    ],
)
