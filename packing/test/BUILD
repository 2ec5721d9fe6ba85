load("//tools/skylark:cc.bzl", "pb_cc_test")

package(default_visibility = ["//visibility:private"])

pb_cc_test(
    name = "plan_test",
    srcs = ["plan_test.cc"],
    deps = [
        "//geometry:pose",
        "//packing:plan",
    ],
)

pb_cc_test(
    name = "pack_item_test",
    srcs = ["pack_item_test.cc"],
    data = ["//tests/data:item_library"],
    deps = [
        "//geometry:mesh_io",
        "//geometry:primitives",
        "//packing:pack_item",
        "//packing/items:item_library",
    ],
)

pb_cc_test(
    name = "candidates_test",
    srcs = ["candidates_test.cc"],
    data = ["//tests/data:item_library"],
    deps = [
        "//geometry:heightmap",
        "//packing:candidates",
        "//packing/items:item_library",
    ],
)

pb_cc_test(
    name = "heuristics_test",
    srcs = ["heuristics_test.cc"],
    deps = [
        "//geometry:heightmap",
        "//geometry:primitives",
        "//packing:heuristics",
    ],
)

pb_cc_test(
    name = "heightmap_support_test",
    srcs = ["heightmap_support_test.cc"],
    deps = [
        "//geometry:heightmap",
        "//geometry:primitives",
        "//packing:heightmap_support",
    ],
)

pb_cc_test(
    name = "grasps_test",
    srcs = ["grasps_test.cc"],
    deps = [
        "//geometry:heightmap",
        "//geometry:pose",
        "//geometry:primitives",
        "//packing:grasps",
    ],
)

pb_cc_test(
    name = "gripper_path_test",
    srcs = ["gripper_path_test.cc"],
    deps = [
        "//geometry:pose",
        "//packing:grasps",
        "//packing:gripper_path",
    ],
)

pb_cc_test(
    name = "stability_test",
    srcs = ["stability_test.cc"],
    deps = [
        "//geometry:mass_properties",
        "//geometry:mesh",
        "//geometry:primitives",
        "//packing:pack_item",
        "//packing:stability",
    ],
)

pb_cc_test(
    name = "planner_test",
    size = "medium",
    srcs = ["planner_test.cc"],
    data = [
        "//tests/data:containers.json",
        "//tests/data:item_library",
    ],
    deps = [
        "//geometry:pose",
        "//geometry:primitives",
        "//packing:pack_item",
        "//packing:plan_checker",
        "//packing:planner",
        "//packing/items:container_catalog",
        "//packing/items:item_library",
        "//packing/items:itemset_sampler",
        "//robot/kinematics:staubli_tx90",
    ],
)

pb_cc_test(
    name = "sensed_obstacle_test",
    srcs = ["sensed_obstacle_test.cc"],
    deps = [
        "//geometry:heightmap",
        "//geometry:mesh",
        "//geometry:primitives",
        "//packing:pack_item",
        "//packing:planner",
        "//packing:sensed_obstacle",
    ],
)

pb_cc_test(
    name = "pile_distance_test",
    srcs = ["pile_distance_test.cc"],
    deps = [
        "//geometry:collision",
        "//geometry:primitives",
        "//packing:pile_distance",
    ],
)

pb_cc_test(
    name = "pile_surface_test",
    srcs = ["pile_surface_test.cc"],
    deps = [
        "//geometry:collision",
        "//geometry:heightmap",
        "//geometry:primitives",
        "//packing:pile_surface",
    ],
)

pb_cc_test(
    name = "plan_checker_test",
    srcs = ["plan_checker_test.cc"],
    deps = [
        "//geometry:primitives",
        "//packing:pack_item",
        "//packing:plan_checker",
    ],
)
