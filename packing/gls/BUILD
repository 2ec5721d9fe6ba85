# The guided local search baseline of Egeblad et al. 2007 (dissertation Sec. 2.5.3, Table 2.1).
load("//tools/skylark:cc.bzl", "pb_cc_binary", "pb_cc_library")

package(default_visibility = ["//visibility:private"])

pb_cc_library(
    name = "gls",
    srcs = ["gls.cc"],
    hdrs = ["gls.h"],
    visibility = [
        "//packing:__subpackages__",
        "//tools:__subpackages__",
    ],
    deps = [
        "//geometry:check",
        "//geometry:collision",
        "//geometry:heightmap",
        "//packing:candidates",
        "//packing:pack_item",
        "//packing:plan",
        "//packing:plan_checker",
        "//packing:planner",
        "//packing/items:container_catalog",
        "//third_party/eigen",
    ],
)

# Success rate and time on random 10-item orders (Sec. 2.5.3's stress test), not a test:
#   bazel run -c opt //packing/gls:gls_bench -- --items $PWD/tests/data/items/items.json
pb_cc_binary(
    name = "gls_bench",
    srcs = ["gls_bench.cc"],
    deps = [
        ":gls",
        "//packing:pack_item",
        "//packing:plan_checker",
        "//packing:planner",
        "//packing/items:container_catalog",
        "//packing/items:item_library",
        "//packing/items:itemset_sampler",
    ],
)
