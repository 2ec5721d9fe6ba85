load("//tools/skylark:cc.bzl", "pb_cc_test")

package(default_visibility = ["//visibility:private"])

pb_cc_test(
    name = "convex_decomposition_test",
    srcs = ["convex_decomposition_test.cc"],
    deps = [
        "//geometry:mass_properties",
        "//geometry:mesh",
        "//geometry:primitives",
        "//geometry/shapes:extrusion",
        "//geometry/shapes:lathe_profiles",
        "//robot/sim:convex_decomposition",
        "//robot/sim:convex_piece",
        "//robot/sim:decomposition_fidelity",
        "//third_party/eigen",
    ],
)

pb_cc_test(
    name = "sim_world_test",
    srcs = ["sim_world_test.cc"],
    deps = [
        "//geometry:mass_properties",
        "//geometry:mesh",
        "//geometry:primitives",
        "//geometry/shapes:extrusion",
        "//robot/sim:sim_world",
        "//third_party/eigen",
    ],
)

cc_library(
    name = "test_items",
    testonly = True,
    visibility = ["//robot/sim:__subpackages__"],
    hdrs = ["test_items.h"],
    deps = [
        "//geometry:mass_properties",
        "//geometry:mesh",
        "//geometry:pose",
        "//geometry:primitives",
        "//geometry/shapes:extrusion",
        "//robot/sim:execution",
        "//third_party/eigen",
    ],
)

pb_cc_test(
    name = "execution_test",
    srcs = ["execution_test.cc"],
    deps = [
        ":test_items",
        "//robot/sim:execution",
    ],
)

pb_cc_test(
    name = "execution_report_json_test",
    srcs = ["execution_report_json_test.cc"],
    deps = [
        ":test_items",
        "//robot/sim:execution",
        "//robot/sim:execution_report_json",
        "//third_party/nlohmann_json",
    ],
)

pb_cc_test(
    name = "decomposition_fidelity_test",
    srcs = ["decomposition_fidelity_test.cc"],
    deps = [
        "//geometry:mesh",
        "//geometry:primitives",
        "//geometry/shapes:lathe_profiles",
        "//robot/sim:decomposition_fidelity",
        "//third_party/eigen",
    ],
)
