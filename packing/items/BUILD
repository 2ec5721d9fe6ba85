# The item library, the container catalog and itemset sampling: the data every packing
# benchmark draws from.
load("//tools/skylark:cc.bzl", "pb_cc_library")

package(default_visibility = ["//visibility:private"])

ITEMS_USERS = [
    "//nondeterministic:__subpackages__",
    "//packing:__subpackages__",
    "//perception:__subpackages__",
    "//robot:__subpackages__",
    "//tools:__subpackages__",
]

# Package-private JSON helpers (nlohmann stays out of public headers).
pb_cc_library(
    name = "json_io",
    srcs = ["json_io.cc"],
    hdrs = ["json_io.h"],
    visibility = ["//packing:__subpackages__"],
    deps = [
        "//geometry:printable_text",
        "//third_party/nlohmann_json",
    ],
)

pb_cc_library(
    name = "item_library",
    srcs = ["item_library.cc"],
    hdrs = ["item_library.h"],
    visibility = ITEMS_USERS,
    deps = [
        ":json_io",
        "//geometry:length_unit",
        "//third_party/eigen",
        "//third_party/nlohmann_json",
    ],
)

pb_cc_library(
    name = "container_catalog",
    srcs = ["container_catalog.cc"],
    hdrs = ["container_catalog.h"],
    visibility = ITEMS_USERS,
    deps = [
        ":json_io",
        "//third_party/eigen",
        "//third_party/nlohmann_json",
    ],
)

pb_cc_library(
    name = "itemset_sampler",
    srcs = ["itemset_sampler.cc"],
    hdrs = ["itemset_sampler.h"],
    visibility = ITEMS_USERS,
    deps = [":item_library"],
)

pb_cc_library(
    name = "catalog",
    srcs = ["catalog.cc"],
    hdrs = ["catalog.h"],
    visibility = ITEMS_USERS,
    deps = [
        ":item_library",
        "//geometry:mesh",
        "//geometry:pose",
        "//geometry:primitives",
        "//geometry/shapes:boolean_union",
        "//geometry/shapes:extrusion",
        "//geometry/shapes:lathe_profiles",
        "//geometry/shapes:solids",
        "//geometry/shapes:sweep",
    ],
)

pb_cc_library(
    name = "library_generator",
    srcs = ["library_generator.cc"],
    hdrs = ["library_generator.h"],
    visibility = ITEMS_USERS,
    deps = [
        ":catalog",
        ":item_library",
        "//geometry:atomic_file",
        "//geometry:heightmap",
        "//geometry:image_io",
        "//geometry:mass_properties",
        "//geometry:mesh",
        "//geometry:mesh_io",
        "//geometry:stable_poses",
    ],
)
