load("//tools/skylark:cc.bzl", "pb_cc_test")

package(default_visibility = ["//visibility:private"])

pb_cc_test(
    name = "item_library_test",
    srcs = ["item_library_test.cc"],
    deps = ["//packing/items:item_library"],
)

pb_cc_test(
    name = "container_catalog_test",
    srcs = ["container_catalog_test.cc"],
    data = ["//tests/data:containers.json"],
    deps = ["//packing/items:container_catalog"],
)

pb_cc_test(
    name = "itemset_sampler_test",
    srcs = ["itemset_sampler_test.cc"],
    deps = [
        "//packing/items:item_library",
        "//packing/items:itemset_sampler",
    ],
)

pb_cc_test(
    name = "shipped_library_test",
    size = "medium",
    srcs = ["shipped_library_test.cc"],
    data = ["//tests/data:item_library"],
    deps = [
        "//geometry:mass_properties",
        "//geometry:mesh",
        "//geometry:mesh_io",
        "//geometry:self_intersections",
        "//packing/items:catalog",
        "//packing/items:item_library",
    ],
)
