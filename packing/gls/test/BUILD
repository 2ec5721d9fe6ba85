load("//tools/skylark:cc.bzl", "pb_cc_test")

package(default_visibility = ["//visibility:private"])

pb_cc_test(
    name = "gls_test",
    srcs = ["gls_test.cc"],
    deps = [
        "//geometry:mass_properties",
        "//geometry:mesh",
        "//geometry:primitives",
        "//packing:pack_item",
        "//packing:plan_checker",
        "//packing:planner",
        "//packing/gls",
        "//packing/items:container_catalog",
    ],
)
